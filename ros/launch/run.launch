<launch>
  <!-- liosam_node with LIO-SAM's parameters and topic names.
         ROS_PACKAGE_PATH=<build>/ros:$ROS_PACKAGE_PATH roslaunch liosam run.launch
       The build folder <build>/ros is the package `liosam` (node, launch/, config/).
       Then play a bag: rosbag play <bag>. With rosbag's clock option and use_sim_time:=true
       the lag topic is in bag time. -->
  <arg name="params" default="$(find liosam)/config/params.yaml" doc="LIO-SAM params.yaml (key lio_sam:)"/>
  <arg name="rviz" default="true" doc="start RViz with launch/rviz.rviz"/>
  <arg name="use_sim_time" default="false" doc="true when playing a bag with -clock"/>
  <arg name="trajectory_file" default="" doc="TUM file of the processed scans' poses (empty: none)"/>
  <arg name="max_queued_scans" default="3" doc="scans waiting before the oldest is dropped"/>

  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <!-- The file's top-level key lio_sam: lands under lio_sam/, where the node reads it. -->
  <rosparam file="$(arg params)" command="load"/>

  <node pkg="liosam" type="liosam_node" name="liosam_node" output="screen" required="true">
    <param name="trajectory_file" value="$(arg trajectory_file)"/>
    <param name="max_queued_scans" value="$(arg max_queued_scans)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="liosam_rviz" args="-d $(find liosam)/launch/rviz.rviz"/>
</launch>
