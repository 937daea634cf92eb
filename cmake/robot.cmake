# The robot description (URDF tree and masses via urdfdom, hardware facts from the robot YAML) and
# the robot interface the controller host reads and writes: ROS-free. The project's one urdfdom lookup.
find_package(urdfdom REQUIRED)

add_library(${PROJECT_NAME}_robot
  src/robot/robot_description.cpp
  src/robot/robot_hardware.cpp
  src/robot/robot_model.cpp
  src/robot/step_envelope.cpp
)
target_include_directories(${PROJECT_NAME}_robot PUBLIC ${CORE_INCLUDE_DIRS})
target_include_directories(${PROJECT_NAME}_robot SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_robot PUBLIC ${PROJECT_NAME}_common PRIVATE ${urdfdom_LIBRARIES})

install(TARGETS ${PROJECT_NAME}_robot
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  # Read urdf/chidori.urdf, config/chidori_robot.yaml and config/chidori_footsteps.yaml.
  catkin_add_gtest(test_robot_description test/robot/test_robot_description.cpp test/robot/test_step_envelope.cpp
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  target_link_libraries(test_robot_description ${PROJECT_NAME}_robot)
endif()
