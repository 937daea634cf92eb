# safety_cost_db: wrapper class and node main.
add_library(${PROJECT_NAME}_safety_ros
  src/ros/safety_conversions.cpp
  src/ros/safety_cost_db_ros.cpp
)
add_dependencies(${PROJECT_NAME}_safety_ros ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
target_link_libraries(${PROJECT_NAME}_safety_ros ${PROJECT_NAME}_safety_storage ${catkin_LIBRARIES})

add_executable(safety_cost_db src/nodes/safety_cost_db_node.cpp)
target_link_libraries(safety_cost_db ${PROJECT_NAME}_safety_ros ${catkin_LIBRARIES})

if(CATKIN_ENABLE_TESTING)
  add_rostest(test/ros/safety_cost_db.test)
  add_rostest(test/ros/safety_cost_db_durability.test)
  add_rostest(test/ros/safety_cost_db_bad_file.test)
  add_rostest(test/ros/safety_cost_db_fuzz.test)
endif()

install(TARGETS ${PROJECT_NAME}_safety_ros safety_cost_db
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)

catkin_install_python(PROGRAMS scripts/print_safety_costs scripts/plan_footsteps
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
