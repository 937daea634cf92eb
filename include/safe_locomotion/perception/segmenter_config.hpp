// Configuration of the material segmenter: which ONNX model, its classes and input normalisation.
// ROS-free; the node fills it from its parameters, tests from models/material_fcn8s.yaml.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace safe_locomotion::perception {

struct SegmenterConfig {
  std::string model_path;               ///< ONNX file (models/material_fcn8s.onnx)
  std::vector<std::string> class_names; ///< one per output channel, in channel order
  std::array<double, 3> mean{{0, 0, 0}};///< per channel R, G, B, subtracted from pixels in [0, 255]
  double scale{1.0};                    ///< network input = (pixel - mean) * scale [-]
  int input_width{320};                 ///< [px], a multiple of 32
  int input_height{256};                ///< [px], a multiple of 32
  int threads{1};                       ///< OpenCV DNN threads, >= 1
  /// Run the network's last upsampling (FCN-8s's 16/8/4 transposed convolution) in our own
  /// TransposedConvolution where it gives OpenCV's output; false: OpenCV runs the whole network.
  bool own_upsampling{true};
};

/// Empty string when usable (classes present and unique, input size positive multiples of 32,
/// scale finite and > 0, threads >= 1), else why not.
std::string validate(const SegmenterConfig& config);

/// Reads classes, mean, scale, input_width and input_height from a model's YAML card
/// (models/material_fcn8s.yaml) into `config`, keeping its model_path and threads. Throws
/// PerceptionError naming the file and key.
void loadModelDescription(const std::string& yaml_path, SegmenterConfig& config);

}  // namespace safe_locomotion::perception
