# Types and helpers every core module shares (Leg, angles and poses, the status codes of
# msg/Status.msg, the YAML configuration reader): ROS-free.
add_library(${PROJECT_NAME}_common
  src/common/angles.cpp
  src/common/status.cpp
  src/common/text_check.cpp
  src/common/text_file.cpp
  src/common/yaml_reader.cpp
)
target_include_directories(${PROJECT_NAME}_common PUBLIC ${CORE_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_common PUBLIC yaml-cpp)

install(TARGETS ${PROJECT_NAME}_common
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  # Reads msg/Status.msg and scans the core sources, relative to the package root.
  catkin_add_gtest(test_common test/common/test_angles.cpp test/common/test_status.cpp test/common/test_yaml_reader.cpp test/common/test_text_file.cpp
    test/common/test_core_is_ros_free.cpp
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  target_link_libraries(test_common ${PROJECT_NAME}_common)
endif()
