// The dependency direction, checked: no core library (include/safe_locomotion/<module>, src/<module>)
// includes a ROS header or a generated message; only src/ros, src/nodes and include/.../ros may.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

namespace {

namespace fs = std::filesystem;

TEST(Dependencies, CoreLibrariesIncludeNoRosHeader) {
  // ROS client libraries and message packages, and this package's generated messages (<safe_locomotion/X.h>).
  const std::regex ros_include(
      R"(#\s*include\s*[<"](ros/|tf2|tf2_ros/|actionlib|dynamic_reconfigure/|diagnostic_updater/|rosbag/|)"
      R"(sensor_msgs/|geometry_msgs/|std_msgs/|nav_msgs/|visualization_msgs/|rosgraph_msgs/|cv_bridge/|)"
      R"(pcl_conversions/|pcl_ros/|message_filters/|safe_locomotion/[A-Za-z]+\.h[">]))");
  int scanned = 0;
  for (const char* root : {"include/safe_locomotion", "src"}) {
    ASSERT_TRUE(fs::is_directory(root)) << root << " (run from the package root)";
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(root)) {
      const std::string path = entry.path().generic_string();
      if (!entry.is_regular_file() || path.find("/ros/") != std::string::npos || path.find("src/nodes/") == 0) continue;
      if (entry.path().extension() != ".cpp" && entry.path().extension() != ".hpp") continue;
      std::ifstream file(entry.path());
      std::string line;
      int number = 0;
      while (std::getline(file, line)) {
        ++number;
        EXPECT_FALSE(std::regex_search(line, ros_include)) << path << ":" << number << ": " << line;
      }
      ++scanned;
    }
  }
  EXPECT_GT(scanned, 50) << "too few core files found";
}

}  // namespace
