<launch>
  <!-- protean's FTOs between a laser driver and a planner (docs/ros.md): the driver
       publishes $(arg scan), the node publishes $(arg scan_fto) for the planner, with
       the robot's pose from $(arg odom). For a planner that reads /scan:
         roslaunch protean fto_filter.launch scan:=scan_raw scan_fto:=scan
       (and remap the driver to scan_raw). -->
  <arg name="scenario" default="paper_empty"/>
  <arg name="scan" default="scan"/>
  <arg name="scan_fto" default="scan_fto"/>
  <arg name="odom" default="odom"/>
  <arg name="max_pose_gap_s" default="0.1"/>
  <node pkg="protean" type="protean_fto_filter" name="protean_fto_filter" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="max_pose_gap_s" value="$(arg max_pose_gap_s)"/>
    <remap from="scan" to="$(arg scan)"/>
    <remap from="scan_fto" to="$(arg scan_fto)"/>
    <remap from="odom" to="$(arg odom)"/>
  </node>
</launch>
