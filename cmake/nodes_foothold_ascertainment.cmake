# foothold_ascertainment: wrapper class and node main (the motion generator on the driver's topics).
add_library(${PROJECT_NAME}_ascertainment_ros src/ros/foothold_ascertainment_ros.cpp)
add_dependencies(${PROJECT_NAME}_ascertainment_ros ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
target_link_libraries(${PROJECT_NAME}_ascertainment_ros ${PROJECT_NAME}_control ${catkin_LIBRARIES})

add_executable(foothold_ascertainment src/nodes/foothold_ascertainment_node.cpp)
target_link_libraries(foothold_ascertainment ${PROJECT_NAME}_ascertainment_ros ${catkin_LIBRARIES})

if(CATKIN_ENABLE_TESTING)
  add_rostest(test/ros/foothold_ascertainment.test DEPENDENCIES foothold_ascertainment chidori_sim safety_cost_db)
endif()

install(TARGETS foothold_ascertainment ${PROJECT_NAME}_ascertainment_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)

catkin_install_python(PROGRAMS scripts/plot_ascertainment
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
