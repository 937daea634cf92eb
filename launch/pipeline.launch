<launch>
  <!-- The whole pipeline in simulation: chidori_sim in a world (sim.launch), the safety-cost
       database, material segmentation of both waist cameras and the semantic map they feed
       (material_segmentation.launch), the footstep planner on the terrain the robot perceives
       (semantic_mapping's terrain_cloud replaces its map; no scenario file: plan with
       use_current_start from where the robot stands), and the foothold ascertainment motion.
       The scenario file is the simulator's world only: the planner never reads it here. -->
  <arg name="world" default="fig9"/>
  <arg name="rate" default="1.0"/>
  <arg name="headless" default="true"/>
  <arg name="database_path" default=""/>
  <arg name="segmentation_threads" default="1"/>
  <arg name="ascertainment" default="true"/>

  <include file="$(find safe_locomotion)/launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="rate" value="$(arg rate)"/>
    <arg name="headless" value="$(arg headless)"/>
  </include>
  <include file="$(find safe_locomotion)/launch/safety_cost_db.launch">
    <arg name="database_path" value="$(arg database_path)"/>
  </include>
  <!-- Perception: labels, costs and labelled clouds per camera; /semantic_mapping/terrain_cloud. -->
  <include file="$(find safe_locomotion)/launch/material_segmentation.launch">
    <arg name="threads" value="$(arg segmentation_threads)"/>
  </include>
  <!-- The planner's terrain is the perceived one; its class names are the model's
       (models/material_fcn8s.yaml, as in config/semantic_mapping.yaml). -->
  <include file="$(find safe_locomotion)/launch/footstep_planner.launch">
    <arg name="world" value=""/>
    <arg name="cloud_topic" value="/semantic_mapping/terrain_cloud"/>
    <arg name="cloud_replaces_map" value="true"/>
    <arg name="class_names" value="[floor, metal_frame, board, sponge, debris, robot, unknown]"/>
  </include>
  <include if="$(arg ascertainment)" file="$(find safe_locomotion)/launch/foothold_ascertainment.launch"/>
</launch>
