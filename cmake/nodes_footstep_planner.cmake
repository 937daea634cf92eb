# footstep_planner: ROS wrapper of the planner (conversions, markers, node class) and node main.
add_library(${PROJECT_NAME}_planner_ros
  src/ros/footstep_markers.cpp
  src/ros/footstep_planner_ros.cpp
  src/ros/planner_conversions.cpp
)
add_dependencies(${PROJECT_NAME}_planner_ros ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
target_link_libraries(${PROJECT_NAME}_planner_ros ${PROJECT_NAME}_planner ${PROJECT_NAME}_scenario ${catkin_LIBRARIES})

add_executable(footstep_planner src/nodes/footstep_planner_node.cpp)
target_link_libraries(footstep_planner ${PROJECT_NAME}_planner_ros ${catkin_LIBRARIES})

install(TARGETS footstep_planner ${PROJECT_NAME}_planner_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  add_rostest_gtest(test_footstep_planner_node test/ros/footstep_planner.test test/ros/test_footstep_planner_node.cpp)
  target_link_libraries(test_footstep_planner_node ${catkin_LIBRARIES})
  add_dependencies(test_footstep_planner_node footstep_planner ${${PROJECT_NAME}_EXPORTED_TARGETS})
endif()
