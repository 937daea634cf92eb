#include "first_look.hpp"

#include "safe_locomotion/perception/labelled_cloud.hpp"
#include "safe_locomotion/perception/material_segmenter.hpp"
#include "safe_locomotion/sim/simulator.hpp"

#include <pcl/common/transforms.h>

#include <cstdio>

namespace safe_locomotion::mapping_test {

FirstLook lookFromStart(const scenario::Scenario& scene) {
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

  FirstLook look;
  look.map = std::make_unique<mapping::SemanticOctoMap>(mapping::SemanticMapParameters{}, segmenter.classNames());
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
    look.inserts.push_back(look.map->insert(in_map, f.world_from_optical.translation()));
    std::printf("camera %zu: %zu points, %zu hit voxels, inserted in %.1f ms\n", camera, look.inserts.back().points,
                look.inserts.back().hit_voxels, look.inserts.back().milliseconds);
  }
  look.soles = {sim.linkPose("l_sole"), sim.linkPose("r_sole")};
  for (const Eigen::Isometry3d& sole : look.soles) look.map->addStanceSole(sole, 0.22, 0.13);
  return look;
}

}  // namespace safe_locomotion::mapping_test
