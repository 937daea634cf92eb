// Per-pixel material labels from an RGB image with an FCN-8s ONNX model on OpenCV DNN (CPU).
// ROS-free. One segment() at a time per segmenter.
#pragma once

#include "safe_locomotion/perception/segmenter_config.hpp"
#include "safe_locomotion/perception/transposed_convolution.hpp"

#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>

#include <memory>
#include <string>
#include <vector>

namespace safe_locomotion::perception {

/// The labels of one image.
struct Segmentation {
  cv::Mat labels;      ///< CV_8UC1, class index (SegmenterConfig::class_names order), input image size
  cv::Mat confidence;  ///< CV_32FC1, softmax probability of the chosen class [0, 1]
  double inference_ms{0.0};  ///< wall time of the network forward pass [ms]
};

class MaterialSegmenter {
 public:
  /// Loads the model and runs one warm-up forward pass. Throws PerceptionError for an invalid
  /// config, a missing or unreadable model, or a model whose output channels differ from the
  /// number of class names (or whose output size differs from its input size).
  explicit MaterialSegmenter(const SegmenterConfig& config);

  const SegmenterConfig& config() const { return config_; }
  const std::vector<std::string>& classNames() const { return config_.class_names; }
  /// Index of a class name, -1 if absent.
  int classIndex(const std::string& name) const;

  /// Segments an 8-bit, 3-channel image (`bgr`: channel order B, G, R as OpenCV reads files;
  /// else R, G, B), resized to the model input and the labels resized back (nearest neighbour).
  /// Throws PerceptionError on an empty image or another type; `out` is then unchanged.
  void segment(const cv::Mat& image, bool bgr, Segmentation& out);

  /// True when the network's last upsampling runs in TransposedConvolution (it matched OpenCV's
  /// layer on the warm-up input), false when OpenCV runs the whole network.
  bool ownUpsampling() const { return upsampling_ != nullptr; }

 private:
  /// Takes the last layer over when it is a bias-free Deconvolution and ours gives its output.
  void takeOverLastUpsampling();

  SegmenterConfig config_;
  cv::dnn::Net net_;
  cv::Mat scores_;  ///< last network output, 1 x C x H x W
  cv::Mat blob_;  ///< network input, 1 x 3 x H x W
  std::string head_name_;  ///< the layer whose output the own upsampling takes
  std::unique_ptr<TransposedConvolution> upsampling_;
  cv::Mat top_, mask_, sum_, shifted_;  ///< post-processing scratch of the input size
};

}  // namespace safe_locomotion::perception
