// make_dataset: renders randomized scenes through the simulator's ray-cast camera and writes
// RGB, class-index label and depth images for training and testing the segmentation model.
//
//   make_dataset --out DIR --split NAME --count N --seed-base S [--shifted] [--materials WORLD.yaml]
//                [--urdf FILE]
//
// Files: DIR/NAME/NNNNN_rgb.png (8-bit RGB), NNNNN_label.png (8-bit class index, datasetClasses()
// order), NNNNN_depth.png (16-bit depth [mm], 0 = no return); DIR/NAME/classes.txt.
// Sample i uses scene seed S + i, so splits with disjoint seed ranges share no scene.
#include "random_scene.hpp"

#include "safe_locomotion/scenario/scenario.hpp"
#include "safe_locomotion/sim/camera.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

namespace {

struct Options {
  std::string out;
  std::string split;
  int count{0};
  std::uint64_t seed_base{0};
  bool shifted{false};
  std::string materials{"config/worlds/fig9.yaml"};
  std::string urdf{"urdf/chidori.urdf"};
};

int usage(const char* why) {
  std::cerr << "make_dataset: " << why
            << "\nusage: make_dataset --out DIR --split NAME --count N --seed-base S [--shifted] "
               "[--materials WORLD.yaml] [--urdf FILE]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace safe_locomotion;
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--out") o.out = value();
    else if (a == "--split") o.split = value();
    else if (a == "--count") o.count = std::atoi(value().c_str());
    else if (a == "--seed-base") o.seed_base = std::strtoull(value().c_str(), nullptr, 10);
    else if (a == "--shifted") o.shifted = true;
    else if (a == "--materials") o.materials = value();
    else if (a == "--urdf") o.urdf = value();
    else return usage(("unknown argument '" + a + "'").c_str());
  }
  if (o.out.empty() || o.split.empty() || o.count <= 0) return usage("need --out, --split and --count > 0");
  try {
    const scenario::Scenario world = scenario::loadScenario(o.materials);
    const sim::RobotModel robot = sim::RobotModel::fromFile(o.urdf);
    const std::filesystem::path dir = std::filesystem::path(o.out) / o.split;
    std::filesystem::create_directories(dir);
    {
      std::ofstream classes(dir / "classes.txt");
      for (const std::string& c : tools::datasetClasses()) classes << c << "\n";
    }
    std::vector<double> pixels(tools::datasetClasses().size(), 0.0);
    sim::CameraConfig camera_template;  // 320 x 256, 60 deg: the robot's cameras
    sim::CameraFrame frame;
    for (int i = 0; i < o.count; ++i) {
      const std::uint64_t seed = o.seed_base + static_cast<std::uint64_t>(i);
      const tools::RandomScene scene = tools::randomScene(seed, o.shifted, world.materials, robot, camera_template);
      const sim::RayCastCamera camera(scene.camera);
      camera.render(scene.view, scene.world_from_optical, seed, frame);
      const int w = frame.intrinsics.width, h = frame.intrinsics.height;
      cv::Mat rgb(h, w, CV_8UC3, frame.rgb.data());
      cv::Mat bgr;
      cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
      std::vector<std::uint8_t> classes = tools::classIndices(frame.label, scene.view);
      for (std::uint8_t c : classes) pixels[c] += 1.0;
      cv::Mat depth(h, w, CV_16UC1);
      for (int k = 0; k < w * h; ++k) {
        const float z = frame.depth[k];
        depth.at<std::uint16_t>(k / w, k % w) =
            std::isfinite(z) ? static_cast<std::uint16_t>(std::min(65535.0f, std::round(z * 1000.0f))) : 0;
      }
      char stem[32];
      std::snprintf(stem, sizeof stem, "%05d", i);
      const std::string base = (dir / stem).string();
      if (!cv::imwrite(base + "_rgb.png", bgr) ||
          !cv::imwrite(base + "_label.png", cv::Mat(h, w, CV_8UC1, classes.data())) ||
          !cv::imwrite(base + "_depth.png", depth)) {
        std::cerr << "make_dataset: cannot write " << base << "_*.png\n";
        return 1;
      }
    }
    double total = 0.0;
    for (double p : pixels) total += p;
    std::cout << "make_dataset: " << o.count << " samples in " << dir.string() << (o.shifted ? " (shifted)" : "")
              << "; class shares:";
    for (std::size_t c = 0; c < pixels.size(); ++c) {
      std::printf(" %s=%.3f", tools::datasetClasses()[c].c_str(), pixels[c] / total);
    }
    std::cout << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "make_dataset: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
