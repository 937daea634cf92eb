# The safety-cost database: SQLite file, schema and migrations, file handling, YAML export/import.
# ROS-free; the mathematics and the validation are the safety library's.
add_library(${PROJECT_NAME}_safety_storage
  src/safety_storage/database_file.cpp
  src/safety_storage/database_schema.cpp
  src/safety_storage/database_yaml.cpp
  src/safety_storage/file_permissions.cpp
  src/safety_storage/safety_cost_database.cpp
  src/safety_storage/sqlite_statement.cpp
  src/safety_storage/text_file.cpp
)
target_include_directories(${PROJECT_NAME}_safety_storage PUBLIC ${CORE_INCLUDE_DIRS})
target_include_directories(${PROJECT_NAME}_safety_storage PRIVATE ${SQLITE3_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_safety_storage PUBLIC ${PROJECT_NAME}_safety PRIVATE ${SQLITE3_LIBRARIES} yaml-cpp)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_safety_cost_database test/safety_storage/test_safety_cost_database.cpp)
  target_link_libraries(test_safety_cost_database ${PROJECT_NAME}_safety_storage ${SQLITE3_LIBRARIES})
endif()

install(TARGETS ${PROJECT_NAME}_safety_storage
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
