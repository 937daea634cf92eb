# Walking and stance control in simulation: the control library's WalkingController hosted in the
# sim library's per-step hook (ROS-free gtests; run from the package root).
if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_walking_controller test/walking/test_walking_controller.cpp WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  target_link_libraries(test_walking_controller ${PROJECT_NAME}_control)
  foreach(name walking_flat walking_block stance)
    catkin_add_gtest(test_${name} test/walking/test_${name}.cpp WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    target_link_libraries(test_${name} ${PROJECT_NAME}_control ${PROJECT_NAME}_sim)
  endforeach()
endif()

# Benchmark (plain executable; run from the package root of a Release build): walking speed, sole
# error and controller cost per tick in simulation.
add_executable(walking_bench bench/walking_bench.cpp)
target_link_libraries(walking_bench ${PROJECT_NAME}_control ${PROJECT_NAME}_sim)
install(TARGETS walking_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
