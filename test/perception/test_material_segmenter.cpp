// The shipped segmentation model through OpenCV DNN: it loads, agrees with the torch reference
// pixel for pixel, segments held-out test images to the IoU goals, and bad models or
// configurations are clear errors.
#include "safe_locomotion/perception/material_segmenter.hpp"
#include "safe_locomotion/perception/perception_error.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

namespace safe_locomotion::perception {
namespace {

const char* kModel = "models/material_fcn8s.onnx";
const char* kModelYaml = "models/material_fcn8s.yaml";
const char* kData = "test/perception/data";

SegmenterConfig shippedConfig(int threads = 1) {
  SegmenterConfig c;
  c.model_path = kModel;
  c.threads = threads;
  loadModelDescription(kModelYaml, c);
  return c;
}

TEST(MaterialSegmenter, ShippedModelLoadsWithItsClasses) {
  const SegmenterConfig c = shippedConfig();
  const std::vector<std::string> expected{"floor", "metal_frame", "board", "sponge", "debris", "robot", "unknown"};
  EXPECT_EQ(c.class_names, expected);
  MaterialSegmenter segmenter(c);
  EXPECT_EQ(segmenter.classIndex("robot"), 5);
  EXPECT_EQ(segmenter.classIndex("glass"), -1);
  EXPECT_TRUE(segmenter.ownUpsampling()) << "the last upsampling should run in TransposedConvolution";
  EXPECT_LT(std::filesystem::file_size(kModel), 20u * 1000u * 1000u) << "the model must stay under 20 MB";
}

// C++ (OpenCV DNN) and torch (the training script's export check) on the same fixed input.
TEST(MaterialSegmenter, ArgmaxAgreesWithTorchReference) {
  MaterialSegmenter segmenter(shippedConfig());
  const cv::Mat bgr = cv::imread(std::string(kData) + "/reference_rgb.png", cv::IMREAD_COLOR);
  const cv::Mat reference = cv::imread(std::string(kData) + "/reference_torch_labels.png", cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(bgr.empty());
  ASSERT_EQ(reference.type(), CV_8UC1);
  Segmentation s;
  segmenter.segment(bgr, true, s);
  ASSERT_EQ(s.labels.size(), reference.size());
  const double agree = static_cast<double>(cv::countNonZero(s.labels == reference)) / reference.total();
  std::printf("argmax agreement with torch: %.5f\n", agree);
  EXPECT_GE(agree, 0.999);
  // Confidence is a probability, at least 1/classes for the winner.
  double lo, hi;
  cv::minMaxLoc(s.confidence, &lo, &hi);
  EXPECT_GE(lo, 1.0 / 7 - 1e-6);
  EXPECT_LE(hi, 1.0 + 1e-6);
  EXPECT_GT(s.inference_ms, 0.0);
}

// The shipped subset of the held-out test split (scene seeds never used for training).
TEST(MaterialSegmenter, HeldOutTestSubsetReachesIoUGoals) {
  MaterialSegmenter segmenter(shippedConfig(2));
  const int classes = static_cast<int>(segmenter.classNames().size());
  std::vector<double> inter(classes, 0.0), uni(classes, 0.0);
  int images = 0;
  for (int i = 0;; ++i) {
    char stem[64];
    std::snprintf(stem, sizeof stem, "%s/test_subset/%05d", kData, i);
    if (!std::filesystem::exists(std::string(stem) + "_rgb.png")) break;
    const cv::Mat bgr = cv::imread(std::string(stem) + "_rgb.png", cv::IMREAD_COLOR);
    const cv::Mat truth = cv::imread(std::string(stem) + "_label.png", cv::IMREAD_UNCHANGED);
    ASSERT_EQ(truth.type(), CV_8UC1);
    Segmentation s;
    segmenter.segment(bgr, true, s);
    for (int c = 0; c < classes; ++c) {
      const cv::Mat p = s.labels == c, t = truth == c;
      inter[c] += cv::countNonZero(p & t);
      uni[c] += cv::countNonZero(p | t);
    }
    ++images;
  }
  ASSERT_GE(images, 10);
  double sum = 0.0;
  int present = 0;
  for (int c = 0; c < classes; ++c) {
    if (uni[c] == 0) continue;
    const double iou = inter[c] / uni[c];
    std::printf("IoU %-12s %.4f\n", segmenter.classNames()[c].c_str(), iou);
    EXPECT_GE(iou, 0.80) << segmenter.classNames()[c];
    sum += iou;
    ++present;
  }
  ASSERT_EQ(present, classes) << "the subset should show every class";
  std::printf("mIoU %.4f over %d images\n", sum / present, images);
  EXPECT_GE(sum / present, 0.90);
}

TEST(MaterialSegmenter, BadModelsAndConfigsAreClearErrors) {
  SegmenterConfig missing = shippedConfig();
  missing.model_path = "models/no_such_model.onnx";
  EXPECT_THROW(MaterialSegmenter{missing}, PerceptionError);

  const std::string corrupt = (std::filesystem::temp_directory_path() / "safe_locomotion_corrupt_model.onnx").string();
  std::ofstream(corrupt) << "not an onnx model";
  SegmenterConfig bad = shippedConfig();
  bad.model_path = corrupt;
  EXPECT_THROW(MaterialSegmenter{bad}, PerceptionError);
  std::filesystem::remove(corrupt);

  SegmenterConfig fewer = shippedConfig();
  fewer.class_names.pop_back();  // 6 names for a 7-class model
  try {
    MaterialSegmenter segmenter(fewer);
    ADD_FAILURE() << "a class-count mismatch must be refused";
  } catch (const PerceptionError& e) {
    EXPECT_NE(std::string(e.what()).find("7 output classes"), std::string::npos) << e.what();
  }

  SegmenterConfig odd = shippedConfig();
  odd.input_width = 300;  // not a multiple of 32
  EXPECT_THROW(MaterialSegmenter{odd}, PerceptionError);
  SegmenterConfig twice = shippedConfig();
  twice.class_names[1] = "floor";
  EXPECT_THROW(MaterialSegmenter{twice}, PerceptionError);
  SegmenterConfig none;
  EXPECT_THROW(loadModelDescription("models/no_such.yaml", none), PerceptionError);

  MaterialSegmenter segmenter(shippedConfig());
  Segmentation s;
  EXPECT_THROW(segmenter.segment(cv::Mat(), true, s), PerceptionError);
  EXPECT_THROW(segmenter.segment(cv::Mat(256, 320, CV_8UC1, cv::Scalar(0)), true, s), PerceptionError);
  EXPECT_TRUE(s.labels.empty()) << "a refused image changes nothing";
  // Another size is resized in and the labels come back at that size.
  segmenter.segment(cv::Mat(120, 160, CV_8UC3, cv::Scalar(100, 120, 140)), true, s);
  EXPECT_EQ(s.labels.size(), cv::Size(160, 120));
}

}  // namespace
}  // namespace safe_locomotion::perception

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
