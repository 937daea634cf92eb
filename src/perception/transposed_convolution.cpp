#include "safe_locomotion/perception/transposed_convolution.hpp"

#include "safe_locomotion/perception/perception_error.hpp"

#include <algorithm>

namespace safe_locomotion::perception {

TransposedConvolution::TransposedConvolution(const cv::Mat& weights, int stride) : stride_(stride) {
  if (weights.dims != 4 || weights.type() != CV_32F || stride < 2 || stride % 2 != 0 ||
      weights.size[2] != 2 * stride || weights.size[3] != 2 * stride || !weights.isContinuous()) {
    throw PerceptionError("transposed convolution: need CV_32F weights Ci x Co x 2s x 2s and an even stride s >= 2");
  }
  ci_ = weights.size[0];
  co_ = weights.size[1];
  const auto* w = reinterpret_cast<const float*>(weights.data);
  w_.assign(w, w + weights.total());
}

void TransposedConvolution::apply(const cv::Mat& input, cv::Mat& output) {
  if (input.dims != 4 || input.type() != CV_32F || input.size[0] != 1 || input.size[1] != ci_ || !input.isContinuous()) {
    throw PerceptionError("transposed convolution: the input is not 1 x " + std::to_string(ci_) + " x h x w CV_32F");
  }
  const int h = input.size[2], w = input.size[3], s = stride_, k = 2 * s, pad = s / 2;
  const int ho = h * s, wo = w * s, n = w + 1;  // n: output columns per phase (j = 0..w)
  output.create(std::vector<int>{1, co_, ho, wo}, CV_32F);
  const auto* in = reinterpret_cast<const float*>(input.data);
  auto* out = reinterpret_cast<float*>(output.data);
  row_.resize(static_cast<std::size_t>(s) * co_ * n);
  pad_.assign(static_cast<std::size_t>(w) + 2, 0.0f);
  for (int y = 0; y < ho; ++y) {
    std::fill(row_.begin(), row_.end(), 0.0f);
    // Output row y = s * iy - pad + ky: the input rows iy0 (ky0 < s) and iy0 - 1 (ky0 + s).
    const int ky0 = (y + pad) % s, iy0 = (y + pad) / s;
    for (const auto& [iy, ky] : {std::pair<int, int>{iy0, ky0}, std::pair<int, int>{iy0 - 1, ky0 + s}}) {
      if (iy < 0 || iy >= h) continue;
      for (int c = 0; c < ci_; ++c) {
        std::copy_n(in + (static_cast<std::size_t>(c) * h + iy) * w, w, pad_.begin() + 1);
        const float* a = pad_.data() + 1;  // a[j]: input column j, a[-1] = a[w] = 0
        for (int o = 0; o < co_; ++o) {
          const float* kernel = w_.data() + ((static_cast<std::size_t>(c) * co_ + o) * k + ky) * k;
          for (int phase = 0; phase < s; ++phase) {
            // Output column x = s * j - pad + phase takes input j (kx = phase) and j - 1 (kx = phase + s).
            const float near = kernel[phase], far = kernel[phase + s];
            float* r = row_.data() + (static_cast<std::size_t>(phase) * co_ + o) * n;
            for (int j = 0; j < n; ++j) r[j] += near * a[j] + far * a[j - 1];
          }
        }
      }
    }
    for (int o = 0; o < co_; ++o) {
      float* dst = out + (static_cast<std::size_t>(o) * ho + y) * wo;
      for (int phase = 0; phase < s; ++phase) {
        const float* r = row_.data() + (static_cast<std::size_t>(phase) * co_ + o) * n;
        for (int j = 0; j < n; ++j) {
          const int x = s * j - pad + phase;
          if (x >= 0 && x < wo) dst[x] = r[j];
        }
      }
    }
  }
}

}  // namespace safe_locomotion::perception
