# A* footstep planner with safety cost (Eq. 9, Eq. 10): ROS-free, on the terrain library.
add_library(${PROJECT_NAME}_planner
  src/planner/footstep_graph.cpp
  src/planner/footstep_model.cpp
  src/planner/footstep_planner.cpp
  src/planner/heuristic_reuse.cpp
  src/planner/heuristics.cpp
  src/planner/lattice_successors.cpp
  src/planner/planner_parameters.cpp
)
target_include_directories(${PROJECT_NAME}_planner PUBLIC ${CORE_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_planner PUBLIC ${PROJECT_NAME}_terrain ${PROJECT_NAME}_robot ${PROJECT_NAME}_common PRIVATE yaml-cpp)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_footstep_planner test/planner/test_footstep_model.cpp test/planner/test_footstep_planner.cpp
    test/planner/test_planner_interrupts.cpp test/planner/test_planner_optimality.cpp test/planner/test_radix_heap.cpp
    test/planner/test_swing_clearance.cpp test/planner/test_heading_symmetry.cpp
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  target_link_libraries(test_footstep_planner ${PROJECT_NAME}_planner ${PROJECT_NAME}_scenario)
  target_include_directories(test_footstep_planner PRIVATE test/support)  # planner_scenes.hpp, shared with the bench
endif()

# Benchmark (plain executable; run it from a Release build): prints medians and ratios.
add_executable(planner_bench bench/planner_bench.cpp)
target_link_libraries(planner_bench ${PROJECT_NAME}_planner ${PROJECT_NAME}_scenario)
target_include_directories(planner_bench PRIVATE test/support)

install(TARGETS ${PROJECT_NAME}_planner
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS planner_bench
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
