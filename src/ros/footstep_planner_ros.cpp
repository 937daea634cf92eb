// ROS wrapper of the footstep planner (see footstep_planner_ros.hpp and README.md).
#include "safe_locomotion/ros/footstep_planner_ros.hpp"

#include "safe_locomotion/common/text_check.hpp"

#include "safe_locomotion/ros/footstep_markers.hpp"
#include "safe_locomotion/ros/planner_conversions.hpp"
#include "safe_locomotion/scenario/scenario.hpp"
#include "safe_locomotion/terrain/scenario_rasterizer.hpp"

#include <ros/package.h>
#include <ros/topic.h>
#include <safe_locomotion/Status.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include <cmath>
#include <exception>

namespace safe_locomotion {

namespace conv = ros_conversions;

namespace {

constexpr const char* kName = "footstep_planner";

bool finite(double value) { return std::isfinite(value); }

/// True for statuses that reject the request before any search (nothing is published then).
bool rejectedInput(std::uint8_t code) {
  return code == Status::INVALID_ARGUMENT || code == Status::UNKNOWN_FRAME || code == Status::EMPTY_MAP ||
         code == Status::START_OFF_MAP || code == Status::START_UNSUPPORTED || code == Status::GOAL_OFF_MAP ||
         code == Status::GOAL_IN_OBSTACLE || code == Status::INTERNAL_ERROR;
}

}  // namespace

FootstepPlannerRos::FootstepPlannerRos(ros::NodeHandle private_nh) : private_nh_(private_nh) {
  if (!loadParams() || !buildMap()) return;
  configured_ = true;

  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_);
  footsteps_publisher_ = private_nh_.advertise<FootstepArray>("footsteps", 1, /*latch=*/true);
  markers_publisher_ = private_nh_.advertise<visualization_msgs::MarkerArray>("markers", 1, /*latch=*/true);
  table_subscriber_ = ros::NodeHandle().subscribe(table_topic_, 1, &FootstepPlannerRos::onTable, this);
  // The database's table is latched, but its connection takes a moment: a plan before it arrives
  // would see every material unknown, so the services wait for it (bounded).
  if (table_wait_ > 0.0) {
    ros::NodeHandle nh;
    const auto first = ros::topic::waitForMessage<MaterialCostArray>(table_topic_, nh, ros::Duration(table_wait_));
    if (first) {
      onTable(first);
    } else {
      ROS_WARN_NAMED(kName, "no safety-cost table on %s after %.1f s: every material is unknown until one arrives",
                     table_topic_.c_str(), table_wait_);
    }
  }
  if (!cloud_topic_.empty()) {
    cloud_subscriber_ = ros::NodeHandle().subscribe(cloud_topic_, 2, &FootstepPlannerRos::onCloud, this);
  }

  // dynamic_reconfigure starts from the loaded parameters, not from the .cfg defaults.
  reconfigure_server_ =
      std::make_unique<dynamic_reconfigure::Server<FootstepPlannerConfig>>(reconfigure_mutex_, private_nh_);
  FootstepPlannerConfig config = FootstepPlannerConfig::__getDefault__();
  const planner::PlannerParameters& p = planner_->parameters();
  copyTunables(p, &config);
  reconfigure_server_->updateConfig(config);
  reconfigure_server_->setCallback(
      [this](FootstepPlannerConfig& c, std::uint32_t level) { onReconfigure(c, level); });

  service_ = private_nh_.advertiseService("plan_footsteps", &FootstepPlannerRos::planService, this);
  action_server_ = std::make_unique<ActionServer>(
      private_nh_, "plan_footsteps", [this](const PlanFootstepsGoalConstPtr& goal) { executeAction(goal); }, false);
  action_server_->start();
  ROS_INFO_NAMED(kName, "footstep planner ready: map %d x %d cells at %.3f m in '%s', heuristic %s, w_s %.3g",
                 map_.sizeX(), map_.sizeY(), map_.resolution(), map_frame_.c_str(),
                 planner::heuristicName(p.heuristic), p.safety_weight);
}

FootstepPlannerRos::~FootstepPlannerRos() {
  if (action_server_) action_server_->shutdown();
}

// ---------------------------------------------------------------------------------------------------
// parameters

template <typename T>
void FootstepPlannerRos::param(const std::string& name, T& value, const T& fallback) {
  value = fallback;
  if (!private_nh_.hasParam(name) || private_nh_.getParam(name, value)) return;
  value = fallback;
  if (param_error_.empty()) param_error_ = "~" + name + " has the wrong type";
}

bool FootstepPlannerRos::loadParams() {
  param<std::string>("world", world_, "");
  param<std::string>("map_frame", map_frame_, "map");
  param<std::string>("left_sole_frame", left_sole_frame_, "l_sole");
  param<std::string>("right_sole_frame", right_sole_frame_, "r_sole");
  param<std::string>("footstep_model", footstep_model_path_,
                                 ros::package::getPath("safe_locomotion") + "/config/chidori_footsteps.yaml");
  param<std::string>("safety_cost_table_topic", table_topic_, "/safety_cost_db/table");
  param<std::string>("cloud_topic", cloud_topic_, "labelled_cloud");
  param("cloud_replaces_map", cloud_replaces_map_, false);
  param("map_resolution", map_resolution_, 0.02);
  param("map_margin", map_margin_, 0.0);
  param("map_origin", map_origin_, std::vector<double>{-1.0, -4.0});
  param("map_size", map_size_, std::vector<double>{8.0, 8.0});
  param("tf_timeout", tf_timeout_, 0.2);
  param("table_wait", table_wait_, 3.0);
  param("class_names", class_names_, std::vector<std::string>{});
  const terrain::FusionParameters f;
  param("fusion/min_z", fusion_parameters_.min_z, f.min_z);
  param("fusion/max_z", fusion_parameters_.max_z, f.max_z);
  param("fusion/top_band", fusion_parameters_.top_band, f.top_band);
  param("fusion/change_threshold", fusion_parameters_.change_threshold, f.change_threshold);
  param("fusion/max_weight", fusion_parameters_.max_weight, f.max_weight);
  param("fusion/label_rate", fusion_parameters_.label_rate, f.label_rate);
  param("fusion/first_confidence", fusion_parameters_.first_confidence, f.first_confidence);
  param("fusion/switch_confidence", fusion_parameters_.switch_confidence, f.switch_confidence);

  auto fail = [](const std::string& why) {
    ROS_ERROR_NAMED(kName, "invalid parameter: %s", why.c_str());
    return false;
  };
  if (!param_error_.empty()) return fail(param_error_);
  if (map_frame_.empty() || left_sole_frame_.empty() || right_sole_frame_.empty()) {
    return fail("~map_frame, ~left_sole_frame and ~right_sole_frame must not be empty");
  }
  if (table_topic_.empty()) return fail("~safety_cost_table_topic must not be empty");
  if (cloud_replaces_map_ && !world_.empty()) return fail("~cloud_replaces_map needs ~world \"\" (the cloud is the whole map)");
  if (!finite(map_resolution_) || map_resolution_ <= 0.0 || map_resolution_ > 0.02) {
    return fail("~map_resolution must be in (0, 0.02] m");
  }
  if (!finite(map_margin_) || map_margin_ < 0.0) return fail("~map_margin must be >= 0 m");
  if (!finite(tf_timeout_) || tf_timeout_ < 0.0) return fail("~tf_timeout must be >= 0 s");
  if (!finite(table_wait_) || table_wait_ < 0.0) return fail("~table_wait must be >= 0 s");
  if (map_origin_.size() != 2 || map_size_.size() != 2 || !finite(map_origin_[0]) || !finite(map_origin_[1]) ||
      !finite(map_size_[0]) || !finite(map_size_[1]) || map_size_[0] <= 0.0 || map_size_[1] <= 0.0) {
    return fail("~map_origin must be [x, y] and ~map_size [x, y] with sizes > 0 m");
  }
  const std::string fusion_error = terrain::validate(fusion_parameters_);
  if (!fusion_error.empty()) return fail("~fusion: " + fusion_error);
  try {
    model_ = planner::loadFootstepModel(footstep_model_path_);
  } catch (const std::exception& e) {
    return fail(std::string("~footstep_model: ") + e.what());
  }
  planner::PlannerParameters parameters;
  if (!loadPlannerParams(&parameters)) return false;
  try {
    planner_ = std::make_unique<planner::FootstepPlanner>(model_, parameters);
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  return true;
}

bool FootstepPlannerRos::loadPlannerParams(planner::PlannerParameters* p) {
  const planner::PlannerParameters d;
  std::string heuristic;
  param("safety_weight", p->safety_weight, d.safety_weight);
  param<std::string>("heuristic", heuristic, planner::heuristicName(d.heuristic));
  param("heuristic_weight", p->heuristic_weight, d.heuristic_weight);
  param("stale_heuristic_weight", p->stale_heuristic_weight, d.stale_heuristic_weight);
  param("max_safety_cost", p->max_safety_cost, d.max_safety_cost);
  param("heuristic_resolution", p->heuristic_resolution, d.heuristic_resolution);
  param("lattice_resolution", p->lattice_resolution, d.lattice_resolution);
  param("support_tolerance", p->support.support_tolerance, d.support.support_tolerance);
  param("min_label_confidence", p->support.min_label_confidence, d.support.min_label_confidence);
  param("unknown_fraction", p->support.unknown_fraction, d.support.unknown_fraction);
  param("unknown_cost", p->support.unknown_cost, d.support.unknown_cost);
  param("min_supported_fraction", p->min_supported_fraction, d.min_supported_fraction);
  param("max_tilt", p->max_tilt, d.max_tilt);
  param("max_roughness", p->max_roughness, d.max_roughness);
  param("obstacle_margin", p->obstacle_margin, d.obstacle_margin);
  param("avoid_free_objects", p->avoid_free_objects, d.avoid_free_objects);
  param("heading_count", p->heading_count, d.heading_count);
  param("goal_position_tolerance", p->goal_position_tolerance, d.goal_position_tolerance);
  param("goal_yaw_tolerance", p->goal_yaw_tolerance, d.goal_yaw_tolerance);
  param("time_limit", p->time_limit, d.time_limit);
  int max_expansions = static_cast<int>(d.max_expansions);
  int max_steps = static_cast<int>(d.max_steps);
  param("max_expansions", max_expansions, static_cast<int>(d.max_expansions));
  param("max_steps", max_steps, static_cast<int>(d.max_steps));
  int stale_budget = static_cast<int>(d.stale_expansion_budget);
  param("stale_expansion_budget", stale_budget, static_cast<int>(d.stale_expansion_budget));
  if (!param_error_.empty()) {
    ROS_ERROR_NAMED(kName, "invalid parameter: %s", param_error_.c_str());
    return false;
  }
  if (!planner::parseHeuristic(heuristic, &p->heuristic)) {
    ROS_ERROR_NAMED(kName, "invalid parameter ~heuristic '%s' (dijkstra, paper, step or none)", heuristic.c_str());
    return false;
  }
  if (max_expansions <= 0 || max_steps <= 0) {
    ROS_ERROR_NAMED(kName, "invalid parameter: ~max_expansions and ~max_steps must be > 0");
    return false;
  }
  p->max_expansions = static_cast<std::uint32_t>(max_expansions);
  p->max_steps = static_cast<std::uint32_t>(max_steps);
  if (stale_budget < 0) {
    ROS_ERROR_NAMED(kName, "invalid parameter: ~stale_expansion_budget must be >= 0");
    return false;
  }
  p->stale_expansion_budget = static_cast<std::uint32_t>(stale_budget);
  const std::string error = planner::validate(*p);
  if (!error.empty()) {
    ROS_ERROR_NAMED(kName, "invalid planner parameters: %s", error.c_str());
    return false;
  }
  return true;
}

bool FootstepPlannerRos::buildMap() {
  try {
    if (!world_.empty()) {
      const scenario::Scenario scene = scenario::loadScenario(world_);
      if (scene.frame_id != map_frame_) {
        ROS_WARN_NAMED(kName, "world %s is in frame '%s', the map frame is '%s': poses are taken as they are",
                       world_.c_str(), scene.frame_id.c_str(), map_frame_.c_str());
      }
      terrain::RasterOptions options;
      options.resolution = map_resolution_;
      options.margin = map_margin_;
      map_ = terrain::rasterizeScenario(scene, options);
      if (class_names_.empty()) {  // the simulator's label images use the scenario's label ids
        for (const auto& [name, material] : scene.materials) {
          if (class_names_.size() <= material.label_id) class_names_.resize(material.label_id + 1u);
          class_names_[material.label_id] = name;
        }
      }
      ROS_INFO_NAMED(kName, "terrain from world %s", world_.c_str());
    } else {
      terrain::GridGeometry geometry;
      geometry.origin = Eigen::Vector2d(map_origin_[0], map_origin_[1]);
      geometry.resolution = map_resolution_;
      geometry.size_x = static_cast<int>(std::ceil(map_size_[0] / map_resolution_));
      geometry.size_y = static_cast<int>(std::ceil(map_size_[1] / map_resolution_));
      const std::string error = terrain::validate(geometry);
      if (!error.empty()) {
        ROS_ERROR_NAMED(kName, "invalid parameter ~map_origin/~map_size/~map_resolution: %s", error.c_str());
        return false;
      }
      map_ = terrain::TerrainMap(geometry);
    }
    fusion_ = std::make_unique<terrain::TerrainFusion>(&map_, fusion_parameters_);
  } catch (const std::exception& e) {
    ROS_ERROR_NAMED(kName, "cannot build the terrain map: %s", e.what());
    return false;
  }
  return true;
}

// ---------------------------------------------------------------------------------------------------
// requests

bool FootstepPlannerRos::lookupFoot(const std::string& frame, planner::FootPose2D* foot, double* z,
                                    std::string* error) {
  try {
    const geometry_msgs::TransformStamped t =
        tf_buffer_.lookupTransform(map_frame_, frame, ros::Time(0), ros::Duration(tf_timeout_));
    geometry_msgs::Pose pose;
    pose.position.x = t.transform.translation.x;
    pose.position.y = t.transform.translation.y;
    pose.position.z = t.transform.translation.z;
    pose.orientation = t.transform.rotation;
    if (!conv::footPoseFromMsg(pose, foot)) {
      *error = "tf gives a non-finite or degenerate pose for " + frame;
      return false;
    }
    *z = pose.position.z;
    return true;
  } catch (const tf2::TransformException& e) {
    *error = "cannot transform '" + frame + "' into '" + map_frame_ + "': " + e.what();
    return false;
  }
}

template <typename In>
bool FootstepPlannerRos::toRequest(const In& in, planner::PlanRequest* request, double* start_mid_z,
                                   std::uint8_t* code, std::string* message) {
  auto invalid = [&](std::uint8_t c, const std::string& why) {
    *code = c;
    *message = why;
    return false;
  };
  request->time_limit = in.time_limit;
  request->max_expansions = in.max_expansions;
  request->max_steps = in.max_steps;
  if (!(in.time_limit >= 0.0 && in.time_limit <= planner::kMaxRequestTimeLimit))
    return invalid(Status::INVALID_ARGUMENT, "time_limit must be in [0, 60] s (0 = the node's default)");
  if (in.max_steps > planner::kMaxRequestSteps)
    return invalid(Status::INVALID_ARGUMENT, "max_steps must be in [0, 65535] (0 = the node's default)");

  // Goal: check the numbers before tf sees them.
  planner::FootPose2D goal;
  if (!conv::footPoseFromMsg(in.goal.pose, &goal)) {
    return invalid(Status::INVALID_ARGUMENT, "goal pose has a non-finite value or a zero quaternion");
  }
  if (in.goal.header.frame_id.empty()) return invalid(Status::INVALID_ARGUMENT, "goal.header.frame_id is empty");
  geometry_msgs::PoseStamped goal_map = in.goal;
  if (in.goal.header.frame_id != map_frame_) {
    try {
      goal_map = tf_buffer_.transform(in.goal, map_frame_, ros::Duration(tf_timeout_));
    } catch (const tf2::TransformException& e) {
      return invalid(Status::UNKNOWN_FRAME,
                     "cannot transform the goal from '" + in.goal.header.frame_id + "' into '" + map_frame_ + "': " +
                         e.what());
    }
  }
  if (!conv::footPoseFromMsg(goal_map.pose, &goal)) {
    return invalid(Status::INVALID_ARGUMENT, "the goal has no heading in the map frame");
  }
  request->goal = goal;

  // Start feet: from tf, or the two given ones.
  double z[2] = {0.0, 0.0};
  if (in.use_current_start) {
    std::string error;
    if (!lookupFoot(left_sole_frame_, &request->start_left, &z[0], &error) ||
        !lookupFoot(right_sole_frame_, &request->start_right, &z[1], &error)) {
      return invalid(Status::UNKNOWN_FRAME, error);
    }
  } else {
    const FootstepArray& start = in.start;
    if (start.footsteps.size() != 2 || start.footsteps[0].leg == start.footsteps[1].leg ||
        start.footsteps[0].leg > Footstep::RIGHT || start.footsteps[1].leg > Footstep::RIGHT) {
      return invalid(Status::INVALID_ARGUMENT, "start must hold two feet, one LEFT and one RIGHT");
    }
    if (start.header.frame_id.empty()) return invalid(Status::INVALID_ARGUMENT, "start.header.frame_id is empty");
    for (const Footstep& foot : start.footsteps) {
      planner::FootPose2D pose;
      if (!conv::footPoseFromMsg(foot.pose, &pose)) {
        return invalid(Status::INVALID_ARGUMENT, "a start foot has a non-finite value or a zero quaternion");
      }
      geometry_msgs::PoseStamped in_frame;
      in_frame.header = start.header;
      in_frame.header.stamp = ros::Time(0);
      in_frame.pose = foot.pose;
      geometry_msgs::PoseStamped in_map = in_frame;
      if (start.header.frame_id != map_frame_) {
        try {
          in_map = tf_buffer_.transform(in_frame, map_frame_, ros::Duration(tf_timeout_));
        } catch (const tf2::TransformException& e) {
          return invalid(Status::UNKNOWN_FRAME, "cannot transform the start from '" + start.header.frame_id +
                                                    "' into '" + map_frame_ + "': " + e.what());
        }
      }
      if (!conv::footPoseFromMsg(in_map.pose, &pose)) {
        return invalid(Status::INVALID_ARGUMENT, "a start foot has no heading in the map frame");
      }
      const bool left = foot.leg == Footstep::LEFT;
      (left ? request->start_left : request->start_right) = pose;
      z[left ? 0 : 1] = in_map.pose.position.z;
    }
  }
  *start_mid_z = 0.5 * (z[0] + z[1]);
  return true;
}

template <typename In, typename Out>
void FootstepPlannerRos::handle(const In& in, Out* out, const planner::FootstepPlanner::ProgressCallback& progress) {
  planner::PlanRequest request;
  std::uint8_t code = Status::OK;
  std::string message;
  double start_mid_z = 0.0;
  {  // tf only: no lock, so clouds and tables keep flowing while tf waits
    if (!toRequest(in, &request, &start_mid_z, &code, &message)) {
      planner::PlanResult rejected;
      rejected.status = static_cast<planner::PlanStatus>(code);
      rejected.message = message;
      conv::fillResult(rejected, model_.sole, map_frame_, out);
      out->status.code = code;  // UNKNOWN_FRAME is not a core status
      out->status.message = printableText(message);  // it may quote a frame name as the request gave it
      ROS_WARN_NAMED(kName, "plan_footsteps rejected (%u): %s", code, message.c_str());
      return;
    }
  }
  planner::PlanResult result;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    try {
      result = planner_->plan(map_, costs_, request, progress);
    } catch (const std::exception& e) {
      result = planner::PlanResult();
      result.status = planner::PlanStatus::kInternalError;
      result.message = std::string("planner failed: ") + e.what();
    }
  }
  conv::fillResult(result, model_.sole, map_frame_, out);
  ROS_INFO_NAMED(kName, "plan_footsteps: %s (%s), %zu steps (%zu in full), %u expansions, %.1f ms",
                 planner::statusName(result.status), result.message.c_str(), result.steps.size(),
                 result.full_plan.size(), result.statistics.expansions, 1e3 * result.statistics.time_total);
  if (!rejectedInput(out->status.code)) publishPlan(result, request, start_mid_z);
}

void FootstepPlannerRos::publishPlan(const planner::PlanResult& result, const planner::PlanRequest& request,
                                     double start_mid_z) {
  footsteps_publisher_.publish(conv::toMsg(result.steps, model_.sole, map_frame_));
  const FootstepArray full = conv::toMsg(result.full_plan, model_.sole, map_frame_);
  double max_cost = 0.0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    max_cost = planner_->parameters().max_safety_cost;
  }
  const double mid_x = 0.5 * (request.start_left.x + request.start_right.x);
  const double mid_y = 0.5 * (request.start_left.y + request.start_right.y);
  markers_publisher_.publish(footstepMarkers(full, result.first_unknown_index, max_cost, mid_x, mid_y, start_mid_z));
}

bool FootstepPlannerRos::planService(PlanFootsteps::Request& request, PlanFootsteps::Response& response) {
  handle(request, &response, [](const planner::SearchProgress&) { return ros::ok(); });
  return true;
}

void FootstepPlannerRos::executeAction(const PlanFootstepsGoalConstPtr& goal) {
  PlanFootstepsResult result;
  handle(*goal, &result, [this](const planner::SearchProgress& progress) {
    PlanFootstepsFeedback feedback;
    feedback.expansions = progress.expansions;
    feedback.elapsed = progress.elapsed;
    feedback.best_distance_to_goal = progress.best_distance_to_goal;
    action_server_->publishFeedback(feedback);
    return ros::ok() && !action_server_->isPreemptRequested();
  });
  if (result.status.code == Status::PREEMPTED) {
    action_server_->setPreempted(result, result.status.message);
  } else if (result.status.code == Status::OK || result.status.code == Status::PARTIAL_PLAN) {
    action_server_->setSucceeded(result, result.status.message);
  } else {
    action_server_->setAborted(result, result.status.message);
  }
}

// ---------------------------------------------------------------------------------------------------
// inputs

void FootstepPlannerRos::onTable(const MaterialCostArray::ConstPtr& message) {
  int skipped = 0;
  terrain::SafetyCostTable table = conv::tableFromMsg(*message, &skipped);
  if (skipped > 0) ROS_WARN_NAMED(kName, "safety-cost table: %d entries with an invalid label or cost ignored", skipped);
  std::lock_guard<std::mutex> lock(mutex_);
  costs_ = std::move(table);
  ROS_INFO_NAMED(kName, "safety-cost table: %zu known materials", costs_.size());
}

void FootstepPlannerRos::onCloud(const sensor_msgs::PointCloud2::ConstPtr& cloud) {
  Eigen::Isometry3d cloud_to_map = Eigen::Isometry3d::Identity();
  if (cloud->header.frame_id != map_frame_) {
    try {
      cloud_to_map = tf2::transformToEigen(tf_buffer_.lookupTransform(map_frame_, cloud->header.frame_id,
                                                                      cloud->header.stamp, ros::Duration(tf_timeout_)));
    } catch (const tf2::TransformException& e) {
      ROS_WARN_THROTTLE_NAMED(5.0, kName, "cloud dropped: %s", e.what());
      return;
    }
  }
  std::vector<terrain::LabelledPoint> points;
  std::string error;
  if (!conv::labelledPointsFromMsg(*cloud, cloud_to_map, &points, &error)) {
    ROS_WARN_THROTTLE_NAMED(5.0, kName, "cloud dropped: %s", error.c_str());
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (cloud_replaces_map_) map_.clear();  // each cloud is a whole terrain (semantic_mapping's terrain_cloud)
  const terrain::FusionReport report = fusion_->integrate(points, class_names_);
  ROS_DEBUG_NAMED(kName, "cloud fused: %zu points used, %zu dropped, %zu cells", report.points_used,
                  report.points_dropped, report.cells_updated);
}

void FootstepPlannerRos::copyTunables(const planner::PlannerParameters& p, FootstepPlannerConfig* config) {
  config->safety_weight = p.safety_weight;
  config->heuristic_weight = p.heuristic_weight;
  config->max_safety_cost = p.max_safety_cost;
  config->unknown_cost = p.support.unknown_cost;
  config->time_limit = p.time_limit;
  config->lattice_resolution = p.lattice_resolution;
}

void FootstepPlannerRos::onReconfigure(FootstepPlannerConfig& config, std::uint32_t /*level*/) {
  std::lock_guard<std::mutex> lock(mutex_);
  planner::PlannerParameters p = planner_->parameters();
  p.safety_weight = config.safety_weight;
  p.heuristic_weight = config.heuristic_weight;
  p.max_safety_cost = config.max_safety_cost;
  p.support.unknown_cost = config.unknown_cost;
  p.time_limit = config.time_limit;
  p.lattice_resolution = config.lattice_resolution;
  std::string error;
  if (!planner_->setParameters(p, &error)) {
    ROS_WARN_NAMED(kName, "reconfigure refused: %s", error.c_str());
    copyTunables(planner_->parameters(), &config);
    return;
  }
  ROS_INFO_NAMED(kName,
                 "reconfigured: w_s %.3g, epsilon %.3g, c_max %.3g, unknown cost %.3g, time limit %.3g s, lattice %.3g m",
                 p.safety_weight, p.heuristic_weight, p.max_safety_cost, p.support.unknown_cost, p.time_limit,
                 p.lattice_resolution);
}

}  // namespace safe_locomotion
