// Randomized camera scenes for the segmentation dataset: footholds, debris and leaning planks on a
// floor, the robot's own links, lighting, appearance and camera noise, all a pure function of a seed.
#pragma once

#include "safe_locomotion/scenario/scenario.hpp"
#include "safe_locomotion/sim/camera.hpp"
#include "safe_locomotion/sim/robot_model.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace safe_locomotion::tools {

/// Class order of the segmentation model: material names, then robot, then unknown (no hit).
const std::vector<std::string>& datasetClasses();

/// What one dataset sample renders: a scene, a camera config and its pose.
struct RandomScene {
  sim::SceneView view;
  sim::CameraConfig camera;
  Eigen::Isometry3d world_from_optical{Eigen::Isometry3d::Identity()};
};

/// Builds scene `seed`. `materials` gives the nominal appearance (the shipped worlds' materials,
/// by name: floor, metal_frame, board, sponge, debris); `shifted` draws lighting, texture scale and
/// colour jitter from ranges the unshifted scenes never use. `camera_template` gives resolution
/// and field of view. Throws std::invalid_argument if a class material is missing.
RandomScene randomScene(std::uint64_t seed, bool shifted, const std::map<std::string, scenario::Material>& materials,
                        const sim::RobotModel& robot, const sim::CameraConfig& camera_template);

/// Class index per pixel (datasetClasses() order) of a rendered label image; `view` maps label ids.
std::vector<std::uint8_t> classIndices(const std::vector<std::uint8_t>& labels, const sim::SceneView& view);

}  // namespace safe_locomotion::tools
