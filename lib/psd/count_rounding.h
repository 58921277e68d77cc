// Turning bin probabilities into particle counts (docs/method.md#psd).
#pragma once

#include <cstdint>
#include <vector>

namespace pb {

enum class CountRounding {
  Floor,             // n_i = floor(N p_i): the paper's reading; the total may fall below N
  LargestRemainder,  // floor, then +1 to the largest remainders until the total is N exactly
  Real,              // n_i = N p_i, unrounded expected counts
};

// Throws OutOfRange for a value that is not a CountRounding (the C API passes an int).
CountRounding count_rounding_from_int(std::int32_t value);

// Counts for bin probabilities `p` (>= 0, summing to <= 1) and N requested particles.
std::vector<double> counts_from_probabilities(const std::vector<double>& p, std::int64_t n,
                                              CountRounding rounding);

}  // namespace pb
