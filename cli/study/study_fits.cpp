#include "study_fits.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "fit_json.h"
#include "study/report_closure_check.h"
#include "study_bed.h"

namespace pb::cli {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A quantity of the study, read from a bed's record.
struct Quantity {
  std::string name, source;
  std::function<double(const nlohmann::json& record)> read;
  bool sensitivity = true;  // tabulated in sensitivity.csv
};

double lc_of_volume(double v) { return std::cbrt(v / 2); }  // the box is l_c x l_c x 2 l_c (Eq. 8)

const std::vector<Quantity>& quantities() {
  static const std::vector<Quantity> list = {
      {"porosity", "indirect", [](const nlohmann::json& r) { return record_value(r, "indirect", "porosity_box"); }},
      {"porosity_bbox", "indirect", [](const nlohmann::json& r) { return record_value(r, "indirect", "porosity_bbox"); }},
      {"Vs", "indirect", [](const nlohmann::json& r) { return record_value(r, "indirect", "Vs"); }},
      {"Vp", "indirect",
       [](const nlohmann::json& r) { return record_value(r, "indirect", "V_bbox") - record_value(r, "indirect", "Vs"); }},
      {"V", "indirect", [](const nlohmann::json& r) { return record_value(r, "indirect", "V_bbox"); }},
      {"lc", "indirect", [](const nlohmann::json& r) { return lc_of_volume(record_value(r, "indirect", "V_bbox")); }},
      {"Sp", "indirect", [](const nlohmann::json& r) { return record_value(r, "indirect", "Sp"); }},
      {"S0_kozeny", "indirect", [](const nlohmann::json& r) { return record_value(r, "indirect", "S0_kozeny"); }},
      {"S0_carman", "indirect", [](const nlohmann::json& r) { return record_value(r, "indirect", "S0_carman"); }},
      {"d32", "indirect", [](const nlohmann::json& r) { return record_value(r, "indirect", "d32"); }},
      {"direct_Vs", "direct", [](const nlohmann::json& r) { return record_value(r, "direct", "Vs"); }},
      {"direct_Vp", "direct", [](const nlohmann::json& r) { return record_value(r, "direct", "Vp"); }},
      {"direct_V", "direct", [](const nlohmann::json& r) { return record_value(r, "direct", "V"); }},
      {"direct_lc", "direct", [](const nlohmann::json& r) { return record_value(r, "direct", "lc"); }},
      {"direct_Sp", "direct", [](const nlohmann::json& r) { return record_value(r, "direct", "Sp"); }},
      {"direct_S0_kozeny", "direct", [](const nlohmann::json& r) { return record_value(r, "direct", "S0_kozeny"); }},
      {"direct_S0_carman", "direct", [](const nlohmann::json& r) { return record_value(r, "direct", "S0_carman"); }},
      {"tau", "ptm", [](const nlohmann::json& r) { return record_value(r, "ptm", "tau_mean"); }},
      {"tau_core", "ptm", [](const nlohmann::json& r) { return record_value(r, "ptm", "tau_core_mean"); }},
  };
  // The closure check (pore network): permeabilities, shortest-path tau, ratios, implied constants.
  static const std::vector<Quantity> all = [] {
    std::vector<Quantity> q = list;
    const std::vector<std::string>& columns = closure_check::columns();
    for (const closure_check::Quantity& c : closure_check::quantities()) {
      const auto at = static_cast<std::size_t>(std::find(columns.begin(), columns.end(), c.column) - columns.begin());
      q.push_back({c.column, "pore", [at](const nlohmann::json& r) { return closure_check::values(r).at(at); },
                   c.sensitivity});
    }
    return q;
  }();
  return all;
}

}  // namespace

double record_value(const nlohmann::json& record, const char* group, const std::string& key) {
  if (!record.contains(group) || !record[group].contains(key) || record[group][key].is_null()) return kNaN;
  return record[group][key].get<double>();
}

const pb_fit* SetFits::find(const std::string& quantity) const {
  for (const auto& [name, fit] : fitted)
    if (name == quantity) return fit.get();
  return nullptr;
}

std::vector<nlohmann::json> read_study_records(const std::vector<BedSpec>& beds, const std::string& out) {
  std::vector<nlohmann::json> records;
  for (const BedSpec& b : beds) records.push_back(read_bed_record(out + "/beds/" + b.id));
  return records;
}

std::vector<SetFits> fit_study_sets(const StudyConfig& c, const std::vector<nlohmann::json>& records) {
  std::vector<SetFits> sets;
  for (double k : c.expansion_factors) {
    SetFits s;
    s.set = set_name(k);
    s.k = k;
    s.json = {{"k", k}, {"quantities", nlohmann::json::object()}};
    for (const nlohmann::json& r : records)
      if (r["set"] == s.set && r["status"] == "PB_OK") ++s.packed_beds;
    for (const Quantity& q : quantities()) {
      std::vector<double> x, y;
      for (const nlohmann::json& r : records)
        if (r["set"] == s.set && r["status"] == "PB_OK") {
          const double v = q.read(r);
          if (std::isfinite(v)) x.push_back(r["sigma"].get<double>() * 1e3), y.push_back(v);
        }
      nlohmann::json entry = {{"source", q.source}, {"x", x}, {"y", y}};
      pb_fit* raw = nullptr;
      if (!x.empty() &&
          pb_fit_models(static_cast<int64_t>(x.size()), x.data(), y.data(), nullptr, PB_MODEL_MASK_ALL, &raw) == PB_OK) {
        FitPtr fit(raw);
        entry["models"] = fit_models_json(fit.get());
        entry["best"] = fit_best_json(fit.get());
        s.fitted.emplace_back(q.name, std::move(fit));
        if (q.sensitivity) s.tabulated.push_back(q.name);
      } else {
        entry["models"] = nlohmann::json::array();
        entry["best"] = nullptr;
        entry["note"] = !x.empty()            ? pb_last_error()
                        : q.source == "pore" ? "no bed with a pore-network permeability"
                                             : "no packed bed";
      }
      s.json["quantities"][q.name] = entry;
    }
    sets.push_back(std::move(s));
  }
  return sets;
}

}  // namespace pb::cli
