// Segmentation and mapping benchmark (run from the package root of a Release build): the shipped
// model at 320x256 on 1 and 2 OpenCV threads, the end-to-end latency from image to labelled cloud,
// mIoU on the shipped held-out test subset, and the semantic OctoMap's insertion time per cloud of
// the Fig. 9 scene, against the baseline in the same run: OctoMap's own discretized insertPointCloud
// (one ray per endpoint voxel, cut at max_range) with a label vote per point, which is how the map
// inserted before, profiled stage by stage. Prints medians and ratios; the last line is key=value pairs.
#include "safe_locomotion/mapping/semantic_octomap.hpp"
#include "safe_locomotion/perception/labelled_cloud.hpp"
#include "safe_locomotion/perception/material_segmenter.hpp"
#include "safe_locomotion/scenario/scenario.hpp"
#include "safe_locomotion/sim/simulator.hpp"

#include <octomap/OcTree.h>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <pcl/common/transforms.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>
#include <thread>
#include <unordered_map>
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

// The machine's 1-minute load average: the frame rates are only as good as the cores left free.
double loadAverage() {
  double load = -1.0;
  if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = -1.0;
    std::fclose(f);
  }
  return load;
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

// CPU time of the process (all its threads) [ms].
double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

struct FrameTimes {
  double frame{0.0};    ///< median wall time of a whole segment() [ms]
  double network{0.0};  ///< of which input blob, forward pass and the last upsampling (median) [ms]
  double cpu{0.0};      ///< median CPU time of a segment(), all threads [ms]
};

// Medians of `frames` segmentations cycling through the subset.
FrameTimes frameMs(perception::MaterialSegmenter& s, const std::vector<Sample>& images, int frames) {
  std::vector<double> ms, network, cpu;
  perception::Segmentation out;
  for (int i = 0; i < frames; ++i) {
    const double t0 = now_ms(), c0 = cpu_ms();
    s.segment(images[i % images.size()].bgr, true, out);
    cpu.push_back(cpu_ms() - c0);
    ms.push_back(now_ms() - t0);
    network.push_back(out.inference_ms);
  }
  return {median(ms), median(network), median(cpu)};
}

// Median CPU time per frame [ms] of `a` and `b` (one thread each) on the same frames, in alternating
// blocks of 10: CPU time does not count the waits for a core that the machine's load adds.
std::pair<double, double> interleavedCpuMs(perception::MaterialSegmenter& a, perception::MaterialSegmenter& b,
                                           const std::vector<Sample>& images, int frames) {
  std::vector<double> ma, mb;
  perception::Segmentation out;
  for (int i = 0; i < frames; ++i) {
    perception::MaterialSegmenter& s = (i / 10) % 2 ? b : a;
    const double c0 = cpu_ms();
    s.segment(images[i % images.size()].bgr, true, out);
    ((i / 10) % 2 ? mb : ma).push_back(cpu_ms() - c0);
  }
  return {median(ma), median(mb)};
}

// The baseline insertion, stage by stage [ms].
struct BaselineTimes {
  double rays{0}, misses{0}, hits{0}, inner{0}, votes{0};
  double total() const { return rays + misses + hits + inner + votes; }
};

// How the map inserted a cloud before (the baseline): OctoMap's discretized insertion (one ray per
// endpoint voxel through computeUpdate, cut at max_range, a hit wins over a miss), lazy updates and
// one updateInnerOccupancy, then a label vote and the height of every point in its voxel's entry.
class BaselineMap {
 public:
  BaselineMap(double resolution, double max_range, std::size_t classes)
      : tree_(resolution), max_range_(max_range), classes_(classes) {
    tree_.setProbHit(0.7);
    tree_.setProbMiss(0.4);
  }
  BaselineTimes insert(const pcl::PointCloud<pcl::PointXYZL>& cloud, const Eigen::Vector3d& origin) {
    BaselineTimes t;
    double t0 = now_ms();
    const octomap::point3d o(static_cast<float>(origin.x()), static_cast<float>(origin.y()),
                             static_cast<float>(origin.z()));
    octomap::Pointcloud scan;
    octomap::KeySet endpoints;
    for (const pcl::PointXYZL& p : cloud) {
      const octomap::OcTreeKey key = tree_.coordToKey(p.x, p.y, p.z);
      if (endpoints.insert(key).second) scan.push_back(tree_.keyToCoord(key));
    }
    octomap::KeySet free_cells, occupied_cells;
    tree_.computeUpdate(scan, o, free_cells, occupied_cells, max_range_);
    t.rays = now_ms() - t0;
    t0 = now_ms();
    for (const octomap::OcTreeKey& key : free_cells) {
      if (occupied_cells.count(key)) continue;
      const octomap::OcTreeNode* node = tree_.updateNode(key, false, true);
      if (node && !tree_.isNodeOccupied(node)) labels_.erase(key);
    }
    t.misses = now_ms() - t0;
    t0 = now_ms();
    for (const octomap::OcTreeKey& key : occupied_cells) tree_.updateNode(key, true, true);
    t.hits = now_ms() - t0;
    t0 = now_ms();
    tree_.updateInnerOccupancy();
    t.inner = now_ms() - t0;
    t0 = now_ms();
    const double max2 = max_range_ * max_range_;
    for (const pcl::PointXYZL& p : cloud) {
      if ((octomap::point3d(p.x, p.y, p.z) - o).norm_sq() > max2) continue;
      Entry& e = labels_[tree_.coordToKey(p.x, p.y, p.z)];
      if (e.votes.empty()) e.votes.assign(classes_, 0.0f);
      e.votes[p.label] += 1.0f;
      e.z_sum += p.z;
      e.z_weight += 1.0;
      double total = 0.0;
      for (float x : e.votes) total += x;
      if (total > 50.0) {
        const double f = 50.0 / total;
        for (float& x : e.votes) x = static_cast<float>(x * f);
        e.z_sum *= f;
        e.z_weight *= f;
      }
    }
    t.votes = now_ms() - t0;
    return t;
  }

 private:
  struct Entry {
    std::vector<float> votes;
    double z_sum{0.0}, z_weight{0.0};
  };
  octomap::OcTree tree_;
  double max_range_;
  std::size_t classes_;
  std::unordered_map<octomap::OcTreeKey, Entry, octomap::OcTreeKey::KeyHash> labels_;
};

}  // namespace

int main() {
  try {
    const std::vector<Sample> images = testSubset();
    if (images.empty()) {
      std::fprintf(stderr, "segmentation_bench: no test/perception/data/test_subset (run from the package root)\n");
      return 2;
    }
    const double load_before = loadAverage();
    constexpr int kFrames = 100;
    FrameTimes t1, t2;
    double miou = 0.0;
    {
      perception::MaterialSegmenter one(shipped(1));
      t1 = frameMs(one, images, kFrames);
    }
    perception::MaterialSegmenter two(shipped(2));
    t2 = frameMs(two, images, kFrames);
    const double ms1 = t1.frame, ms2 = t2.frame;
    // Baseline of the last upsampling: OpenCV's Deconvolution layer (the whole network in OpenCV),
    // both on one thread (the last segmenter made sets OpenCV's thread count).
    perception::SegmenterConfig opencv_config = shipped(1);
    opencv_config.own_upsampling = false;
    perception::MaterialSegmenter opencv_only(opencv_config);
    perception::MaterialSegmenter own_one(shipped(1));
    const auto [own_up_ms, opencv_up_ms] = interleavedCpuMs(own_one, opencv_only, images, 2 * kFrames);
    cv::setNumThreads(2);  // the rest runs on 2 threads, as `two` was made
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
    std::printf("  of a frame: input blob + forward %.1f ms (1 thread) / %.1f ms (2 threads), argmax + softmax + "
                "copies %.1f / %.1f ms\n",
                t1.network, t2.network, t1.frame - t1.network, t2.frame - t2.network);
    std::printf("  CPU time per frame: 1 thread %.1f ms (%.1f fps where a core is free), 2 threads %.1f ms\n", t1.cpu,
                1000.0 / t1.cpu, t2.cpu);
    std::printf("  own last upsampling %s: %.1f ms CPU per frame (1 thread) against %.1f ms with OpenCV's layer, "
                "ratio %.2f (alternating blocks of 10 frames)\n",
                own_one.ownUpsampling() ? "on" : "OFF", own_up_ms, opencv_up_ms, opencv_up_ms / own_up_ms);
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
    constexpr int kLooks = 11;
    std::vector<double> ours_ms, base_ms;
    double ours_first = 0.0, base_first = 0.0;
    BaselineTimes base_stages;  // medians per stage over the later looks
    std::vector<BaselineTimes> stages;
    std::size_t hit_voxels = 0;
    {
      mapping::SemanticOctoMap map({}, two.classNames());
      BaselineMap base(0.02, mapping::SemanticMapParameters().max_range, two.classNames().size());
      for (int look = 0; look < kLooks; ++look) {
        for (std::size_t c = 0; c < clouds.size(); ++c) {  // alternate, so that load hits both alike
          const mapping::InsertReport r = map.insert(clouds[c], origins[c]);
          const BaselineTimes b = base.insert(clouds[c], origins[c]);
          if (look == 0) {
            ours_first += r.milliseconds / clouds.size();
            base_first += b.total() / clouds.size();
            hit_voxels += r.hit_voxels;
          } else {
            ours_ms.push_back(r.milliseconds);
            base_ms.push_back(b.total());
            stages.push_back(b);
          }
        }
      }
    }
    auto stage = [&](double BaselineTimes::*field) {
      std::vector<double> v;
      for (const BaselineTimes& b : stages) v.push_back(b.*field);
      return median(v);
    };
    base_stages = {stage(&BaselineTimes::rays), stage(&BaselineTimes::misses), stage(&BaselineTimes::hits),
                   stage(&BaselineTimes::inner), stage(&BaselineTimes::votes)};
    std::size_t points = 0;
    for (const auto& c : clouds) points += c.size();
    const double ours = median(ours_ms), base = median(base_ms);
    const double ours_max = std::max(ours_first, *std::max_element(ours_ms.begin(), ours_ms.end()));
    std::printf("map insertion per cloud (%zu points, %zu hit voxels on average): ours %.1f ms (first look %.1f), "
                "baseline %.1f ms (first look %.1f), ratio %.1f; ours at most %.1f ms\n",
                points / clouds.size(), hit_voxels / clouds.size(), ours, ours_first, base, base_first, base / ours,
                ours_max);
    std::printf("  baseline stages (median of later looks): rays %.1f ms, misses %.1f, hits %.1f, inner nodes %.1f, "
                "votes per point %.1f\n",
                base_stages.rays, base_stages.misses, base_stages.hits, base_stages.inner, base_stages.votes);
    std::printf("load average (1 min) %.2f before, %.2f after, on %u cores\n", load_before, loadAverage(),
                std::thread::hardware_concurrency());
    std::printf("fps_1thread=%.1f fps_2threads=%.1f miou=%.4f map_insert_ms=%.1f e2e_ms=%.1f map_insert_first_ms=%.1f "
                "map_insert_baseline_ms=%.1f fps_1thread_cpu=%.1f load=%.2f\n",
                1000.0 / ms1, 1000.0 / ms2, miou, std::max(ours, ours_first), median(e2e), ours_first, base,
                1000.0 / t1.cpu, load_before);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "segmentation_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
