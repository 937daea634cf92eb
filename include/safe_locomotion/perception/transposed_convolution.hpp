// The FCN-8s's last layer, a transposed convolution of kernel 2 x stride (16/8/4), computed row by
// row with contiguous inner loops instead of OpenCV DNN's gemm + col2im: each output pixel takes 2 x
// 2 input taps per input channel. ROS-free.
#pragma once

#include <opencv2/core.hpp>

#include <vector>

namespace safe_locomotion::perception {

class TransposedConvolution {
 public:
  /// `weights`: 4-D CV_32F, input channels x output channels x k x k, k = 2 * stride; padding
  /// stride / 2 on each side, no bias (FCN-8s's upscore8: 16/8/4). Throws PerceptionError otherwise.
  TransposedConvolution(const cv::Mat& weights, int stride);

  /// `input`: 1 x Ci x h x w (CV_32F, contiguous); `output` becomes 1 x Co x (h * stride) x
  /// (w * stride). Throws PerceptionError on another input shape.
  void apply(const cv::Mat& input, cv::Mat& output);

  int inputChannels() const { return ci_; }
  int outputChannels() const { return co_; }
  int stride() const { return stride_; }

 private:
  int ci_, co_, stride_;
  std::vector<float> w_;     ///< [ci][co][ky][kx]
  std::vector<float> row_;   ///< one output row per phase: [phase][co][w + 1]
  std::vector<float> pad_;   ///< one input row with a zero on each side
};

}  // namespace safe_locomotion::perception
