<?xml version="1.0" encoding="UTF-8"?>
<!-- Sinew's adaptation of the joint-reaction tutorial's setup_JointReaction.xml (same
     joints, bodies and frames) to the files in data/gait/gait2392; run after
     setup_static_optimization.xml, whose force file it reads (a Windows path, as
     the tutorial's). -->
<OpenSimDocument Version="20302">
	<AnalyzeTool name="subject01">
		<model_file> ../subject01_simbody.osim </model_file>
		<replace_force_set> false </replace_force_set>
		<force_set_files> ../gait2392_SO_Residual_Actuators.xml </force_set_files>
		<results_directory> ResultsJointReaction </results_directory>
		<initial_time> 0.50000000 </initial_time>
		<final_time> 1.60000000 </final_time>
		<AnalysisSet name="Analyses">
			<objects>
				<JointReaction name="JointReaction">
					<on> true </on>
					<start_time> 0.50000000 </start_time>
					<end_time> 2.00000000 </end_time>
					<step_interval> 10 </step_interval>
					<in_degrees> true </in_degrees>
					<forces_file> ResultsStaticOptimization\subject01_StaticOptimization_force.sto </forces_file>
					<joint_names> ground_pelvis hip_r hip_l </joint_names>
					<apply_on_bodies> child child parent </apply_on_bodies>
					<express_in_frame> ground child parent </express_in_frame>
				</JointReaction>
			</objects>
		</AnalysisSet>
		<external_loads_file> ../subject01_walk1_grf.xml </external_loads_file>
		<coordinates_file> ../subject01_walk1_ik.mot </coordinates_file>
		<lowpass_cutoff_frequency_for_coordinates> 6.0 </lowpass_cutoff_frequency_for_coordinates>
	</AnalyzeTool>
</OpenSimDocument>
