#include "fit_command.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "capi_call.h"
#include "csv_table.h"
#include "fit_json.h"

namespace pb::cli {
namespace {

struct FitOptions {
  std::string file, x, y, weights;
  std::vector<std::string> families{"all"};
  bool json = false;
};


// "all", "M4", "4" (repeatable) -> model mask.
int32_t mask_of(const std::vector<std::string>& families) {
  int32_t mask = 0;
  for (const std::string& f : families) {
    if (f == "all") return PB_MODEL_MASK_ALL;
    const std::string digits = (!f.empty() && (f[0] == 'M' || f[0] == 'm')) ? f.substr(1) : f;
    if (digits.size() != 1 || digits[0] < '1' || digits[0] > '6')
      throw std::invalid_argument("--family: '" + f + "' is not a model; use M1..M6 or all");
    mask |= 1 << (digits[0] - '1');
  }
  return mask;
}

void run(const FitOptions& o) {
  const CsvTable table = read_csv(o.file);
  const std::vector<double> x = table.column(o.x), y = table.column(o.y);
  const std::vector<double> w = o.weights.empty() ? std::vector<double>{} : table.column(o.weights);
  pb_fit* raw = nullptr;
  check(pb_fit_models(static_cast<int64_t>(x.size()), x.data(), y.data(), w.empty() ? nullptr : w.data(),
                      mask_of(o.families), &raw));
  FitPtr fit(raw);
  int32_t best = 0;
  const bool has_best = pb_fit_best(fit.get(), &best) == PB_OK;

  const nlohmann::json models = fit_models_json(fit.get());
  if (o.json) {
    nlohmann::json out = {{"file", o.file}, {"x", o.x}, {"y", o.y}, {"n", x.size()}, {"models", models}};
    out["best"] = has_best ? nlohmann::json("M" + std::to_string(best)) : nlohmann::json();
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::printf("porebed fit: %s, y = %s against x = %s, %zu points\n", o.file.c_str(), o.y.c_str(),
              o.x.c_str(), x.size());
  std::printf("%-3s %-28s %14s %10s %8s %7s  %-10s parameters (+- standard error)\n", "", "model",
              "RSS", "AIC", "dAIC", "weight", "residuals");
  for (const auto& r : models) {
    const std::string name = r["model"];
    std::printf("%-3s %-28s ", (has_best && name == "M" + std::to_string(best)) ? "*" : "",
                r["formula"].get<std::string>().c_str());
    if (!r.contains("aic")) {
      std::printf("%s: %s\n", r["status"].get<std::string>().c_str(), r["note"].get<std::string>().c_str());
      continue;
    }
    std::printf("%14.6e %10.3f %8.3f %7.4f  %-10s", r["rss"].get<double>(), r["aic"].get<double>(),
                r["delta_aic"].get<double>(), r["weight"].get<double>(), r["whiteness"].get<std::string>().c_str());
    for (std::size_t j = 0; j < r["params"].size(); ++j) {
      const auto& p = r["params"][j];
      const auto& e = r["stderr"][j];
      std::printf(" p%zu=%.6g", j + 1, p.is_null() ? NAN : p.get<double>());
      if (!e.is_null()) std::printf("(+-%.2g)", e.get<double>());
    }
    std::printf("\n");
  }
  if (has_best) std::printf("selected by AIC: M%d (* above)\n", best);
}

}  // namespace

void add_fit_command(CLI::App& app) {
  auto o = std::make_shared<FitOptions>();
  CLI::App* cmd = app.add_subcommand("fit", "Fit the six approximation functions of Table 2 to a CSV column pair");
  cmd->add_option("file", o->file, "CSV file with a header line")->required();
  cmd->add_option("--x", o->x, "column of x (e.g. sigma; the parameters refer to its unit)")->required();
  cmd->add_option("--y", o->y, "column of y")->required();
  cmd->add_option("--weights", o->weights, "column of weights > 0 (e.g. 1/variance)");
  cmd->add_option("--family", o->families, "models to fit: M1..M6 (repeatable) or all")->capture_default_str();
  cmd->add_flag("--json", o->json, "print a JSON object instead of a table");
  cmd->callback([o] { run(*o); });
}

}  // namespace pb::cli
