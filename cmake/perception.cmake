# Material segmentation: the dataset tool (renders training images through the simulator's
# cameras) and the ROS-free perception library (OpenCV DNN segmenter, cost image, labelled cloud).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs dnn)

# Dataset tool: scripts/make_dataset runs it from the package root.
add_executable(make_dataset tools/make_dataset.cpp tools/random_scene.cpp)
target_include_directories(make_dataset SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(make_dataset ${PROJECT_NAME}_sim ${OpenCV_LIBS})
install(TARGETS make_dataset RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
