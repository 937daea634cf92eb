<launch>
  <!-- The foothold ascertainment motion generator (docs/ascertainment.md) on a robot driver's topics:
       lfsensor / rfsensor (WrenchStamped), tf (odom, l_sole, r_sole), balancer_command / balancer_state
       (the controller host's balancer), chidori_sim/fallen; records through safety_cost_db. -->
  <arg name="config" default="$(find safe_locomotion)/config/foothold_ascertainment.yaml"/>
  <arg name="fallen_topic" default="chidori_sim/fallen"/>
  <node pkg="safe_locomotion" type="foothold_ascertainment" name="foothold_ascertainment" output="screen">
    <param name="config" value="$(arg config)"/>
    <param name="footstep_model" value="$(find safe_locomotion)/config/chidori_footsteps.yaml"/>
    <param name="fallen_topic" value="$(arg fallen_topic)"/>
    <rosparam command="load" file="$(find safe_locomotion)/config/foothold_ascertainment_node.yaml"/>
  </node>
</launch>
