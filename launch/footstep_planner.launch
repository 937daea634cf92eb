<launch>
  <!-- The footstep planner. Terrain from a scenario file (world) and/or fused from a labelled cloud
       (cloud_topic); safety costs from the database's latched table (launch safety_cost_db.launch too).
       world "" plans on the fused cloud only, on a map of ~map_origin / ~map_size (see README.md). -->
  <arg name="world" default="$(find safe_locomotion)/config/worlds/fig6.yaml"/>
  <arg name="map_frame" default="map"/>
  <arg name="cloud_topic" default="labelled_cloud"/>
  <!-- true: each cloud is a whole terrain (semantic_mapping's terrain_cloud) and replaces the map;
       needs world "". class_names: the cloud's label index -> material ([] = the world's label ids). -->
  <arg name="cloud_replaces_map" default="false"/>
  <arg name="class_names" default="[]"/>
  <arg name="safety_cost_table_topic" default="/safety_cost_db/table"/>
  <node pkg="safe_locomotion" type="footstep_planner" name="footstep_planner" output="screen" respawn="true">
    <rosparam command="load" file="$(find safe_locomotion)/config/footstep_planner.yaml"/>
    <param name="world" value="$(arg world)"/>
    <param name="map_frame" value="$(arg map_frame)"/>
    <param name="cloud_topic" value="$(arg cloud_topic)"/>
    <param name="cloud_replaces_map" value="$(arg cloud_replaces_map)"/>
    <rosparam param="class_names" subst_value="true">$(arg class_names)</rosparam>
    <param name="safety_cost_table_topic" value="$(arg safety_cost_table_topic)"/>
    <param name="footstep_model" value="$(find safe_locomotion)/config/chidori_footsteps.yaml"/>
  </node>
</launch>
