// rostest of the footstep_planner node on config/worlds/fig6.yaml: plans with a given start, bad
// requests get their status and the node keeps answering, markers are published, a published
// safety-cost table is seen by the next plan (the sponge is avoided), and the action gives the same.
#include <actionlib/client/simple_action_client.h>
#include <dynamic_reconfigure/Reconfigure.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <safe_locomotion/MaterialCostArray.h>
#include <safe_locomotion/PlanFootsteps.h>
#include <safe_locomotion/PlanFootstepsAction.h>
#include <safe_locomotion/Status.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <visualization_msgs/MarkerArray.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <string>

namespace {

using safe_locomotion::Footstep;
using safe_locomotion::PlanFootsteps;
using safe_locomotion::Status;

const char* kService = "/footstep_planner/plan_footsteps";

/// Start feet at the world's start (0, 0), heading +x, 0.2 m apart; goal mid-point (goal_x, goal_y) in `frame`.
PlanFootsteps::Request request(double goal_x, double goal_y, const std::string& frame = "map") {
  PlanFootsteps::Request r;
  r.use_current_start = false;
  r.start.header.frame_id = "map";
  for (int leg = 0; leg < 2; ++leg) {
    Footstep foot;
    foot.leg = leg == 0 ? Footstep::LEFT : Footstep::RIGHT;
    foot.pose.position.y = leg == 0 ? 0.1 : -0.1;
    foot.pose.orientation.w = 1.0;
    r.start.footsteps.push_back(foot);
  }
  r.goal.header.frame_id = frame;
  r.goal.pose.position.x = goal_x;
  r.goal.pose.position.y = goal_y;
  r.goal.pose.orientation.w = 1.0;
  r.time_limit = 20.0;
  r.max_expansions = 2000000;
  return r;
}

PlanFootsteps::Response call(const PlanFootsteps::Request& r) {
  PlanFootsteps srv;
  srv.request = r;
  EXPECT_TRUE(ros::service::call(kService, srv)) << "the service did not answer";
  return srv.response;
}

int countMaterial(const safe_locomotion::FootstepArray& steps, const std::string& material) {
  int n = 0;
  for (const Footstep& s : steps.footsteps) n += s.material == material;
  return n;
}

std::string describe(const PlanFootsteps::Response& r) {
  std::string s = "status " + std::to_string(r.status.code) + " (" + r.status.message + "), " +
                  std::to_string(r.full_plan.footsteps.size()) + " steps:";
  for (const Footstep& f : r.full_plan.footsteps) s += " " + (f.material.empty() ? std::string("-") : f.material);
  return s;
}

struct MarkerCounter {  // written by the spinner thread
  std::atomic<int> arrays{0};
  std::atomic<std::size_t> last_size{0};
  void onMarkers(const visualization_msgs::MarkerArray::ConstPtr& m) {
    ++arrays;
    last_size = m->markers.size();
  }
};

/// Callbacks run on main()'s AsyncSpinner: waiting is sleeping.
void waitFor(double seconds) { ros::WallDuration(seconds).sleep(); }

}  // namespace

// Runs first: nothing is known yet (no database), so every foothold is unknown.
TEST(FootstepPlannerNode, PlansOnFig6WithEveryMaterialUnknown) {
  ASSERT_TRUE(ros::service::waitForService(kService, ros::Duration(30.0)));
  ros::NodeHandle nh;
  MarkerCounter markers;
  ros::Subscriber sub = nh.subscribe("/footstep_planner/markers", 10, &MarkerCounter::onMarkers, &markers);

  const PlanFootsteps::Response r = call(request(2.5, 0.0));
  ASSERT_EQ(r.status.code, Status::OK) << describe(r);
  EXPECT_GE(r.full_plan.footsteps.size(), 5u) << describe(r);
  EXPECT_EQ(r.full_plan.header.frame_id, "map");
  EXPECT_EQ(r.footsteps.header.frame_id, "map");
  // The floor under the first step is unknown: the plan is cut before it (the halfway point is the start).
  EXPECT_EQ(r.first_unknown_index, 0) << describe(r);
  EXPECT_TRUE(r.footsteps.footsteps.empty()) << describe(r);
  EXPECT_FALSE(r.reaches_goal);
  EXPECT_FALSE(r.first_unknown.known);
  for (const Footstep& f : r.full_plan.footsteps) {
    EXPECT_FALSE(f.known) << f.material;
    EXPECT_TRUE(std::isfinite(f.pose.position.x) && std::isfinite(f.pose.position.y) && std::isfinite(f.pose.position.z));
    EXPECT_NEAR(f.dimensions.x, 0.22, 1e-9);
    EXPECT_NEAR(f.dimensions.y, 0.13, 1e-9);
  }
  // The last step ends near the goal (2.5, 0) in the map frame.
  const Footstep& last = r.full_plan.footsteps.back();
  EXPECT_NEAR(last.pose.position.x, 2.5, 0.1);
  EXPECT_NEAR(last.pose.position.y, 0.0, 0.2);
  EXPECT_GT(r.statistics.expansions, 0u);

  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(5.0);
  while (markers.arrays == 0 && ros::WallTime::now() < end) waitFor(0.05);
  ASSERT_GT(markers.arrays.load(), 0) << "no markers after a plan";
  // DELETEALL, one cube and one text per step, the halfway sphere and text.
  EXPECT_EQ(markers.last_size.load(), 1 + 2 * r.full_plan.footsteps.size() + 2);
}

TEST(FootstepPlannerNode, BadRequestsGetTheirStatusAndTheNodeKeepsAnswering) {
  ASSERT_TRUE(ros::service::waitForService(kService, ros::Duration(30.0)));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* name;
    PlanFootsteps::Request request;
    std::uint8_t code;
  };
  PlanFootsteps::Request two_left = request(2.5, 0.0);
  two_left.start.footsteps[1].leg = Footstep::LEFT;
  PlanFootsteps::Request zero_quaternion = request(2.5, 0.0);
  zero_quaternion.goal.pose.orientation.w = 0.0;
  PlanFootsteps::Request negative_time = request(2.5, 0.0);
  negative_time.time_limit = -1.0;
  PlanFootsteps::Request start_unknown_frame = request(2.5, 0.0);
  start_unknown_frame.start.header.frame_id = "no_such_frame";
  PlanFootsteps::Request no_tf_feet = request(2.5, 0.0);
  no_tf_feet.use_current_start = true;  // nobody publishes l_sole / r_sole here
  const Case cases[] = {
      {"NaN goal", request(nan, 0.0), Status::INVALID_ARGUMENT},
      {"zero goal quaternion", zero_quaternion, Status::INVALID_ARGUMENT},
      {"two left start feet", two_left, Status::INVALID_ARGUMENT},
      {"negative time limit", negative_time, Status::INVALID_ARGUMENT},
      {"goal in a frame that does not exist", request(2.5, 0.0, "no_such_frame"), Status::UNKNOWN_FRAME},
      {"start in a frame that does not exist", start_unknown_frame, Status::UNKNOWN_FRAME},
      {"current feet without tf", no_tf_feet, Status::UNKNOWN_FRAME},
      {"goal off the map", request(10.0, 0.0), Status::GOAL_OFF_MAP},
      {"goal off the map, given in odom", request(11.0, 0.0, "odom"), Status::GOAL_OFF_MAP},
  };
  for (const Case& c : cases) {
    const PlanFootsteps::Response r = call(c.request);
    EXPECT_EQ(r.status.code, c.code) << c.name << ": " << describe(r);
    EXPECT_FALSE(r.status.message.empty()) << c.name;
    EXPECT_TRUE(r.full_plan.footsteps.empty()) << c.name;
    EXPECT_TRUE(r.footsteps.footsteps.empty()) << c.name;
  }
  // Still alive, and a goal given in odom (1 m behind map) is transformed: 1.5 in odom = 2.5 in map.
  const PlanFootsteps::Response r = call(request(3.5, 0.0, "odom"));
  ASSERT_EQ(r.status.code, Status::OK) << describe(r);
  ASSERT_FALSE(r.full_plan.footsteps.empty());
  EXPECT_EQ(r.full_plan.header.frame_id, "map");
  EXPECT_NEAR(r.full_plan.footsteps.back().pose.position.x, 2.5, 0.1) << describe(r);
}

TEST(FootstepPlannerNode, AvoidsTheSpongeOnceItsCostIsPublished) {
  ASSERT_TRUE(ros::service::waitForService(kService, ros::Duration(30.0)));
  ros::NodeHandle nh;
  ros::Publisher table_pub = nh.advertise<safe_locomotion::MaterialCostArray>("/safety_cost_db/table", 1, true);
  safe_locomotion::MaterialCostArray table;
  table.header.stamp = ros::Time::now();
  for (const auto& [label, cost] : {std::pair<const char*, double>{"debris", 0.0}, {"floor", 0.0},
                                    {"metal_frame", 2.35}, {"sponge", 8.59}}) {
    safe_locomotion::MaterialCost m;
    m.label = label;
    m.known = true;
    m.safety_cost = cost;
    table.materials.push_back(m);
  }
  table_pub.publish(table);

  // The next plan after the node received the table sees every material known.
  PlanFootsteps::Response r;
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(10.0);
  do {
    waitFor(0.2);
    r = call(request(2.5, 0.0));
  } while (r.first_unknown_index != -1 && ros::WallTime::now() < end);
  ASSERT_EQ(r.status.code, Status::OK) << describe(r);
  ASSERT_EQ(r.first_unknown_index, -1) << "the table was not seen: " << describe(r);
  EXPECT_TRUE(r.reaches_goal);
  EXPECT_FALSE(r.partial);
  EXPECT_GE(r.footsteps.footsteps.size(), 5u) << describe(r);
  EXPECT_EQ(r.footsteps.footsteps.size(), r.full_plan.footsteps.size());
  EXPECT_EQ(countMaterial(r.full_plan, "sponge"), 0) << describe(r);
  EXPECT_GT(countMaterial(r.full_plan, "metal_frame"), 0) << describe(r);
  EXPECT_EQ(countMaterial(r.full_plan, "debris"), 0) << describe(r);
  for (const Footstep& f : r.full_plan.footsteps) {
    EXPECT_TRUE(f.known) << f.material;
    EXPECT_NEAR(f.safety_cost, f.material == "metal_frame" ? 2.35 : 0.0, 1e-6) << f.material;
  }
  // Eq. 9: path cost = steps + w_s (1 in config/footstep_planner.yaml) * sum of safety costs.
  double sum = 0.0;
  for (const Footstep& f : r.full_plan.footsteps) sum += f.safety_cost;
  EXPECT_NEAR(r.statistics.path_cost, static_cast<double>(r.full_plan.footsteps.size()) + sum, 1e-6);
  // Optimal (1), or within stale_heuristic_weight (1.05) when the heuristic of the plans before
  // was kept across the new table (known costs at least the unknown cost: nothing got cheaper).
  EXPECT_TRUE(std::abs(r.statistics.suboptimality_bound - 1.0) < 1e-9 ||
              std::abs(r.statistics.suboptimality_bound - 1.05) < 1e-9)
      << r.statistics.suboptimality_bound;
}

/// Sets one double parameter through dynamic_reconfigure; false when the call failed.
bool reconfigure(const std::string& name, double value) {
  dynamic_reconfigure::Reconfigure srv;
  dynamic_reconfigure::DoubleParameter parameter;
  parameter.name = name;
  parameter.value = value;
  srv.request.config.doubles.push_back(parameter);
  if (!ros::service::call("/footstep_planner/set_parameters", srv)) return false;
  for (const auto& d : srv.response.config.doubles) {
    if (d.name == name) return std::abs(d.value - value) < 1e-9;
  }
  return false;
}

// After the table test: with w_s = 0 (Fig. 6 a) the shorter crossing on the sponge wins again.
TEST(FootstepPlannerNode, ReconfiguredWithoutSafetyWeightCrossesOnTheSponge) {
  ASSERT_TRUE(ros::service::waitForService("/footstep_planner/set_parameters", ros::Duration(10.0)));
  ASSERT_TRUE(reconfigure("safety_weight", 0.0));
  const PlanFootsteps::Response r = call(request(2.5, 0.0));
  ASSERT_TRUE(reconfigure("safety_weight", 1.0));
  ASSERT_EQ(r.status.code, Status::OK) << describe(r);
  EXPECT_GT(countMaterial(r.full_plan, "sponge"), 0) << describe(r);
  EXPECT_EQ(countMaterial(r.full_plan, "metal_frame"), 0) << describe(r);
  // Eq. 9 with w_s = 0: the path cost is the step count.
  EXPECT_NEAR(r.statistics.path_cost, static_cast<double>(r.full_plan.footsteps.size()), 1e-6);
  // A value outside the .cfg range is clamped, never taken as it is.
  EXPECT_FALSE(reconfigure("heuristic_weight", 0.5));
  // The heuristic's lattice cell: off (grid bounds only) still plans the same optimal crossing;
  // a cell below the map's 0.02 m is refused and the old value stays.
  const PlanFootsteps::Response before = call(request(2.5, 0.0));
  ASSERT_TRUE(reconfigure("lattice_resolution", 0.0));
  const PlanFootsteps::Response grid_only = call(request(2.5, 0.0));
  EXPECT_FALSE(reconfigure("lattice_resolution", 0.01));
  ASSERT_TRUE(reconfigure("lattice_resolution", 0.02));
  ASSERT_EQ(grid_only.status.code, Status::OK) << describe(grid_only);
  EXPECT_NEAR(grid_only.statistics.path_cost, before.statistics.path_cost, 1e-6);
  EXPECT_GT(grid_only.statistics.expansions, before.statistics.expansions);
}

TEST(FootstepPlannerNode, ActionGivesTheServiceResultWithFeedback) {
  actionlib::SimpleActionClient<safe_locomotion::PlanFootstepsAction> client("/footstep_planner/plan_footsteps", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(20.0)));
  const PlanFootsteps::Request r = request(2.5, 0.0);
  const PlanFootsteps::Response by_service = call(r);
  safe_locomotion::PlanFootstepsGoal goal;
  goal.use_current_start = r.use_current_start;
  goal.start = r.start;
  goal.goal = r.goal;
  goal.time_limit = r.time_limit;
  goal.max_expansions = r.max_expansions;
  goal.max_steps = r.max_steps;
  std::atomic<int> feedback{0};  // counted on the spinner thread
  client.sendGoal(goal, {}, {}, [&](const safe_locomotion::PlanFootstepsFeedbackConstPtr& f) {
    ++feedback;
    EXPECT_TRUE(std::isfinite(f->elapsed) && f->elapsed >= 0.0);
  });
  ASSERT_TRUE(client.waitForResult(ros::Duration(30.0)));
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::SUCCEEDED);
  const auto result = client.getResult();
  ASSERT_TRUE(result);
  EXPECT_EQ(result->status.code, by_service.status.code) << result->status.message;
  EXPECT_EQ(result->full_plan.footsteps.size(), by_service.full_plan.footsteps.size());
  EXPECT_EQ(result->first_unknown_index, by_service.first_unknown_index);
  // Feedback comes every 20 ms of planning, the heuristic's included.
  if (result->statistics.time_total >= 0.1) {
    EXPECT_GT(feedback.load(), 0) << result->statistics.time_total << " s";
  }

  // A bad goal aborts the action with the status in the result.
  goal.goal.header.frame_id = "no_such_frame";
  client.sendGoal(goal);
  ASSERT_TRUE(client.waitForResult(ros::Duration(10.0)));
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_EQ(client.getResult()->status.code, Status::UNKNOWN_FRAME);
}

// A cold plan (a goal not planned for before: the heuristic's lattice search starts afresh) sends
// feedback while the heuristic is built, and a cancel ends it within 0.1 s.
TEST(FootstepPlannerNode, CancelDuringAColdPlanIsHonouredWithin100ms) {
  actionlib::SimpleActionClient<safe_locomotion::PlanFootstepsAction> client("/footstep_planner/plan_footsteps", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(20.0)));
  const PlanFootsteps::Request r = request(3.1, -1.1);
  safe_locomotion::PlanFootstepsGoal goal;
  goal.use_current_start = false;
  goal.start = r.start;
  goal.goal = r.goal;
  goal.goal.pose.orientation.z = std::sin(0.25 * M_PI);  // heading +y: the plan turns, too
  goal.goal.pose.orientation.w = std::cos(0.25 * M_PI);
  goal.time_limit = 30.0;
  goal.max_expansions = r.max_expansions;
  std::atomic<int> feedback{0};
  client.sendGoal(goal, {}, {}, [&](const safe_locomotion::PlanFootstepsFeedbackConstPtr&) { ++feedback; });
  const ros::WallTime sent = ros::WallTime::now();
  while (feedback.load() == 0 && (ros::WallTime::now() - sent).toSec() < 10.0) waitFor(0.001);
  ASSERT_GT(feedback.load(), 0) << "no feedback within 10 s of a cold plan";
  const ros::WallTime cancelled = ros::WallTime::now();
  client.cancelGoal();
  ASSERT_TRUE(client.waitForResult(ros::Duration(5.0)));
  const double latency = (ros::WallTime::now() - cancelled).toSec();
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::PREEMPTED)
      << "cancelled " << (cancelled - sent).toSec() << " s after the goal was sent";
  EXPECT_LE(latency, 0.1);
  EXPECT_EQ(client.getResult()->status.code, Status::PREEMPTED) << client.getResult()->status.message;
}

// time_limit bounds the whole request, the heuristic's lattice search for a new goal included.
TEST(FootstepPlannerNode, TimeLimitBoundsAColdPlan) {
  PlanFootsteps::Request r = request(3.1, 1.1);
  r.time_limit = 0.05;
  const ros::WallTime start = ros::WallTime::now();
  const PlanFootsteps::Response response = call(r);
  const double wall = (ros::WallTime::now() - start).toSec();
  EXPECT_TRUE(response.status.code == Status::OK || response.status.code == Status::PARTIAL_PLAN ||
              response.status.code == Status::TIMEOUT)
      << describe(response);
  EXPECT_LE(response.statistics.time_total, r.time_limit + 0.02);
  EXPECT_LE(wall, r.time_limit + 0.15);  // the service round trip on top
}

// Runs last (it changes the map): a labelled cloud in "odom" turns the goal area into a steep ramp.
TEST(FootstepPlannerNode, FusedCloudChangesTheMap) {
  ros::NodeHandle nh;
  ros::Publisher cloud_pub = nh.advertise<sensor_msgs::PointCloud2>("/labelled_cloud", 1);
  sensor_msgs::PointCloud2 cloud;
  cloud.header.frame_id = "odom";
  sensor_msgs::PointCloud2Modifier modifier(cloud);
  modifier.setPointCloud2Fields(4, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32,
                                "z", 1, sensor_msgs::PointField::FLOAT32, "label", 1, sensor_msgs::PointField::UINT16);
  const int nx = 60, ny = 80;  // 0.01 m grid over x in [2.2, 2.8], y in [-0.4, 0.4] (map frame)
  modifier.resize(static_cast<std::size_t>(nx) * ny);
  sensor_msgs::PointCloud2Iterator<float> x(cloud, "x"), y(cloud, "y"), z(cloud, "z");
  sensor_msgs::PointCloud2Iterator<std::uint16_t> label(cloud, "label");
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j, ++x, ++y, ++z, ++label) {
      const double map_x = 2.2 + 0.01 * i;
      *x = static_cast<float>(map_x + 1.0);  // odom is 1 m behind map
      *y = static_cast<float>(-0.4 + 0.01 * j);
      *z = static_cast<float>(0.5 * (map_x - 2.2));  // slope 0.5: 0.46 rad, steeper than max_tilt 0.26
      *label = 4;                                    // debris in fig6.yaml's label ids
    }
  }
  const ros::WallTime connect_end = ros::WallTime::now() + ros::WallDuration(5.0);
  while (cloud_pub.getNumSubscribers() == 0 && ros::WallTime::now() < connect_end) waitFor(0.05);
  ASSERT_GT(cloud_pub.getNumSubscribers(), 0u) << "the node does not subscribe to /labelled_cloud";
  PlanFootsteps::Response r;
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(10.0);
  do {
    cloud.header.stamp = ros::Time::now();
    cloud_pub.publish(cloud);
    waitFor(0.3);
    r = call(request(2.5, 0.0));
  } while (r.status.code != Status::GOAL_IN_OBSTACLE && ros::WallTime::now() < end);
  EXPECT_EQ(r.status.code, Status::GOAL_IN_OBSTACLE) << describe(r);
  // Away from the ramp the map is unchanged: a goal at (2.0, 0.8) is still reachable.
  const PlanFootsteps::Response other = call(request(2.0, 0.8));
  EXPECT_EQ(other.status.code, Status::OK) << describe(other);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_footstep_planner_node");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(1);  // action client callbacks
  spinner.start();
  // "odom" 1 m behind "map": a goal at x in odom is at x - 1 in map.
  tf2_ros::StaticTransformBroadcaster broadcaster;
  geometry_msgs::TransformStamped odom;
  odom.header.stamp = ros::Time::now();
  odom.header.frame_id = "map";
  odom.child_frame_id = "odom";
  odom.transform.translation.x = -1.0;
  odom.transform.rotation.w = 1.0;
  broadcaster.sendTransform(odom);
  return RUN_ALL_TESTS();
}
