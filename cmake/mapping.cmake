# Semantic 3D map on OctoMap (labelled clouds -> label distribution per voxel -> the planner's 2.5D
# terrain): ROS-free.
find_package(octomap REQUIRED)
include_directories(SYSTEM ${OCTOMAP_INCLUDE_DIRS})  # the mapping headers use OctoMap types

add_library(${PROJECT_NAME}_mapping src/mapping/semantic_octomap.cpp)
target_include_directories(${PROJECT_NAME}_mapping PUBLIC ${CORE_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_mapping PUBLIC ${PROJECT_NAME}_terrain ${OCTOMAP_LIBRARIES} ${PCL_LIBRARIES})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_semantic_octomap test/mapping/test_semantic_octomap.cpp WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  target_link_libraries(test_semantic_octomap ${PROJECT_NAME}_mapping)
  # The whole chain on the Fig. 9 scene: sim cameras -> segmenter -> labelled clouds -> map -> terrain.
  catkin_add_gtest(test_fig9_first_look test/mapping/test_fig9_first_look.cpp WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  target_link_libraries(test_fig9_first_look ${PROJECT_NAME}_mapping ${PROJECT_NAME}_perception ${PROJECT_NAME}_sim)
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
