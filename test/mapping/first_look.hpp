// The robot's first look at a scene from its start stance, through the whole perception chain:
// simulated RGBD frames of both cameras -> the shipped segmentation model -> labelled clouds (robot
// pixels excluded) -> the semantic OctoMap, with the two stance soles marked as support. Shared by
// the map tests of the Fig. 9 scene; ROS-free; runs in the package root.
#pragma once

#include "safe_locomotion/mapping/semantic_octomap.hpp"
#include "safe_locomotion/scenario/scenario.hpp"

#include <Eigen/Geometry>

#include <array>
#include <memory>
#include <vector>

namespace safe_locomotion::mapping_test {

struct FirstLook {
  std::unique_ptr<mapping::SemanticOctoMap> map;
  std::vector<mapping::InsertReport> inserts;  ///< one per camera
  std::array<Eigen::Isometry3d, 2> soles;      ///< true left and right sole poses (map frame)
};

/// Settles the simulated robot at the scene's start, renders both cameras once and fuses what the
/// shipped model makes of them (2 OpenCV threads). The soles are marked with CHIDORI's 0.22 x 0.13 m
/// footprint (config/chidori_footsteps.yaml).
FirstLook lookFromStart(const scenario::Scenario& scene);

/// Adds to `look` what both cameras see with the robot turned in place by `yaw` [rad] at the start.
void lookTurned(const scenario::Scenario& scene, double yaw, FirstLook& look);

}  // namespace safe_locomotion::mapping_test
