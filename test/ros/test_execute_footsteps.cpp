// rostest of chidori_sim's hosted walking controller: execute_footsteps walks 4 steps (feedback per
// step, result OK, final soles within 2 cm of the last footsteps), stops a cancelled walk early in
// double support, refuses a goal in an unknown frame; the measured ZMP / support polygon are published.
#include <actionlib/client/simple_action_client.h>
#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/PolygonStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <safe_locomotion/ExecuteFootstepsAction.h>
#include <safe_locomotion/Footstep.h>
#include <safe_locomotion/Status.h>

#include <cmath>

namespace {

using Client = actionlib::SimpleActionClient<safe_locomotion::ExecuteFootstepsAction>;

safe_locomotion::Footstep step(std::uint8_t leg, double x, double y) {
  safe_locomotion::Footstep f;
  f.leg = leg;
  f.pose.position.x = x;
  f.pose.position.y = y;
  f.pose.orientation.w = 1.0;
  f.dimensions.x = 0.22;
  f.dimensions.y = 0.13;
  return f;
}

double distance(const geometry_msgs::PoseStamped& p, double x, double y) {
  return std::hypot(p.pose.position.x - x, p.pose.position.y - y);
}

TEST(ExecuteFootsteps, WalksFourStepsAndEndsOnTheFootsteps) {
  ros::NodeHandle nh;
  int zmp_messages = 0, polygon_messages = 0;
  const ros::Subscriber zmp = nh.subscribe<geometry_msgs::PointStamped>(
      "zmp", 10, [&](const geometry_msgs::PointStamped::ConstPtr&) { ++zmp_messages; });
  const ros::Subscriber polygon = nh.subscribe<geometry_msgs::PolygonStamped>(
      "support_polygon", 10, [&](const geometry_msgs::PolygonStamped::ConstPtr& m) {
        if (m->polygon.points.size() >= 3) ++polygon_messages;
      });
  Client client("execute_footsteps", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(60.0))) << "no execute_footsteps server";
  // waitForServer() returns once the server's status arrives, which can be before the server has
  // connected to this client's goal topic; a goal sent then is lost (a known actionlib race).
  ros::Duration(1.0).sleep();  // simulated time

  safe_locomotion::ExecuteFootstepsGoal goal;
  goal.footsteps.header.frame_id = "map";
  using F = safe_locomotion::Footstep;
  goal.footsteps.footsteps = {step(F::RIGHT, 0.1, -0.1), step(F::LEFT, 0.2, 0.1), step(F::RIGHT, 0.3, -0.1),
                              step(F::LEFT, 0.3, 0.1)};
  int feedback = 0;
  double worst_feedback_error = 0.0;
  client.sendGoal(goal, Client::SimpleDoneCallback(), Client::SimpleActiveCallback(),
                  [&](const safe_locomotion::ExecuteFootstepsFeedbackConstPtr& f) {
                    ++feedback;
                    worst_feedback_error = std::max(worst_feedback_error, f->position_error);
                    EXPECT_EQ(f->step_count, 4u);
                  });
  ASSERT_TRUE(client.waitForResult(ros::Duration(120.0))) << "no result";
  const auto result = client.getResult();
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::SUCCEEDED) << result->status.message;
  EXPECT_EQ(result->status.code, safe_locomotion::Status::OK) << result->status.message;
  EXPECT_EQ(result->steps_completed, 4u);
  EXPECT_LT(distance(result->left_sole, 0.3, 0.1), 0.02) << "left sole " << result->left_sole.pose.position;
  EXPECT_LT(distance(result->right_sole, 0.3, -0.1), 0.02) << "right sole " << result->right_sole.pose.position;
  EXPECT_EQ(feedback, 4);
  EXPECT_LT(worst_feedback_error, 0.02);
  ros::Duration(0.5).sleep();  // simulated time
  EXPECT_GT(zmp_messages, 0);
  EXPECT_GT(polygon_messages, 0);

  // Cancelled after its first landed step, a long walk stops early, in double support, standing.
  goal.footsteps.footsteps.clear();
  for (int i = 0; i < 8; ++i)
    goal.footsteps.footsteps.push_back(step(i % 2 ? F::LEFT : F::RIGHT, 0.3 + 0.1 * (i + 1), i % 2 ? 0.1 : -0.1));
  bool cancelled = false;
  client.sendGoal(goal, Client::SimpleDoneCallback(), Client::SimpleActiveCallback(),
                  [&](const safe_locomotion::ExecuteFootstepsFeedbackConstPtr&) {
                    if (!cancelled) client.cancelGoal();
                    cancelled = true;
                  });
  ASSERT_TRUE(client.waitForResult(ros::Duration(120.0))) << "no result after the cancel";
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::PREEMPTED);
  EXPECT_EQ(client.getResult()->status.code, safe_locomotion::Status::PREEMPTED) << client.getResult()->status.message;
  EXPECT_GE(client.getResult()->steps_completed, 1u);
  EXPECT_LT(client.getResult()->steps_completed, 8u);
  EXPECT_NEAR(client.getResult()->left_sole.pose.position.z, 0.0, 0.01) << "both soles down";
  EXPECT_NEAR(client.getResult()->right_sole.pose.position.z, 0.0, 0.01) << "both soles down";

  // A goal in a frame the driver does not know is refused with UNKNOWN_FRAME.
  goal.footsteps.header.frame_id = "nowhere";
  client.sendGoal(goal);
  ASSERT_TRUE(client.waitForResult(ros::Duration(30.0)));
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_EQ(client.getResult()->status.code, safe_locomotion::Status::UNKNOWN_FRAME);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_execute_footsteps");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
