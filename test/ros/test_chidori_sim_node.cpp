// rostest of chidori_sim (test/ros/chidori_sim.test, table3_bench world): it publishes simulated
// time, the robot's weight on the F/T topics, joint states, tf down to the soles, both RGBD
// cameras with ground-truth labels; contacts other than the soles' on body_contacts; pause/step/reset
// services work and bad input changes nothing.
#include <geometry_msgs/WrenchStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <safe_locomotion/BodyContactArray.h>
#include <safe_locomotion/ResetSimulation.h>
#include <safe_locomotion/Status.h>
#include <safe_locomotion/StepSimulation.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Bool.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <mutex>
#include <set>

namespace {

constexpr double kWeight = 67.0 * 9.80665;  // the paper's CHIDORI [N]

// Latest message per topic.
template <typename M>
class Latest {
 public:
  Latest(ros::NodeHandle& nh, const std::string& topic) : sub_(nh.subscribe(topic, 5, &Latest::receive, this)) {}
  bool waitFor(const std::function<bool(const M&)>& ok, double wall_seconds = 20.0) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(wall_seconds);
    while (ros::WallTime::now() < deadline && ros::ok()) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (msg_ && ok(*msg_)) return true;
      }
      ros::WallDuration(0.01).sleep();
    }
    return false;
  }
  M get() {
    std::lock_guard<std::mutex> lock(mutex_);
    return msg_ ? *msg_ : M();
  }

 private:
  void receive(const typename M::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    msg_ = m;
  }
  std::mutex mutex_;
  typename M::ConstPtr msg_;
  ros::Subscriber sub_;
};

class ChidoriSimNode : public ::testing::Test {
 protected:
  ros::NodeHandle nh_;

  safe_locomotion::StepSimulation::Response step(std::uint8_t command, std::uint32_t steps = 0) {
    safe_locomotion::StepSimulation srv;
    srv.request.command = command;
    srv.request.steps = steps;
    EXPECT_TRUE(ros::service::waitForService("/chidori_sim/step", ros::Duration(20.0)));
    EXPECT_TRUE(ros::service::call("/chidori_sim/step", srv));
    return srv.response;
  }
};

TEST_F(ChidoriSimNode, PublishesWeightJointsImuAndTf) {
  Latest<rosgraph_msgs::Clock> clock(nh_, "/clock");
  ASSERT_TRUE(clock.waitFor([](const auto& c) { return c.clock.toSec() > 1.5; })) << "simulated time does not advance";
  Latest<geometry_msgs::WrenchStamped> left(nh_, "/lfsensor"), right(nh_, "/rfsensor");
  ASSERT_TRUE(left.waitFor([](const auto& w) { return w.header.stamp.toSec() > 1.5; }));
  ASSERT_TRUE(right.waitFor([](const auto& w) { return w.header.stamp.toSec() > 1.5; }));
  EXPECT_EQ(left.get().header.frame_id, "l_ankle_ft");
  EXPECT_NEAR((left.get().wrench.force.z + right.get().wrench.force.z) / kWeight, 1.0, 0.01);

  Latest<sensor_msgs::JointState> joints(nh_, "/joint_states");
  ASSERT_TRUE(joints.waitFor([](const auto& j) { return j.name.size() == 12 && j.position.size() == 12; }));
  // The accelerometer averaged over 200 samples: one sample carries ~0.1 m/s^2 of solver jitter on
  // top of the model's noise and per-run bias (0.01 and 0.02 m/s^2; 9.93 was seen in one sample).
  std::mutex imu_mutex;
  double imu_sum = 0.0;
  int imu_count = 0;
  ros::Subscriber imu_sub = nh_.subscribe<sensor_msgs::Imu>("/imu", 1000, [&](const sensor_msgs::ImuConstPtr& m) {
    const std::lock_guard<std::mutex> lock(imu_mutex);
    if (m->header.stamp.toSec() > 0.5 && imu_count < 200) {
      imu_sum += m->linear_acceleration.z;
      ++imu_count;
    }
  });
  const ros::WallTime imu_deadline = ros::WallTime::now() + ros::WallDuration(30.0);
  while (ros::WallTime::now() < imu_deadline) {
    {
      const std::lock_guard<std::mutex> lock(imu_mutex);
      if (imu_count >= 200) break;
    }
    ros::WallDuration(0.01).sleep();
  }
  {
    const std::lock_guard<std::mutex> lock(imu_mutex);
    ASSERT_EQ(imu_count, 200) << "IMU samples";
    EXPECT_NEAR(imu_sum / imu_count, 9.80665, 0.1);
  }
  Latest<std_msgs::Bool> fallen(nh_, "/chidori_sim/fallen");
  ASSERT_TRUE(fallen.waitFor([](const auto&) { return true; }));
  EXPECT_FALSE(fallen.get().data);

  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  for (const char* sole : {"l_sole", "r_sole"}) {
    std::string error;
    ASSERT_TRUE(buffer.canTransform("map", sole, ros::Time(0), ros::Duration(10.0), &error)) << sole << ": " << error;
    const auto t = buffer.lookupTransform("map", sole, ros::Time(0));
    EXPECT_NEAR(t.transform.translation.z, 0.0, 0.02) << sole;  // kinematic sole: on the floor
    EXPECT_NEAR(std::abs(t.transform.translation.y), 0.1, 0.01) << sole;
  }
  EXPECT_TRUE(buffer.canTransform("base_link", "camera_front_optical_frame", ros::Time(0), ros::Duration(5.0)));
}

TEST_F(ChidoriSimNode, CamerasPublishRgbDepthLabelsAndInfo) {
  for (const std::string camera : {"camera_down", "camera_front"}) {
    Latest<sensor_msgs::Image> rgb(nh_, "/" + camera + "/rgb/image_raw");
    Latest<sensor_msgs::Image> depth(nh_, "/" + camera + "/depth/image_raw");
    Latest<sensor_msgs::Image> labels(nh_, "/" + camera + "/labels/image_raw");
    Latest<sensor_msgs::CameraInfo> info(nh_, "/" + camera + "/depth/camera_info");
    ASSERT_TRUE(rgb.waitFor([](const auto& m) { return !m.data.empty(); })) << camera;
    ASSERT_TRUE(depth.waitFor([](const auto& m) { return !m.data.empty(); })) << camera;
    ASSERT_TRUE(labels.waitFor([](const auto& m) { return !m.data.empty(); })) << camera;
    ASSERT_TRUE(info.waitFor([](const auto& m) { return m.width > 0; })) << camera;
    const sensor_msgs::Image d = depth.get();
    EXPECT_EQ(rgb.get().encoding, "rgb8");
    EXPECT_EQ(d.encoding, "32FC1");
    EXPECT_EQ(labels.get().encoding, "mono8");
    EXPECT_EQ(d.width, 320u);
    EXPECT_EQ(d.height, 256u);
    EXPECT_EQ(d.header.frame_id, camera + "_optical_frame");
    EXPECT_NEAR(info.get().K[0], 160.0 / std::tan(0.5236), 0.5);
    std::size_t valid = 0;
    for (std::size_t i = 0; i < d.width * d.height; ++i) {
      float z;
      std::memcpy(&z, &d.data[4 * i], 4);
      valid += std::isfinite(z) && z > 0.2f && z < 8.0f ? 1 : 0;
    }
    EXPECT_GT(valid, d.width * d.height / 2) << camera;
    // Labels are the table3_bench materials (floor 0, metal frame 1, board 2, sponge 3) or none.
    const std::set<std::uint8_t> allowed{0, 1, 2, 3, 255};
    const std::vector<std::uint8_t> label_data = labels.get().data;
    std::set<std::uint8_t> seen(label_data.begin(), label_data.end());
    for (std::uint8_t l : seen) EXPECT_EQ(allowed.count(l), 1u) << camera << " label " << int(l);
    EXPECT_EQ(seen.count(0), 1u) << camera << " sees the floor";
  }
  // The down camera sees the board block straight ahead of the feet.
  Latest<sensor_msgs::Image> down(nh_, "/camera_down/labels/image_raw");
  ASSERT_TRUE(down.waitFor([](const auto& m) { return !m.data.empty(); }));
  const auto data = down.get().data;
  std::set<std::uint8_t> seen(data.begin(), data.end());
  EXPECT_EQ(seen.count(2), 1u) << "board block";
}

TEST_F(ChidoriSimNode, PauseStepResumeAndBadInput) {
  using safe_locomotion::Status;
  using safe_locomotion::StepSimulation;
  const auto paused = step(StepSimulation::Request::PAUSE);
  ASSERT_EQ(paused.status.code, Status::OK) << paused.status.message;
  const auto t0 = step(StepSimulation::Request::STEP, 0).sim_time;
  const auto stepped = step(StepSimulation::Request::STEP, 100);
  ASSERT_EQ(stepped.status.code, Status::OK) << stepped.status.message;
  EXPECT_NEAR((stepped.sim_time - t0).toSec(), 0.1, 1e-6);
  EXPECT_EQ(step(7).status.code, Status::INVALID_ARGUMENT);
  EXPECT_EQ(step(StepSimulation::Request::RESUME).status.code, Status::OK);
  EXPECT_EQ(step(StepSimulation::Request::STEP, 10).status.code, Status::BUSY) << "stepping while running";

  // A NaN or unknown joint in a reference message changes nothing; a valid squat is followed.
  ros::Publisher refs = nh_.advertise<sensor_msgs::JointState>("/joint_references", 1, true);
  Latest<sensor_msgs::JointState> joints(nh_, "/joint_states");
  ASSERT_TRUE(joints.waitFor([](const auto& j) { return j.position.size() == 12; }));
  const auto knee = [&]() {
    const auto j = joints.get();
    for (std::size_t i = 0; i < j.name.size(); ++i)
      if (j.name[i] == "l_knee_joint") return j.position[i];
    return std::nan("");
  };
  sensor_msgs::JointState bad;
  bad.name = {"l_knee_joint", "no_such_joint"};
  bad.position = {0.9, 0.0};
  refs.publish(bad);
  ros::WallDuration(1.0).sleep();
  EXPECT_NEAR(knee(), 0.6, 0.01) << "a message with an unknown joint must be ignored";
  sensor_msgs::JointState squat;
  for (const char* side : {"l_", "r_"}) {
    squat.name.push_back(std::string(side) + "hip_pitch_joint");
    squat.position.push_back(-0.35);
    squat.name.push_back(std::string(side) + "knee_joint");
    squat.position.push_back(0.7);
    squat.name.push_back(std::string(side) + "ankle_pitch_joint");
    squat.position.push_back(-0.35);
  }
  refs.publish(squat);
  EXPECT_TRUE(joints.waitFor([](const auto& j) {
    for (std::size_t i = 0; i < j.name.size(); ++i)
      if (j.name[i] == "l_knee_joint") return std::abs(j.position[i] - 0.7) < 0.01;
    return false;
  })) << "knee at " << knee();
}

TEST_F(ChidoriSimNode, ResetReloadsAndRejectsBadWorlds) {
  using safe_locomotion::Status;
  safe_locomotion::ResetSimulation bad;
  bad.request.world = "/no/such/world.yaml";
  ASSERT_TRUE(ros::service::waitForService("/chidori_sim/reset", ros::Duration(20.0)));
  ASSERT_TRUE(ros::service::call("/chidori_sim/reset", bad));
  EXPECT_EQ(bad.response.status.code, Status::NOT_FOUND) << bad.response.status.message;
  Latest<rosgraph_msgs::Clock> clock(nh_, "/clock");
  ASSERT_TRUE(clock.waitFor([](const auto& c) { return c.clock.toSec() > 0.0; }));
  const double before = clock.get().clock.toSec();
  EXPECT_TRUE(clock.waitFor([&](const auto& c) { return c.clock.toSec() > before + 0.2; })) << "still running";

  std::string dir;
  ASSERT_TRUE(ros::param::get("/test_world_dir", dir));
  safe_locomotion::ResetSimulation good;
  good.request.world = dir + "/flat.yaml";
  good.request.seed = 7;
  ASSERT_TRUE(ros::service::call("/chidori_sim/reset", good));
  EXPECT_EQ(good.response.status.code, Status::OK) << good.response.status.message;
  EXPECT_TRUE(clock.waitFor([&](const auto& c) { return c.clock.toSec() < 0.5; })) << "time restarts from 0";
  Latest<geometry_msgs::WrenchStamped> left(nh_, "/lfsensor"), right(nh_, "/rfsensor");
  const auto fresh = [](const geometry_msgs::WrenchStamped& w) {
    return w.header.stamp.toSec() > 1.0 && w.header.stamp.toSec() < 30.0;
  };
  ASSERT_TRUE(left.waitFor(fresh));
  ASSERT_TRUE(right.waitFor(fresh));
  EXPECT_NEAR((left.get().wrench.force.z + right.get().wrench.force.z) / kWeight, 1.0, 0.01) << "standing again";
}

TEST_F(ChidoriSimNode, ReportsContactsOtherThanTheSoles) {
  using safe_locomotion::Status;
  std::string shin_world, dir;
  ASSERT_TRUE(ros::param::get("/test_shin_world", shin_world));
  ASSERT_TRUE(ros::param::get("/test_world_dir", dir));
  Latest<safe_locomotion::BodyContactArray> contacts(nh_, "/body_contacts");
  ros::WallDuration(0.5).sleep();  // connected before the contact begins
  safe_locomotion::ResetSimulation reset;
  reset.request.world = shin_world;
  ASSERT_TRUE(ros::service::waitForService("/chidori_sim/reset", ros::Duration(20.0)));
  ASSERT_TRUE(ros::service::call("/chidori_sim/reset", reset));
  ASSERT_EQ(reset.response.status.code, Status::OK) << reset.response.status.message;
  const auto shin = [](const safe_locomotion::BodyContactArray& m) {
    for (const auto& c : m.contacts)
      if (c.link == "l_shank_link" && c.object == "shin_box" && c.force.x < -20.0 && c.points > 0) return true;
    return false;
  };
  EXPECT_TRUE(contacts.waitFor(shin)) << "no l_shank_link contact with shin_box pushing it back";
  EXPECT_EQ(contacts.get().header.frame_id, "map");
  // Back on the flat world: the contact ends, and an empty message says so.
  reset.request.world = dir + "/flat.yaml";
  ASSERT_TRUE(ros::service::call("/chidori_sim/reset", reset));
  ASSERT_EQ(reset.response.status.code, Status::OK) << reset.response.status.message;
  EXPECT_TRUE(contacts.waitFor([](const auto& m) { return m.contacts.empty(); })) << "the end of the contact";
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_chidori_sim_node");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);  // callbacks run while the tests wait
  spinner.start();
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  ros::shutdown();
  return result;
}
