// Segmentation and mapping benchmark (run from the package root of a Release build): the shipped
// model at 320x256 on 1 and 2 OpenCV threads, the end-to-end latency from image to labelled cloud,
// mIoU on the shipped held-out test subset, and the semantic OctoMap's insertion time per cloud of
// the Fig. 9 scene (ray decimation 4, against every endpoint's ray as the baseline in the same run).
// Prints medians and ratios; the last line is key=value pairs.
#include "safe_locomotion/mapping/semantic_octomap.hpp"
#include "safe_locomotion/perception/labelled_cloud.hpp"
#include "safe_locomotion/perception/material_segmenter.hpp"
#include "safe_locomotion/scenario/scenario.hpp"
#include "safe_locomotion/sim/simulator.hpp"

#include <opencv2/imgcodecs.hpp>
#include <pcl/common/transforms.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

using namespace safe_locomotion;

namespace {

double now_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

perception::SegmenterConfig shipped(int threads) {
  perception::SegmenterConfig c;
  c.model_path = "models/material_fcn8s.onnx";
  c.threads = threads;
  perception::loadModelDescription("models/material_fcn8s.yaml", c);
  return c;
}

struct Sample {
  cv::Mat bgr, truth;
};

std::vector<Sample> testSubset() {
  std::vector<Sample> out;
  for (int i = 0;; ++i) {
    char stem[64];
    std::snprintf(stem, sizeof stem, "test/perception/data/test_subset/%05d", i);
    if (!std::filesystem::exists(std::string(stem) + "_rgb.png")) break;
    out.push_back({cv::imread(std::string(stem) + "_rgb.png", cv::IMREAD_COLOR),
                   cv::imread(std::string(stem) + "_label.png", cv::IMREAD_UNCHANGED)});
  }
  return out;
}

// Median frame time [ms] of `frames` segmentations cycling through the subset.
double frameMs(perception::MaterialSegmenter& s, const std::vector<Sample>& images, int frames) {
  std::vector<double> ms;
  perception::Segmentation out;
  for (int i = 0; i < frames; ++i) {
    const double t0 = now_ms();
    s.segment(images[i % images.size()].bgr, true, out);
    ms.push_back(now_ms() - t0);
  }
  return median(ms);
}

}  // namespace

int main() {
  try {
    const std::vector<Sample> images = testSubset();
    if (images.empty()) {
      std::fprintf(stderr, "segmentation_bench: no test/perception/data/test_subset (run from the package root)\n");
      return 2;
    }
    constexpr int kFrames = 40;
    double ms1, ms2, miou = 0.0;
    {
      perception::MaterialSegmenter one(shipped(1));
      ms1 = frameMs(one, images, kFrames);
    }
    perception::MaterialSegmenter two(shipped(2));
    ms2 = frameMs(two, images, kFrames);
    {  // mIoU on the shipped held-out subset
      const int classes = static_cast<int>(two.classNames().size());
      std::vector<double> inter(classes, 0.0), uni(classes, 0.0);
      perception::Segmentation s;
      for (const Sample& sample : images) {
        two.segment(sample.bgr, true, s);
        for (int c = 0; c < classes; ++c) {
          inter[c] += cv::countNonZero((s.labels == c) & (sample.truth == c));
          uni[c] += cv::countNonZero((s.labels == c) | (sample.truth == c));
        }
      }
      int present = 0;
      for (int c = 0; c < classes; ++c) {
        if (uni[c] > 0) miou += inter[c] / uni[c], ++present;
      }
      miou /= std::max(1, present);
    }
    std::printf("segmentation 320x256: 1 thread %.1f ms (%.1f fps), 2 threads %.1f ms (%.1f fps), ratio %.2f\n", ms1,
                1000.0 / ms1, ms2, 1000.0 / ms2, ms1 / ms2);
    std::printf("mIoU on %zu held-out test images: %.4f\n", images.size(), miou);

    // Fig. 9 from the start stance: both cameras' frames, their labelled clouds in the map frame.
    const scenario::Scenario scene = scenario::loadScenario("config/worlds/fig9.yaml");
    sim::SimConfig config;
    config.cameras_enabled = false;
    sim::Simulator sim(sim::RobotModel::fromFile("urdf/chidori.urdf"), config, scene);
    sim.run(0.2);
    perception::CloudOptions options;
    options.excluded_classes = {two.classIndex("robot"), two.classIndex("unknown")};
    options.margin_classes = {two.classIndex("robot")};
    options.max_depth = 4.0;
    std::vector<pcl::PointCloud<pcl::PointXYZL>> clouds;
    std::vector<Eigen::Vector3d> origins;
    std::vector<double> e2e;
    for (std::size_t camera = 0; camera < sim.cameraCount(); ++camera) {
      sim.renderCamera(camera);
      const sim::CameraFrame& f = sim.cameraFrame(camera);
      const int w = f.intrinsics.width, h = f.intrinsics.height;
      const cv::Mat rgb(h, w, CV_8UC3, const_cast<std::uint8_t*>(f.rgb.data()));
      const cv::Mat depth(h, w, CV_32FC1, const_cast<float*>(f.depth.data()));
      const perception::PinholeIntrinsics k{f.intrinsics.fx, f.intrinsics.fy, f.intrinsics.cx, f.intrinsics.cy};
      pcl::PointCloud<pcl::PointXYZL>::Ptr cloud;
      for (int rep = 0; rep < 10; ++rep) {
        const double t0 = now_ms();
        perception::Segmentation s;
        two.segment(rgb, false, s);
        cloud = perception::labelledCloud(depth, s.labels, s.confidence, k, options);
        e2e.push_back(now_ms() - t0);
      }
      clouds.emplace_back();
      pcl::transformPointCloud(*cloud, clouds.back(), f.world_from_optical.matrix().cast<float>());
      origins.push_back(f.world_from_optical.translation());
    }
    std::printf("image to labelled cloud (2 threads): %.1f ms median\n", median(e2e));

    // Insertion: first look, then 10 more looks of both cameras (the robot standing, as in a check).
    auto insertion = [&](int decimation, double* first_ms) {
      mapping::SemanticMapParameters p;
      p.ray_decimation = decimation;
      mapping::SemanticOctoMap map(p, two.classNames());
      std::vector<double> ms;
      *first_ms = 0.0;
      for (int look = 0; look < 11; ++look) {
        for (std::size_t c = 0; c < clouds.size(); ++c) {
          const double t = map.insert(clouds[c], origins[c]).milliseconds;
          if (look == 0) *first_ms += t / clouds.size();
          else ms.push_back(t);
        }
      }
      return median(ms);
    };
    double first_base, first_ours;
    const double base_ms = insertion(1, &first_base);
    const double ours_ms = insertion(4, &first_ours);
    std::size_t points = 0;
    for (const auto& c : clouds) points += c.size();
    std::printf("map insertion per cloud (%zu points on average): every ray %.1f ms (first look %.1f), decimation 4 "
                "%.1f ms (first look %.1f), ratio %.2f\n",
                points / clouds.size(), base_ms, first_base, ours_ms, first_ours, base_ms / ours_ms);
    std::printf("fps_1thread=%.1f fps_2threads=%.1f miou=%.4f map_insert_ms=%.1f e2e_ms=%.1f map_insert_first_ms=%.1f "
                "map_insert_every_ray_ms=%.1f\n",
                1000.0 / ms1, 1000.0 / ms2, miou, ours_ms, median(e2e), first_ours, base_ms);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "segmentation_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
