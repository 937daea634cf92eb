# ODE simulation of CHIDORI (robot from urdf/chidori.urdf, world from config/worlds/*.yaml),
# F/T sensors, IMU and ray-cast RGBD cameras: ROS-free.
pkg_check_modules(ODE REQUIRED ode)
find_package(Threads REQUIRED)  # camera frames render on a worker thread

add_library(${PROJECT_NAME}_sim
  src/sim/ball_joints.cpp
  src/sim/body_contacts.cpp
  src/sim/contact_generation.cpp
  src/sim/contact_model.cpp
  src/sim/depth_dropout.cpp
  src/sim/environment_builder.cpp
  src/sim/ray_cast_camera.cpp
  src/sim/robot_builder.cpp
  src/sim/robot_scene_view.cpp
  src/sim/sensor_errors.cpp
  src/sim/sim_config.cpp
  src/sim/simulated_robot.cpp
  src/sim/simulator.cpp
)
target_include_directories(${PROJECT_NAME}_sim PUBLIC ${CORE_INCLUDE_DIRS})
target_include_directories(${PROJECT_NAME}_sim SYSTEM PRIVATE ${ODE_INCLUDE_DIRS})
target_compile_definitions(${PROJECT_NAME}_sim PRIVATE dDOUBLE)
target_link_libraries(${PROJECT_NAME}_sim PUBLIC ${PROJECT_NAME}_robot ${PROJECT_NAME}_scenario yaml-cpp PRIVATE ${ODE_LIBRARIES} Threads::Threads)

if(CATKIN_ENABLE_TESTING)
  foreach(sim_test test_robot_model test_contact_model test_sim_config test_camera test_standing test_stiffness
                   test_free_object test_determinism test_worlds test_sensor_models test_body_contacts)
    catkin_add_gtest(${sim_test} test/sim/${sim_test}.cpp WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    target_link_libraries(${sim_test} ${PROJECT_NAME}_sim)
  endforeach()
  # Whole-body contact in a walk (the walking rig of cmake/walking.cmake).
  catkin_add_gtest(test_walking_body_contact test/sim/test_walking_body_contact.cpp WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  target_link_libraries(test_walking_body_contact ${PROJECT_NAME}_test_support)
endif()

# Benchmark (plain executable; run from the package root of a Release build): real-time factors.
add_executable(sim_bench bench/sim_bench.cpp)
target_link_libraries(sim_bench ${PROJECT_NAME}_sim)
install(TARGETS sim_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(TARGETS ${PROJECT_NAME}_sim
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(DIRECTORY urdf
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}
)
