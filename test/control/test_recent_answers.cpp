// RecentAnswers and KeyWriter: equal keys written through different paths hit, a key in part is
// refused, the oldest answer goes first.
#include "safe_locomotion/control/recent_answers.hpp"

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <cstring>

namespace sc = safe_locomotion::control;

namespace {

using Joints = Eigen::Matrix<double, 6, 1>;  // 16-byte aligned, as the legs' joints are

// Writes the key from a copy made on a stack whose bytes were all set to `garbage` first: a key with
// padding would take those bytes with it.
sc::RecentAnswers<13, double, 2>::Key keyOnDirtyStack(std::uint64_t model, const Joints& a, const Joints& b,
                                                      unsigned char garbage) {
  alignas(16) unsigned char scratch[512];
  std::memset(scratch, garbage, sizeof scratch);
  auto* writer = new (scratch) sc::KeyWriter<13>();
  writer->addBits(model).addVector(a).addVector(b);
  return writer->key();
}

}  // namespace

TEST(RecentAnswers, EqualKeysFromDifferentStacksHit) {
  sc::RecentAnswers<13, double, 2> answers;
  const Joints a = Joints::LinSpaced(0.1, 0.6), b = -a;
  int computed = 0;
  const auto compute = [&] { return static_cast<double>(++computed); };
  EXPECT_EQ(answers.get(keyOnDirtyStack(7, a, b, 0x00), compute), 1.0);
  EXPECT_EQ(answers.get(keyOnDirtyStack(7, a, b, 0xff), compute), 1.0);
  EXPECT_EQ(answers.get(keyOnDirtyStack(7, a, b, 0x5a), compute), 1.0);
  EXPECT_EQ(computed, 1);
  EXPECT_EQ(answers.get(keyOnDirtyStack(8, a, b, 0x00), compute), 2.0);  // another model
  EXPECT_EQ(computed, 2);
}

TEST(RecentAnswers, KeysCompareBitForBit) {
  sc::RecentAnswers<1, int, 2> answers;
  int computed = 0;
  const auto compute = [&] { return ++computed; };
  answers.get({0.0}, compute);
  EXPECT_EQ(answers.get({-0.0}, compute), 2);  // another bit pattern: computed again
  EXPECT_EQ(answers.get({0.0}, compute), 1);
}

TEST(RecentAnswers, TheOldestAnswerGoesFirst) {
  sc::RecentAnswers<1, int, 2> answers;
  int computed = 0;
  const auto compute = [&] { return ++computed; };
  answers.get({1.0}, compute);  // 1
  answers.get({2.0}, compute);  // 2
  answers.get({3.0}, compute);  // 3, in place of 1.0's
  EXPECT_EQ(answers.get({2.0}, compute), 2);
  EXPECT_EQ(answers.get({3.0}, compute), 3);
  EXPECT_EQ(answers.get({1.0}, compute), 4);
}

TEST(KeyWriter, RefusesAKeyInPartAndPastItsLength) {
  sc::KeyWriter<3> writer;
  writer.add(1.0).add(2.0);
  EXPECT_THROW(writer.key(), std::logic_error);
  writer.add(3.0);
  EXPECT_EQ(writer.key()[2], 3.0);
  EXPECT_THROW(writer.add(4.0), std::out_of_range);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
