# Stiffness (Eq. 5), safety cost (Eq. 6), robust statistics, trial and text validation: ROS-free, no SQLite.
add_library(${PROJECT_NAME}_safety
  src/safety/robust_statistics.cpp
  src/safety/safety_cost.cpp
  src/safety/stiffness_estimator.cpp
  src/safety/trial_validation.cpp
)
target_include_directories(${PROJECT_NAME}_safety PUBLIC ${CORE_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_safety PUBLIC ${PROJECT_NAME}_common)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_safety_cost test/safety/test_safety_cost.cpp)
  target_link_libraries(test_safety_cost ${PROJECT_NAME}_safety)
  catkin_add_gtest(test_stiffness_estimator test/safety/test_stiffness_estimator.cpp)
  target_link_libraries(test_stiffness_estimator ${PROJECT_NAME}_safety)
  catkin_add_gtest(test_robust_statistics test/safety/test_robust_statistics.cpp)
  target_link_libraries(test_robust_statistics ${PROJECT_NAME}_safety)
  catkin_add_gtest(test_trial_validation test/safety/test_trial_validation.cpp)
  target_link_libraries(test_trial_validation ${PROJECT_NAME}_safety)
  catkin_add_gtest(test_text_check test/safety/test_text_check.cpp)
  target_link_libraries(test_text_check ${PROJECT_NAME}_safety)
endif()

install(TARGETS ${PROJECT_NAME}_safety
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
