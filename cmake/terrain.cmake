# 2.5D labelled terrain map, scenario rasteriser, point-cloud fusion and sole queries: ROS-free.
add_library(${PROJECT_NAME}_terrain
  src/terrain/safety_cost_table.cpp
  src/terrain/scenario_rasterizer.cpp
  src/terrain/sole_evaluator.cpp
  src/terrain/sole_footprint.cpp
  src/terrain/swing_corridor.cpp
  src/terrain/terrain_change.cpp
  src/terrain/terrain_fusion.cpp
  src/terrain/terrain_map.cpp
)
target_include_directories(${PROJECT_NAME}_terrain PUBLIC ${CORE_INCLUDE_DIRS})

install(TARGETS ${PROJECT_NAME}_terrain
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_terrain test/terrain/test_terrain_map.cpp test/terrain/test_sole_evaluator.cpp
    test/terrain/test_terrain_change.cpp test/terrain/test_terrain_fusion.cpp)
  target_link_libraries(test_terrain ${PROJECT_NAME}_terrain)
endif()
