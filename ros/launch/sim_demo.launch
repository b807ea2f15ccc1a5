<!-- vtr on the simulator robot over ROS (docs/ros.md): vtr_sim_ros renders paper-route and
     drives the rover, vtr_ros teaches and repeats it. scripts/ros_demo.sh starts this with its
     own rosmaster (roslaunch -p PORT) and drives the passes through the actions. -->
<launch>
  <arg name="world" default="paper-route"/>
  <arg name="maps" default="maps"/>
  <arg name="pace" default="1.0"/>
  <arg name="config" default=""/>
  <arg name="console_port" default="-1"/>
  <!-- Everyone follows the simulator's /clock. -->
  <param name="/use_sim_time" value="true"/>

  <node pkg="vtr" type="vtr_sim_ros" name="vtr_sim" output="screen" required="true">
    <param name="world" value="$(arg world)"/>
    <param name="pace" value="$(arg pace)"/>
    <param name="mode" value="still"/>
  </node>

  <node pkg="vtr" type="vtr_ros" name="vtr" output="screen" required="true">
    <param name="maps" value="$(arg maps)"/>
    <param name="config" value="$(arg config)"/>
    <param name="console_port" value="$(arg console_port)"/>
    <!-- A rendered frame can take a while on a loaded machine: a safety stop after 2 s. -->
    <param name="watchdog_s" value="2.0"/>
    <!-- The topics are the sim's /left/image_rect etc. already; a real robot remaps here:
    <remap from="left/image_rect" to="/stereo/left/image_rect"/> -->
  </node>
</launch>
