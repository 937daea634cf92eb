# chidori_sim: ROS driver of the ODE simulation (wrapper class and node main).
add_library(${PROJECT_NAME}_sim_ros
  src/ros/balancer_ros.cpp
  src/ros/chidori_sim_ros.cpp
  src/ros/controller_host_ros.cpp
  src/ros/publish_queue.cpp
)
add_dependencies(${PROJECT_NAME}_sim_ros ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
target_link_libraries(${PROJECT_NAME}_sim_ros ${PROJECT_NAME}_sim ${PROJECT_NAME}_control ${catkin_LIBRARIES})

add_executable(chidori_sim src/nodes/chidori_sim_node.cpp)
target_link_libraries(chidori_sim ${PROJECT_NAME}_sim_ros ${catkin_LIBRARIES})

if(CATKIN_ENABLE_TESTING)
  # The stepping loop's publishing thread, without ROS.
  catkin_add_gtest(test_publish_queue test/ros/test_publish_queue.cpp src/ros/publish_queue.cpp)
  add_rostest_gtest(test_chidori_sim_node test/ros/chidori_sim.test test/ros/test_chidori_sim_node.cpp)
  target_link_libraries(test_chidori_sim_node ${catkin_LIBRARIES})
  add_dependencies(test_chidori_sim_node chidori_sim ${${PROJECT_NAME}_EXPORTED_TARGETS})
  add_rostest_gtest(test_execute_footsteps test/ros/execute_footsteps.test test/ros/test_execute_footsteps.cpp)
  target_link_libraries(test_execute_footsteps ${catkin_LIBRARIES})
  add_dependencies(test_execute_footsteps chidori_sim ${${PROJECT_NAME}_EXPORTED_TARGETS})
  # Hostile requests to every interface of chidori_sim (Python; scripts/soak --fuzz runs it longer).
  add_rostest(test/ros/hostile_chidori_sim.test DEPENDENCIES chidori_sim)
  # Paper section V-C: walk to the sponge, press it, replan, walk to the metal frame, press it.
  add_rostest(test/ros/fig9_ascertainment.test DEPENDENCIES chidori_sim safety_cost_db footstep_planner foothold_ascertainment)
  # The planner's Fig. 9 plan across the metal frame, walked through the real nodes.
  add_rostest(test/ros/fig9_walk.test DEPENDENCIES chidori_sim safety_cost_db footstep_planner)
endif()

install(TARGETS chidori_sim ${PROJECT_NAME}_sim_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
