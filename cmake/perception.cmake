# Material segmentation: the dataset tool (renders training images through the simulator's
# cameras) and the ROS-free perception library (OpenCV DNN segmenter, cost image, labelled cloud).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs dnn)

# Dataset tool: scripts/make_dataset runs it from the package root.
add_executable(make_dataset tools/make_dataset.cpp tools/random_scene.cpp)
target_include_directories(make_dataset SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(make_dataset ${PROJECT_NAME}_sim ${OpenCV_LIBS})
install(TARGETS make_dataset RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

find_package(PCL REQUIRED COMPONENTS common filters)
# The perception and mapping headers use OpenCV and PCL types: every later target may include them.
include_directories(SYSTEM ${OpenCV_INCLUDE_DIRS} ${PCL_INCLUDE_DIRS})

add_library(${PROJECT_NAME}_perception
  src/perception/cost_image.cpp
  src/perception/labelled_cloud.cpp
  src/perception/material_segmenter.cpp
  src/perception/segmenter_config.cpp
  src/perception/transposed_convolution.cpp
)
target_include_directories(${PROJECT_NAME}_perception PUBLIC ${CORE_INCLUDE_DIRS})
target_compile_definitions(${PROJECT_NAME}_perception PUBLIC ${PCL_DEFINITIONS})
target_link_libraries(${PROJECT_NAME}_perception PUBLIC ${PROJECT_NAME}_terrain ${OpenCV_LIBS} ${PCL_LIBRARIES} PRIVATE yaml-cpp)

if(CATKIN_ENABLE_TESTING)
  foreach(perception_test test_material_segmenter test_cost_image test_labelled_cloud test_transposed_convolution)
    catkin_add_gtest(${perception_test} test/perception/${perception_test}.cpp WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    target_link_libraries(${perception_test} ${PROJECT_NAME}_perception ${PROJECT_NAME}_sim)
  endforeach()
endif()

install(TARGETS ${PROJECT_NAME}_perception
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(DIRECTORY models
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}
)
