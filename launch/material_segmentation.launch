<launch>
  <!-- Material segmentation of the simulator's two RGBD cameras and the semantic map they feed.
       Per camera, outputs in /<camera>_segmentation/: label (mono8, class names on ~class_names),
       confidence, cost (32FC1, from the database's latched table), overlay (for rviz) and cloud
       (labelled PointCloud2, camera frame). semantic_mapping fuses the clouds and publishes
       /semantic_mapping/terrain_cloud (map frame): give it to footstep_planner as cloud_topic. -->
  <arg name="threads" default="1"/>
  <arg name="safety_cost_table_topic" default="/safety_cost_db/table"/>
  <arg name="mapping" default="true"/>
  <arg name="model_path" default="$(find safe_locomotion)/models/material_fcn8s.onnx"/>
  <arg name="model_description" default="$(find safe_locomotion)/models/material_fcn8s.yaml"/>
  <node pkg="safe_locomotion" type="material_segmentation" name="camera_down_segmentation" output="screen"
        respawn="true">
    <rosparam command="load" file="$(find safe_locomotion)/config/material_segmentation.yaml"/>
    <param name="model_path" value="$(arg model_path)"/>
    <param name="model_description" value="$(arg model_description)"/>
    <param name="threads" value="$(arg threads)"/>
    <param name="rgb_topic" value="/camera_down/rgb/image_raw"/>
    <param name="depth_topic" value="/camera_down/depth/image_raw"/>
    <param name="camera_info_topic" value="/camera_down/rgb/camera_info"/>
    <param name="safety_cost_table_topic" value="$(arg safety_cost_table_topic)"/>
  </node>
  <node pkg="safe_locomotion" type="material_segmentation" name="camera_front_segmentation" output="screen"
        respawn="true">
    <rosparam command="load" file="$(find safe_locomotion)/config/material_segmentation.yaml"/>
    <param name="model_path" value="$(arg model_path)"/>
    <param name="model_description" value="$(arg model_description)"/>
    <param name="threads" value="$(arg threads)"/>
    <param name="rgb_topic" value="/camera_front/rgb/image_raw"/>
    <param name="depth_topic" value="/camera_front/depth/image_raw"/>
    <param name="camera_info_topic" value="/camera_front/rgb/camera_info"/>
    <param name="safety_cost_table_topic" value="$(arg safety_cost_table_topic)"/>
  </node>
  <node if="$(arg mapping)" pkg="safe_locomotion" type="semantic_mapping" name="semantic_mapping" output="screen"
        respawn="true">
    <rosparam command="load" file="$(find safe_locomotion)/config/semantic_mapping.yaml"/>
  </node>
</launch>
