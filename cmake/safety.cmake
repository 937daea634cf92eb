# Stiffness (Eq. 5), safety cost (Eq. 6) and the SQLite safety-cost database: ROS-free.
add_library(${PROJECT_NAME}_safety
  src/safety/database_file.cpp
  src/safety/database_schema.cpp
  src/safety/database_yaml.cpp
  src/safety/robust_statistics.cpp
  src/safety/safety_cost.cpp
  src/safety/safety_cost_database.cpp
  src/safety/sqlite_statement.cpp
  src/safety/stiffness_estimator.cpp
  src/safety/text_file.cpp
  src/safety/trial_validation.cpp
)
target_include_directories(${PROJECT_NAME}_safety PUBLIC ${CORE_INCLUDE_DIRS})
target_include_directories(${PROJECT_NAME}_safety PRIVATE ${SQLITE3_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_safety PRIVATE ${SQLITE3_LIBRARIES} yaml-cpp)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_safety_cost test/safety/test_safety_cost.cpp)
  target_link_libraries(test_safety_cost ${PROJECT_NAME}_safety)
  catkin_add_gtest(test_stiffness_estimator test/safety/test_stiffness_estimator.cpp)
  target_link_libraries(test_stiffness_estimator ${PROJECT_NAME}_safety)
  catkin_add_gtest(test_safety_cost_database test/safety/test_safety_cost_database.cpp)
  target_link_libraries(test_safety_cost_database ${PROJECT_NAME}_safety ${SQLITE3_LIBRARIES})
endif()

install(TARGETS ${PROJECT_NAME}_safety
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
