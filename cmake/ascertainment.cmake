# Foothold ascertainment in simulation (paper section III, Tables III-IV): the controller host's
# balancer and the 7-stage motion generator on the simulated CHIDORI, through one shared rig
# (test/support/ascertainment_rig.*) for the tests and the bench. ROS-free; run from the package root.
add_library(${PROJECT_NAME}_ascertainment_support STATIC test/support/ascertainment_rig.cpp)
target_include_directories(${PROJECT_NAME}_ascertainment_support PUBLIC test/support)
target_link_libraries(${PROJECT_NAME}_ascertainment_support PUBLIC ${PROJECT_NAME}_test_support)

if(CATKIN_ENABLE_TESTING)
  foreach(name ascertainment_table3 ascertainment_safety ascertainment_methods)
    catkin_add_gtest(test_${name} test/ascertainment/test_${name}.cpp WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    target_link_libraries(test_${name} ${PROJECT_NAME}_ascertainment_support)
  endforeach()
endif()

# Benchmark (plain executable; run from the package root of a Release build): wall and simulated
# time of one ascertainment and its k error, paper and fast profiles.
add_executable(ascertainment_bench bench/ascertainment_bench.cpp)
target_link_libraries(ascertainment_bench ${PROJECT_NAME}_ascertainment_support)
install(TARGETS ascertainment_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
