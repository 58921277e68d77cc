// Counts from bin probabilities (docs/method.md#psd).
#include <gtest/gtest.h>

#include <numeric>

#include "psd/count_rounding.h"
#include "util/error.h"

namespace {

const std::vector<double> kP = {0.104, 0.296, 0.2, 0.3999, 0.0001};  // sums to 1

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

TEST(CountRounding, FloorTruncatesEveryBin) {
  const auto c = pb::counts_from_probabilities(kP, 1000, pb::CountRounding::Floor);
  EXPECT_EQ(c, (std::vector<double>{104, 296, 200, 399, 0}));
  EXPECT_EQ(sum(c), 999);
}

TEST(CountRounding, LargestRemainderGivesExactlyN) {
  const auto c = pb::counts_from_probabilities(kP, 1000, pb::CountRounding::LargestRemainder);
  EXPECT_EQ(c, (std::vector<double>{104, 296, 200, 400, 0}));
  EXPECT_EQ(sum(c), 1000);
}

TEST(CountRounding, LargestRemainderRenormalisesATruncatedWindow) {
  // Probabilities summing to 0.5 still share all N particles.
  const auto c = pb::counts_from_probabilities({0.25, 0.25}, 7, pb::CountRounding::LargestRemainder);
  EXPECT_EQ(sum(c), 7);
  EXPECT_EQ(c[0], 4);  // tie at .5 goes to the lower index
}

TEST(CountRounding, RealKeepsExpectedCounts) {
  const auto c = pb::counts_from_probabilities(kP, 1000, pb::CountRounding::Real);
  EXPECT_DOUBLE_EQ(c[3], 399.9);
  EXPECT_DOUBLE_EQ(c[4], 0.1);
}

TEST(CountRounding, RejectsUnknownCode) {
  EXPECT_EQ(pb::count_rounding_from_int(0), pb::CountRounding::Floor);
  EXPECT_EQ(pb::count_rounding_from_int(2), pb::CountRounding::Real);
  EXPECT_THROW(pb::count_rounding_from_int(3), pb::Error);
  EXPECT_THROW(pb::count_rounding_from_int(-1), pb::Error);
}

}  // namespace
