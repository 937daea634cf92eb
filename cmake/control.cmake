# Walking and stance control (ZMP preview gait, leg IK, stance mode, balance monitor, state
# estimation, the controller host on the robot interface) and the foothold ascertainment (motion
# generator, reference force balancer, Eq. 1-4; Eq. 5-6 from the safety library): ROS-free.
add_library(${PROJECT_NAME}_control
  src/control/ascertainment_config.cpp
  src/control/ascertainment_motion.cpp
  src/control/balance_monitor.cpp
  src/control/body_ik.cpp
  src/control/body_mass_model.cpp
  src/control/cog_shift.cpp
  src/control/controller_host.cpp
  src/control/cop_stabilizer.cpp
  src/control/force_balancer.cpp
  src/control/gait_generator.cpp
  src/control/gait_plan.cpp
  src/control/landing_feedback.cpp
  src/control/leg_geometry.cpp
  src/control/leg_joint_trig.cpp
  src/control/leg_kinematics.cpp
  src/control/preview_controller.cpp
  src/control/reference_force_updater.cpp
  src/control/riccati.cpp
  src/control/stance_mode.cpp
  src/control/state_estimator.cpp
  src/control/stepping_guard.cpp
  src/control/support_polygon.cpp
  src/control/swing_trajectory.cpp
  src/control/walking_config.cpp
  src/control/walking_controller.cpp
  src/control/zmp_limit.cpp
)
target_include_directories(${PROJECT_NAME}_control PUBLIC ${CORE_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_control PUBLIC ${PROJECT_NAME}_robot ${PROJECT_NAME}_safety ${PROJECT_NAME}_common PRIVATE yaml-cpp)

install(TARGETS ${PROJECT_NAME}_control
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  foreach(name preview_controller gait_generator leg_kinematics stance_mode balance_monitor landing_feedback
               state_estimator reference_force_updater cog_shift zmp_limit stepping_guard force_balancer
               cop_stabilizer unit_axis_rotation recent_answers)
    catkin_add_gtest(test_control_${name} test/control/test_${name}.cpp)
    target_link_libraries(test_control_${name} ${PROJECT_NAME}_control)
  endforeach()
  # These read urdf/chidori.urdf or config/walking_controller.yaml, relative to the package root.
  foreach(name leg_geometry_urdf walking_ik walking_config controller_host ascertainment_motion body_mass_model)
    catkin_add_gtest(test_control_${name} test/control/test_${name}.cpp WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    target_link_libraries(test_control_${name} ${PROJECT_NAME}_control)
  endforeach()
endif()

# Per-tick cost of the pure-math walking core (run from the package root).
add_executable(walking_core_bench bench/walking_core_bench.cpp)
target_link_libraries(walking_core_bench ${PROJECT_NAME}_control)
install(TARGETS walking_core_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
