<?xml version="1.0" encoding="UTF-8"?>
<!-- Sinew's adaptation of the joint-reaction tutorial's setup_static_optimization.xml
     (same tool, analysis and settings) to the files in data/gait/gait2392: the IK
     motion instead of the RRA kinematics, subject01_simbody.osim instead of the
     RRA-adjusted model, the tutorial's (non-weak) residuals, subject01_walk1_grf.xml. -->
<OpenSimDocument Version="20302">
	<AnalyzeTool name="subject01">
		<model_file> ../subject01_simbody.osim </model_file>
		<replace_force_set> false </replace_force_set>
		<force_set_files> ../gait2392_SO_Residual_Actuators.xml </force_set_files>
		<results_directory> ResultsStaticOptimization </results_directory>
		<initial_time> 0.50000000 </initial_time>
		<final_time> 1.60000000 </final_time>
		<AnalysisSet name="Analyses">
			<objects>
				<StaticOptimization name="StaticOptimization">
					<on> true </on>
					<start_time> 0.50000000 </start_time>
					<end_time> 2.00000000 </end_time>
					<step_interval> 10 </step_interval>
					<in_degrees> true </in_degrees>
					<use_model_force_set> true </use_model_force_set>
					<activation_exponent> 2.00000000 </activation_exponent>
					<use_muscle_physiology> true </use_muscle_physiology>
				</StaticOptimization>
			</objects>
		</AnalysisSet>
		<external_loads_file> ..\subject01_walk1_grf.xml </external_loads_file>
		<coordinates_file> ../subject01_walk1_ik.mot </coordinates_file>
		<lowpass_cutoff_frequency_for_coordinates> 6.0 </lowpass_cutoff_frequency_for_coordinates>
	</AnalyzeTool>
</OpenSimDocument>
