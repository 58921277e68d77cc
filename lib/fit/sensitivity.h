// The normalised sensitivity indicator of the paper's Eqs. 21-24:
//   |I| = ((y(x) - y_b)/y_b) / ((x - x_b)/x_b),
// the relative change of an output per relative change of sigma from the base sigma_b (the paper
// uses sigma_b = sigma_e = 0.05 mm). docs/method.md#paper-typos lists the slips of the paper's Table 5.
#pragma once

#include <vector>

namespace pb::fit {

std::vector<double> sensitivity_indicator(double x_base, double y_base, const std::vector<double>& x,
                                          const std::vector<double>& y);

}  // namespace pb::fit
