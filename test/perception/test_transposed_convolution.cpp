// TransposedConvolution against the definition of a transposed convolution (every input pixel
// spreads its kernel over the output), on random weights and inputs; bad shapes are refused.
#include "safe_locomotion/perception/perception_error.hpp"
#include "safe_locomotion/perception/transposed_convolution.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace safe_locomotion::perception {
namespace {

TEST(TransposedConvolution, EqualsTheDefinition) {
  for (const int stride : {2, 8}) {
    const int ci = 3, co = 4, h = 5, w = 6, k = 2 * stride, pad = stride / 2;
    cv::Mat weights(std::vector<int>{ci, co, k, k}, CV_32F), input(std::vector<int>{1, ci, h, w}, CV_32F);
    cv::randu(weights, -1.0, 1.0);
    cv::randu(input, -2.0, 2.0);
    const int ho = h * stride, wo = w * stride;
    std::vector<double> expected(static_cast<std::size_t>(co) * ho * wo, 0.0);
    for (int c = 0; c < ci; ++c) {
      for (int iy = 0; iy < h; ++iy) {
        for (int ix = 0; ix < w; ++ix) {
          const float v = input.ptr<float>()[(c * h + iy) * w + ix];
          for (int o = 0; o < co; ++o) {
            for (int ky = 0; ky < k; ++ky) {
              for (int kx = 0; kx < k; ++kx) {
                const int y = iy * stride - pad + ky, x = ix * stride - pad + kx;
                if (y < 0 || y >= ho || x < 0 || x >= wo) continue;
                expected[(static_cast<std::size_t>(o) * ho + y) * wo + x] +=
                    v * weights.ptr<float>()[((c * co + o) * k + ky) * k + kx];
              }
            }
          }
        }
      }
    }
    TransposedConvolution up(weights, stride);
    cv::Mat out;
    up.apply(input, out);
    ASSERT_EQ(out.dims, 4);
    ASSERT_EQ(out.size[1], co);
    ASSERT_EQ(out.size[2], ho);
    ASSERT_EQ(out.size[3], wo);
    double worst = 0.0;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      worst = std::max(worst, std::abs(out.ptr<float>()[i] - expected[i]));
    }
    EXPECT_LT(worst, 1e-4) << "stride " << stride;
  }
}

TEST(TransposedConvolution, BadShapesAreRefused) {
  cv::Mat odd_kernel(std::vector<int>{2, 2, 5, 5}, CV_32F, cv::Scalar(0));
  EXPECT_THROW(TransposedConvolution(odd_kernel, 2), PerceptionError);
  cv::Mat weights(std::vector<int>{2, 3, 4, 4}, CV_32F, cv::Scalar(0));
  EXPECT_THROW(TransposedConvolution(weights, 3), PerceptionError);
  TransposedConvolution up(weights, 2);
  cv::Mat out, wrong_channels(std::vector<int>{1, 3, 4, 4}, CV_32F, cv::Scalar(0));
  EXPECT_THROW(up.apply(wrong_channels, out), PerceptionError);
  EXPECT_THROW(up.apply(cv::Mat(4, 4, CV_32F), out), PerceptionError);
}

}  // namespace
}  // namespace safe_locomotion::perception

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
