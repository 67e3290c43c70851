<?xml version="1.0" encoding="UTF-8" ?>
<!-- Sinew: residual (pelvis) and reserve (leg) CoordinateActuators for the Rajagopal walk,
     written for Sinew (not an OpenSim file). Optimal force 1: the SO cost u^2 then
     penalises residual and reserve forces as OpenSim reserves of optimal force 1 do. -->
<OpenSimDocument Version="40000">
  <ForceSet name="rajagopal_residuals_reserves">
    <objects>
      <CoordinateActuator name="pelvis_tilt_residual">
        <coordinate>pelvis_tilt</coordinate>
        <optimal_force>1</optimal_force>
        <min_control>-infinity</min_control>
        <max_control>infinity</max_control>
      </CoordinateActuator>
      <CoordinateActuator name="pelvis_list_residual">
        <coordinate>pelvis_list</coordinate>
        <optimal_force>1</optimal_force>
        <min_control>-infinity</min_control>
        <max_control>infinity</max_control>
      </CoordinateActuator>
      <CoordinateActuator name="pelvis_rotation_residual">
        <coordinate>pelvis_rotation</coordinate>
        <optimal_force>1</optimal_force>
        <min_control>-infinity</min_control>
        <max_control>infinity</max_control>
      </CoordinateActuator>
      <CoordinateActuator name="pelvis_tx_residual">
        <coordinate>pelvis_tx</coordinate>
        <optimal_force>1</optimal_force>
        <min_control>-infinity</min_control>
        <max_control>infinity</max_control>
      </CoordinateActuator>
      <CoordinateActuator name="pelvis_ty_residual">
        <coordinate>pelvis_ty</coordinate>
        <optimal_force>1</optimal_force>
        <min_control>-infinity</min_control>
        <max_control>infinity</max_control>
      </CoordinateActuator>
      <CoordinateActuator name="pelvis_tz_residual">
        <coordinate>pelvis_tz</coordinate>
        <optimal_force>1</optimal_force>
        <min_control>-infinity</min_control>
        <max_control>infinity</max_control>
      </CoordinateActuator>
      <CoordinateActuator name="hip_flexion_r_reserve">
        <coordinate>hip_flexion_r</coordinate>
        <optimal_force>1</optimal_force>
        <min_control>-infinity</min_control>
        <max_control>infinity</max_control>
      </CoordinateActuator>
      <CoordinateActuator name="hip_adduction_r_reserve">
        <coordinate>hip_adduction_r</coordinate>
        <optimal_force>1</optimal_force>
        <min_control>-infinity</min_control>
        <max_control>infinity</max_control>
      </CoordinateActuator>
      <CoordinateActuator name="hip_rotation_r_reserve">
        <coordinate>hip_rotation_r</coordinate>
        <optimal_force>1</optimal_force>
        <min_control>-infinity</min_control>
        <max_control>infinity</max_control>
      </CoordinateActuator>
      <CoordinateActuator name="knee_angle_r_reserve">
        <coordinate>knee_angle_r</coordinate>
        <optimal_force>1</optimal_force>
        <min_control>-infinity</min_control>
        <max_control>infinity</max_control>
      </CoordinateActuator>
      <CoordinateActuator name="ankle_angle_r_reserve">
        <coordinate>ankle_angle_r</coordinate>
        <optimal_force>1</optimal_force>
        <min_control>-infinity</min_control>
        <max_control>infinity</max_control>
      </CoordinateActuator>
      <CoordinateActuator name="mtp_angle_r_reserve">
        <coordinate>mtp_angle_r</coordinate>
        <optimal_force>1</optimal_force>
        <min_control>-infinity</min_control>
        <max_control>infinity</max_control>
      </CoordinateActuator>
      <CoordinateActuator name="hip_flexion_l_reserve">
        <coordinate>hip_flexion_l</coordinate>
        <optimal_force>1</optimal_force>
        <min_control>-infinity</min_control>
        <max_control>infinity</max_control>
      </CoordinateActuator>
      <CoordinateActuator name="hip_adduction_l_reserve">
        <coordinate>hip_adduction_l</coordinate>
        <optimal_force>1</optimal_force>
        <min_control>-infinity</min_control>
        <max_control>infinity</max_control>
      </CoordinateActuator>
      <CoordinateActuator name="hip_rotation_l_reserve">
        <coordinate>hip_rotation_l</coordinate>
        <optimal_force>1</optimal_force>
        <min_control>-infinity</min_control>
        <max_control>infinity</max_control>
      </CoordinateActuator>
      <CoordinateActuator name="knee_angle_l_reserve">
        <coordinate>knee_angle_l</coordinate>
        <optimal_force>1</optimal_force>
        <min_control>-infinity</min_control>
        <max_control>infinity</max_control>
      </CoordinateActuator>
      <CoordinateActuator name="ankle_angle_l_reserve">
        <coordinate>ankle_angle_l</coordinate>
        <optimal_force>1</optimal_force>
        <min_control>-infinity</min_control>
        <max_control>infinity</max_control>
      </CoordinateActuator>
      <CoordinateActuator name="mtp_angle_l_reserve">
        <coordinate>mtp_angle_l</coordinate>
        <optimal_force>1</optimal_force>
        <min_control>-infinity</min_control>
        <max_control>infinity</max_control>
      </CoordinateActuator>
    </objects>
  </ForceSet>
</OpenSimDocument>
