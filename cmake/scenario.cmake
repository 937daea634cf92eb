# Scenario files (config/worlds/*.yaml): the ROS-free loader shared by simulator, planner and tests.
add_library(${PROJECT_NAME}_scenario
  src/scenario/scenario_loader.cpp
  src/scenario/yaml_field.cpp
)
target_include_directories(${PROJECT_NAME}_scenario PUBLIC ${CORE_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_scenario PUBLIC ${PROJECT_NAME}_common yaml-cpp)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_scenario_loader test/scenario/test_scenario_loader.cpp
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  target_link_libraries(test_scenario_loader ${PROJECT_NAME}_scenario)
endif()

install(TARGETS ${PROJECT_NAME}_scenario
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
