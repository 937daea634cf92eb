# ROS wrappers (src/ros) and thin node mains (src/nodes). Only targets defined from here on see ROS headers.
include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR})
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
endif()
