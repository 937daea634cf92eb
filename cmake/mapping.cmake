# Semantic 3D map on OctoMap (labelled clouds -> label distribution per voxel -> the planner's 2.5D
# terrain): ROS-free.
find_package(octomap REQUIRED)
include_directories(SYSTEM ${OCTOMAP_INCLUDE_DIRS})  # the mapping headers use OctoMap types

add_library(${PROJECT_NAME}_mapping src/mapping/direction_range_image.cpp src/mapping/semantic_octomap.cpp
            src/mapping/terrain_gap_fill.cpp)
target_include_directories(${PROJECT_NAME}_mapping PUBLIC ${CORE_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_mapping PUBLIC ${PROJECT_NAME}_terrain ${OCTOMAP_LIBRARIES} ${PCL_LIBRARIES})

if(CATKIN_ENABLE_TESTING)
  foreach(mapping_test test_direction_range_image test_semantic_octomap test_terrain_gap_fill)
    catkin_add_gtest(${mapping_test} test/mapping/${mapping_test}.cpp WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    target_link_libraries(${mapping_test} ${PROJECT_NAME}_mapping)
  endforeach()
  # The whole chain on the Fig. 9 scene: sim cameras -> segmenter -> labelled clouds -> map -> terrain
  # (its labels against the ground truth), and the planner's choices on that terrain.
  catkin_add_gtest(test_fig9_first_look test/mapping/test_fig9_first_look.cpp test/mapping/first_look.cpp
                   WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  target_link_libraries(test_fig9_first_look ${PROJECT_NAME}_mapping ${PROJECT_NAME}_perception ${PROJECT_NAME}_sim)
  catkin_add_gtest(test_fig9_perceived_plan test/mapping/test_fig9_perceived_plan.cpp test/mapping/first_look.cpp
                   WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  target_link_libraries(test_fig9_perceived_plan ${PROJECT_NAME}_mapping ${PROJECT_NAME}_perception ${PROJECT_NAME}_sim
                        ${PROJECT_NAME}_planner)
endif()

install(TARGETS ${PROJECT_NAME}_mapping
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)

# Benchmark (plain executable; run from the package root of a Release build): frames/s, mIoU, insertion time.
add_executable(segmentation_bench bench/segmentation_bench.cpp)
target_link_libraries(segmentation_bench ${PROJECT_NAME}_mapping ${PROJECT_NAME}_perception ${PROJECT_NAME}_sim)
install(TARGETS segmentation_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
