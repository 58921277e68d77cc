#include "study/report_tau_verdict.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "study/svg_plot.h"

namespace pb::cli::tau_verdict {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Changes of tau, to four decimals (tau is about 1.2; the scatter of a bed about 1e-3).
std::string signed_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%+.4f", v);
  return text;
}

std::string fixed_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4f", v);
  return text;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

std::string sentence(const std::string& name, const Trend& t) {
  if (t.beds == 0) return name + ": no bed has a value";
  std::string s = name + " changes by " + signed_number(t.change());
  if (std::isfinite(t.slope_se)) s += " \u00b1 " + fixed_number(t.change_2se());
  return s + ": it " + t.word();
}

}  // namespace

std::string Trend::word() const {
  if (!std::isfinite(slope_se)) return "cannot be judged (fewer than three beds or a single \u03c3)";
  if (std::fabs(slope) <= 2 * slope_se) return "shows no trend beyond the bed-to-bed scatter";
  return slope > 0 ? "rises" : "falls";
}

Trend trend(const std::vector<double>& sigma_mm, const std::vector<double>& tau) {
  Trend t;
  double sx = 0, sy = 0;
  std::vector<double> x, y;
  for (std::size_t i = 0; i < sigma_mm.size() && i < tau.size(); ++i)
    if (std::isfinite(sigma_mm[i]) && std::isfinite(tau[i])) {
      x.push_back(sigma_mm[i]);
      y.push_back(tau[i]);
      sx += sigma_mm[i];
      sy += tau[i];
    }
  t.beds = static_cast<int>(x.size());
  t.slope = t.slope_se = kNaN;
  if (x.empty()) return t;
  t.sigma_min = t.sigma_max = x[0];
  for (double v : x) t.sigma_min = std::min(t.sigma_min, v), t.sigma_max = std::max(t.sigma_max, v);
  const double n = static_cast<double>(x.size()), mx = sx / n, my = sy / n;
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sxx += (x[i] - mx) * (x[i] - mx), sxy += (x[i] - mx) * (y[i] - my);
  if (!(sxx > 0)) return t;
  t.slope = sxy / sxx;
  if (x.size() < 3) return t;
  double ssr = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double r = y[i] - (my + t.slope * (x[i] - mx));
    ssr += r * r;
  }
  t.slope_se = std::sqrt(ssr / (n - 2) / sxx);
  return t;
}

std::string paragraph(const Input& in) {
  const Trend mean = trend(in.sigma_mm, in.tau_mean), core = trend(in.sigma_mm, in.tau_core);
  const std::string rule = svg::escape(in.ptm_variant.empty() ? std::string("S0") : in.ptm_variant);
  std::string p =
      "<p id=\"tau-verdict\"><b>Tortuosity, plainly.</b> porebed reports two measures of the same PTM paths side by "
      "side: the whole-bed mean \u03c4\u0304 of rule set " +
      rule +
      " (the paper's measure, Fig. 17, and the \u03c4 of the one closure that takes a tortuosity, "
      "kozeny_carman_paper) and \u03c4<sub>core</sub>, the same paths measured away from the bottom and top wall "
      "layers. The paper's rise of \u03c4 with \u03c3";
  const double paper_rise =
      in.paper_tau && mean.beds > 0 ? in.paper_tau(mean.sigma_max) - in.paper_tau(mean.sigma_min) : kNaN;
  if (std::isfinite(paper_rise))
    p += " (Eq. 20: " + signed_number(paper_rise) + " from \u03c3 = " + number(mean.sigma_min) + " to " +
         number(mean.sigma_max) + " mm)";
  p += " is not an acceptance criterion of porebed: S0's whole-bed \u03c4\u0304 shows no such rise on porebed's beds "
       "nor on YADE's beds of the same recipe (docs/method.md, the tortuosity decision). Over this run's " +
       std::to_string(mean.beds) + " beds of set " + svg::escape(in.set) + ", between \u03c3 = " +
       number(mean.sigma_min) + " and " + number(mean.sigma_max) + " mm (straight-line fit, \u00b1 two standard "
       "errors): " +
       sentence("\u03c4\u0304", mean) + "; " + sentence("\u03c4<sub>core</sub>", core) +
       ". Neither measure is chosen because of its trend.</p>";
  return p;
}

}  // namespace pb::cli::tau_verdict
