#include "first_look.hpp"

#include "safe_locomotion/perception/labelled_cloud.hpp"
#include "safe_locomotion/perception/material_segmenter.hpp"
#include "safe_locomotion/sim/simulator.hpp"

#include <pcl/common/transforms.h>

#include <cstdio>

namespace safe_locomotion::mapping_test {

namespace {

// Renders both cameras of the robot settled at `scene`'s start and inserts them into `map`.
std::array<Eigen::Isometry3d, 2> look(const scenario::Scenario& scene, mapping::SemanticOctoMap& map,
                                      std::vector<mapping::InsertReport>& inserts) {
  sim::SimConfig config;
  config.cameras_enabled = false;  // rendered on demand below
  sim::Simulator sim(sim::RobotModel::fromFile("urdf/chidori.urdf"), config, scene);
  sim.run(0.2);  // settled on its soles

  perception::SegmenterConfig seg;
  seg.model_path = "models/material_fcn8s.onnx";
  seg.threads = 2;
  perception::loadModelDescription("models/material_fcn8s.yaml", seg);
  perception::MaterialSegmenter segmenter(seg);
  perception::CloudOptions cloud_options;
  cloud_options.excluded_classes = {segmenter.classIndex("robot"), segmenter.classIndex("unknown")};
  cloud_options.margin_classes = {segmenter.classIndex("robot")};
  cloud_options.max_depth = 4.0;
  for (std::size_t camera = 0; camera < sim.cameraCount(); ++camera) {
    sim.renderCamera(camera);
    const sim::CameraFrame& f = sim.cameraFrame(camera);
    const int w = f.intrinsics.width, h = f.intrinsics.height;
    const cv::Mat rgb(h, w, CV_8UC3, const_cast<std::uint8_t*>(f.rgb.data()));
    const cv::Mat depth(h, w, CV_32FC1, const_cast<float*>(f.depth.data()));
    perception::Segmentation s;
    segmenter.segment(rgb, false, s);
    const auto cloud = perception::labelledCloud(depth, s.labels, s.confidence,
                                                 {f.intrinsics.fx, f.intrinsics.fy, f.intrinsics.cx, f.intrinsics.cy},
                                                 cloud_options);
    pcl::PointCloud<pcl::PointXYZL> in_map;
    pcl::transformPointCloud(*cloud, in_map, f.world_from_optical.matrix().cast<float>());
    inserts.push_back(map.insert(in_map, f.world_from_optical.translation()));
    std::printf("camera %zu: %zu points, %zu hit voxels, inserted in %.1f ms\n", camera, inserts.back().points,
                inserts.back().hit_voxels, inserts.back().milliseconds);
  }
  return {sim.linkPose("l_sole"), sim.linkPose("r_sole")};
}

}  // namespace

FirstLook lookFromStart(const scenario::Scenario& scene) {
  FirstLook first;
  perception::SegmenterConfig seg;
  perception::loadModelDescription("models/material_fcn8s.yaml", seg);
  first.map = std::make_unique<mapping::SemanticOctoMap>(mapping::SemanticMapParameters{}, seg.class_names);
  first.soles = look(scene, *first.map, first.inserts);
  for (const Eigen::Isometry3d& sole : first.soles) first.map->addStanceSole(sole, 0.22, 0.13);
  return first;
}

void lookTurned(const scenario::Scenario& scene, double yaw, FirstLook& first) {
  scenario::Scenario turned = scene;
  turned.robot_start.yaw += yaw;
  look(turned, *first.map, first.inserts);
}

}  // namespace safe_locomotion::mapping_test
