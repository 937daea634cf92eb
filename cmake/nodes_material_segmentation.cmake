# material_segmentation: ROS wrapper of the perception library and node main.
add_library(${PROJECT_NAME}_perception_ros src/ros/material_segmentation_ros.cpp)
add_dependencies(${PROJECT_NAME}_perception_ros ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
# planner_ros for its MaterialCostArray -> SafetyCostTable conversion (the planner reads the table the same way).
target_link_libraries(${PROJECT_NAME}_perception_ros ${PROJECT_NAME}_perception ${PROJECT_NAME}_planner_ros
                      ${catkin_LIBRARIES})

add_executable(material_segmentation src/nodes/material_segmentation_node.cpp)
target_link_libraries(material_segmentation ${PROJECT_NAME}_perception_ros ${catkin_LIBRARIES})

install(TARGETS material_segmentation ${PROJECT_NAME}_perception_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  add_rostest_gtest(test_material_segmentation_node test/ros/material_segmentation.test
                    test/ros/test_material_segmentation_node.cpp)
  target_link_libraries(test_material_segmentation_node ${PROJECT_NAME}_sim ${catkin_LIBRARIES})
  add_dependencies(test_material_segmentation_node ${${PROJECT_NAME}_EXPORTED_TARGETS} material_segmentation)
endif()

# semantic_mapping: the semantic OctoMap fed by the segmentation nodes' clouds; its terrain cloud is
# footstep_planner's cloud_topic input.
add_library(${PROJECT_NAME}_mapping_ros src/ros/semantic_mapping_ros.cpp)
add_dependencies(${PROJECT_NAME}_mapping_ros ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
target_link_libraries(${PROJECT_NAME}_mapping_ros ${PROJECT_NAME}_mapping ${catkin_LIBRARIES})

add_executable(semantic_mapping src/nodes/semantic_mapping_node.cpp)
target_link_libraries(semantic_mapping ${PROJECT_NAME}_mapping_ros ${catkin_LIBRARIES})

install(TARGETS ${PROJECT_NAME}_mapping_ros semantic_mapping
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  # The real segmentation and mapping nodes on rendered frames: terrain frame and stamp, no robot in
  # it, a vanished foothold cleared.
  add_rostest_gtest(test_semantic_mapping_node test/ros/semantic_mapping.test test/ros/test_semantic_mapping_node.cpp)
  target_link_libraries(test_semantic_mapping_node ${PROJECT_NAME}_sim ${catkin_LIBRARIES})
  add_dependencies(test_semantic_mapping_node ${${PROJECT_NAME}_EXPORTED_TARGETS} material_segmentation
                   semantic_mapping)
  # The full pipeline (launch/pipeline.launch, Fig. 9): the planner's first plan on the perceived terrain.
  add_rostest(test/ros/pipeline_plan.test
              DEPENDENCIES chidori_sim safety_cost_db material_segmentation semantic_mapping footstep_planner)
  # Hostile requests to footstep_planner and hostile inputs to material_segmentation and
  # semantic_mapping (Python; scripts/soak --fuzz runs it longer).
  add_rostest(test/ros/hostile_perception_planning.test
              DEPENDENCIES footstep_planner material_segmentation semantic_mapping)
endif()
