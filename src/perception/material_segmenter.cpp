// OpenCV DNN inference as DESIGN.md section 6 verified it: readNetFromONNX, OPENCV backend on the
// CPU, blobFromImage with the training mean and scale, argmax over the channels. The last layer,
// FCN-8s's 16/8/4 upsampling, runs in TransposedConvolution when it gives OpenCV's result on the
// warm-up input (segmentation_bench: it was the slowest layer of the network).
#include "safe_locomotion/perception/material_segmenter.hpp"

#include "safe_locomotion/perception/perception_error.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>

#include <chrono>
#include <cmath>
#include <filesystem>

namespace safe_locomotion::perception {

MaterialSegmenter::MaterialSegmenter(const SegmenterConfig& config) : config_(config) {
  const std::string why = validate(config_);
  if (!why.empty()) throw PerceptionError("segmenter config: " + why);
  if (!std::filesystem::is_regular_file(config_.model_path)) {
    throw PerceptionError("segmentation model '" + config_.model_path + "' does not exist");
  }
  try {
    net_ = cv::dnn::readNetFromONNX(config_.model_path);
  } catch (const cv::Exception& e) {
    throw PerceptionError("segmentation model '" + config_.model_path + "' cannot be read: " + e.what());
  }
  if (net_.empty()) throw PerceptionError("segmentation model '" + config_.model_path + "' holds no network");
  net_.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net_.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  cv::setNumThreads(config_.threads);
  // Warm-up forward: allocates the layers once and tells the output shape.
  const cv::Mat probe(config_.input_height, config_.input_width, CV_8UC3, cv::Scalar(128, 128, 128));
  try {
    net_.setInput(cv::dnn::blobFromImage(probe, config_.scale, probe.size(),
                                         cv::Scalar(config_.mean[0], config_.mean[1], config_.mean[2]), false, false));
    scores_ = net_.forward();
  } catch (const cv::Exception& e) {
    throw PerceptionError("segmentation model '" + config_.model_path + "' fails on a " +
                          std::to_string(config_.input_width) + "x" + std::to_string(config_.input_height) +
                          " input: " + e.what());
  }
  if (scores_.dims != 4 || scores_.size[2] != config_.input_height || scores_.size[3] != config_.input_width) {
    throw PerceptionError("segmentation model '" + config_.model_path +
                          "': output is not a score map of the input size");
  }
  if (scores_.size[1] != static_cast<int>(config_.class_names.size())) {
    throw PerceptionError("segmentation model '" + config_.model_path + "' has " + std::to_string(scores_.size[1]) +
                          " output classes, the config names " + std::to_string(config_.class_names.size()));
  }
  if (config_.own_upsampling) takeOverLastUpsampling();
}

void MaterialSegmenter::takeOverLastUpsampling() {
  // The network's output layer (after Identity layers) must be a Deconvolution without bias whose
  // input, the layer before it, is the score map at 1/stride of the input size.
  const std::vector<std::string> names = net_.getLayerNames();  // names[id - 1]
  int id = static_cast<int>(names.size());
  while (id > 1 && net_.getLayer(id)->type == "Identity") --id;
  const cv::Ptr<cv::dnn::Layer> last = net_.getLayer(id);
  if (id < 2 || last->type != "Deconvolution" || last->blobs.size() != 1) return;
  try {
    head_name_ = names[static_cast<std::size_t>(id - 2)];
    const cv::Mat head = net_.forward(head_name_);  // the warm-up's input is still set
    if (head.dims != 4 || head.size[2] < 1) return;
    const int stride = config_.input_height / head.size[2];
    if (head.size[2] * stride != config_.input_height || head.size[3] * stride != config_.input_width) return;
    upsampling_ = std::make_unique<TransposedConvolution>(last->blobs[0], stride);
    cv::Mat ours;
    upsampling_->apply(head, ours);
    // Ours must be OpenCV's layer, or the network keeps its own.
    const double scale = std::max(1.0, cv::norm(scores_, cv::NORM_INF));
    if (ours.size != scores_.size || cv::norm(ours, scores_, cv::NORM_INF) > 1e-4 * scale) upsampling_.reset();
  } catch (const std::exception&) {  // not the expected layout: the network runs whole
    upsampling_.reset();
  }
}

int MaterialSegmenter::classIndex(const std::string& name) const {
  for (std::size_t i = 0; i < config_.class_names.size(); ++i) {
    if (config_.class_names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

void MaterialSegmenter::segment(const cv::Mat& image, bool bgr, Segmentation& out) {
  if (image.empty()) throw PerceptionError("segment: empty image");
  if (image.type() != CV_8UC3) throw PerceptionError("segment: need an 8-bit 3-channel image");
  const cv::Size input(config_.input_width, config_.input_height);
  // Mean in R, G, B: blobFromImage applies it after the optional channel swap.
  const cv::Scalar mean(config_.mean[0], config_.mean[1], config_.mean[2]);
  const auto start = std::chrono::steady_clock::now();
  cv::dnn::blobFromImage(image, blob_, config_.scale, input, mean, bgr, false);  // reuses blob_'s memory
  net_.setInput(blob_);
  if (upsampling_) {
    upsampling_->apply(net_.forward(head_name_), scores_);
  } else {
    scores_ = net_.forward();
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  // Argmax and the winner's softmax over the class planes, a plane at a time (vectorised by
  // OpenCV): 1.1 ms a frame, where a per-pixel loop of scalar exp() took 4.5 ms.
  const int classes = scores_.size[1];
  auto* s = reinterpret_cast<float*>(scores_.data);
  const auto plane = [&](int k) { return cv::Mat(input, CV_32FC1, s + static_cast<std::size_t>(k) * input.area()); };
  cv::Mat labels(input, CV_8UC1, cv::Scalar(0));
  plane(0).copyTo(top_);
  for (int k = 1; k < classes; ++k) {
    cv::compare(plane(k), top_, mask_, cv::CMP_GT);
    labels.setTo(k, mask_);
    cv::max(top_, plane(k), top_);
  }
  sum_.create(input, CV_32FC1);
  sum_.setTo(0.0f);
  for (int k = 0; k < classes; ++k) {
    cv::subtract(plane(k), top_, shifted_);  // <= 0: no overflow
    cv::exp(shifted_, shifted_);
    sum_ += shifted_;
  }
  cv::Mat confidence;
  cv::divide(1.0, sum_, confidence);
  if (image.size() != input) {
    cv::resize(labels, out.labels, image.size(), 0, 0, cv::INTER_NEAREST);
    cv::resize(confidence, out.confidence, image.size(), 0, 0, cv::INTER_NEAREST);
  } else {
    out.labels = labels;
    out.confidence = confidence;
  }
  out.inference_ms = ms;
}

}  // namespace safe_locomotion::perception
