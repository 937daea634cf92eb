<launch>
  <!-- The safety-cost database. database_path "" = $ROS_HOME/safe_locomotion/safety_costs.db -->
  <arg name="database_path" default=""/>
  <node pkg="safe_locomotion" type="safety_cost_db" name="safety_cost_db" output="screen" respawn="true">
    <rosparam command="load" file="$(find safe_locomotion)/config/safety_cost_db.yaml"/>
    <param if="$(eval database_path != '')" name="database_path" value="$(arg database_path)"/>
  </node>
</launch>
