<launch>
  <!-- The ODE-simulated CHIDORI in a scenario world (docs/simulation.md).
       world:=flat|fig6|fig9|table3_bench (a file in config/worlds/) or world_file:=/any/path.yaml;
       rate:= real-time factor (1 = real time, 0 = as fast as possible); headless:=false adds rviz. -->
  <arg name="world" default="flat"/>
  <arg name="world_file" default="$(find safe_locomotion)/config/worlds/$(arg world).yaml"/>
  <arg name="rate" default="1.0"/>
  <arg name="headless" default="true"/>
  <arg name="paused" default="false"/>
  <arg name="seed" default="-1"/>

  <param name="/use_sim_time" value="true"/>
  <param name="robot_description" textfile="$(find safe_locomotion)/urdf/chidori.urdf"/>

  <!-- The links' frames from joint_states and the one robot description. -->
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>
  <node pkg="safe_locomotion" type="chidori_sim" name="chidori_sim" output="screen" required="true">
    <param name="urdf" value="$(find safe_locomotion)/urdf/chidori.urdf"/>
    <param name="robot_config" value="$(find safe_locomotion)/config/chidori_robot.yaml"/>
    <param name="sim_config" value="$(find safe_locomotion)/config/chidori_sim.yaml"/>
    <param name="walking_config" value="$(find safe_locomotion)/config/walking_controller.yaml"/>
    <param name="footstep_model" value="$(find safe_locomotion)/config/chidori_footsteps.yaml"/>
    <param name="world" value="$(arg world_file)"/>
    <param name="real_time_factor" value="$(arg rate)"/>
    <param name="paused" value="$(arg paused)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>

  <node unless="$(arg headless)" pkg="rviz" type="rviz" name="rviz" args="-f map"/>
</launch>
