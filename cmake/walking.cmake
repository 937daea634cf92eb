# Walking and stance control in simulation: the controller host driving the simulated robot through
# the robot interface, with one shared rig (test/support) for the tests and the bench. ROS-free;
# run from the package root.
add_library(${PROJECT_NAME}_test_support STATIC test/support/envelope_trials.cpp test/support/planned_walk.cpp
  test/support/walking_rig.cpp)
target_include_directories(${PROJECT_NAME}_test_support PUBLIC test/support)
target_link_libraries(${PROJECT_NAME}_test_support PUBLIC ${PROJECT_NAME}_control ${PROJECT_NAME}_sim ${PROJECT_NAME}_planner)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_walking_controller test/walking/test_walking_controller.cpp WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  target_link_libraries(test_walking_controller ${PROJECT_NAME}_control)
  foreach(name walking_flat walking_block stance)
    catkin_add_gtest(test_${name} test/walking/test_${name}.cpp WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    target_link_libraries(test_${name} ${PROJECT_NAME}_test_support)
  endforeach()
  # The planner's successor set, walked (the step envelope is what the robot walks).
  catkin_add_gtest(test_walking_envelope test/walking/test_walking_envelope.cpp WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  target_link_libraries(test_walking_envelope ${PROJECT_NAME}_test_support ${PROJECT_NAME}_planner)
  # The planner's own plans walked (flat jsk grid goals, fig6, fig9, stairs): all of them in
  # planned_walks_check, which scripts/soak --planned runs over noise seeds; the suite's
  # test_walking_planned runs the ones that pass at every seed tried (stairs, fig6, fig9).
  catkin_add_executable_with_gtest(planned_walks_check test/walking/test_planned_walks.cpp EXCLUDE_FROM_ALL)
  target_link_libraries(planned_walks_check ${PROJECT_NAME}_test_support ${PROJECT_NAME}_planner)
  catkin_add_gtest(test_walking_planned test/walking/test_planned_walks.cpp WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  target_link_libraries(test_walking_planned ${PROJECT_NAME}_test_support ${PROJECT_NAME}_planner)
  target_compile_definitions(test_walking_planned PRIVATE PLANNED_WALKS_SUITE)
endif()

# Benchmark (plain executable; run from the package root of a Release build): walking speed, sole
# error, estimate error and the controller host's cost per tick in simulation.
add_executable(walking_bench bench/walking_bench.cpp)
target_link_libraries(walking_bench ${PROJECT_NAME}_test_support)
install(TARGETS walking_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
