cmake_minimum_required(VERSION 3.16)
project(safe_locomotion)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(catkin REQUIRED COMPONENTS
  actionlib
  actionlib_msgs
  cv_bridge
  diagnostic_msgs
  diagnostic_updater
  dynamic_reconfigure
  geometry_msgs
  message_filters
  message_generation
  pcl_conversions
  roscpp
  rosgraph_msgs
  roslib
  sensor_msgs
  std_msgs
  tf2
  tf2_eigen
  tf2_geometry_msgs
  tf2_ros
  visualization_msgs
)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLITE3 REQUIRED sqlite3)

# Python package src/safe_locomotion (node clients for tools and rostests); before generate_messages.
catkin_python_setup()

# ---- interfaces (msg/ srv/ action/) ----
add_message_files(FILES
  AscertainmentResult.msg
  AscertainmentSample.msg
  AscertainmentTrial.msg
  BalancerCommand.msg
  BalancerState.msg
  BodyContact.msg
  BodyContactArray.msg
  Footstep.msg
  FootstepArray.msg
  MaterialCost.msg
  MaterialCostArray.msg
  PlanStatistics.msg
  StanceCommand.msg
  Status.msg
)
add_service_files(FILES
  AscertainFoothold.srv
  ExportDatabase.srv
  GetMaterialCost.srv
  ImportDatabase.srv
  ListMaterialCosts.srv
  PlanFootsteps.srv
  RecordTrial.srv
  ResetDatabase.srv
  ResetSimulation.srv
  SetMaterialCost.srv
  StepSimulation.srv
)
add_action_files(FILES
  AscertainFoothold.action
  ExecuteFootsteps.action
  Navigate.action
  PlanFootsteps.action
)
generate_messages(DEPENDENCIES actionlib_msgs geometry_msgs std_msgs)
generate_dynamic_reconfigure_options(cfg/FootholdAscertainment.cfg cfg/FootstepPlanner.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES
    ${PROJECT_NAME}_common
    ${PROJECT_NAME}_robot
    ${PROJECT_NAME}_scenario
    ${PROJECT_NAME}_safety
    ${PROJECT_NAME}_safety_storage
    ${PROJECT_NAME}_terrain
    ${PROJECT_NAME}_planner
    ${PROJECT_NAME}_control
    ${PROJECT_NAME}_sim
    ${PROJECT_NAME}_perception
    ${PROJECT_NAME}_mapping
  CATKIN_DEPENDS
    actionlib actionlib_msgs diagnostic_msgs diagnostic_updater dynamic_reconfigure geometry_msgs message_runtime roscpp rosgraph_msgs roslib sensor_msgs std_msgs tf2
    tf2_eigen tf2_geometry_msgs tf2_ros visualization_msgs
)

# Core libraries are ROS-free: they see only these include directories.
set(CORE_INCLUDE_DIRS include ${EIGEN3_INCLUDE_DIR})

# One file per module: the ROS-free core library, its gtests, and its benchmark.
include(cmake/common.cmake)
include(cmake/robot.cmake)
include(cmake/scenario.cmake)
include(cmake/safety.cmake)
include(cmake/safety_storage.cmake)
include(cmake/terrain.cmake)
include(cmake/planner.cmake)
include(cmake/control.cmake)
include(cmake/sim.cmake)
include(cmake/walking.cmake)
include(cmake/ascertainment.cmake)
include(cmake/perception.cmake)
include(cmake/mapping.cmake)
# ROS wrappers and nodes: one file per node family, after ros.cmake makes ROS headers visible.
include(cmake/ros.cmake)
# scripts/setup, demo and test are developer entry points run from the source tree, not installed tools
# (installed tools are listed in catkin_install_python).
#catkin_lint: ignore uninstalled_script
include(cmake/nodes_safety_cost_db.cmake)
include(cmake/nodes_chidori_sim.cmake)
include(cmake/nodes_footstep_planner.cmake)
include(cmake/nodes_material_segmentation.cmake)
include(cmake/nodes_foothold_ascertainment.cmake)

install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)
install(DIRECTORY config launch
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}
)
