// Fuzz target: the study-file parser (cli/study/study_config.cpp). The input bytes are a study
// file. The parser may refuse it only with std::invalid_argument (what `porebed study` reports as
// "porebed: study: ..."); any other exception escapes and is a finding. A description it accepts
// must hold the documented ranges, expand into a bounded list of distinct beds, and survive the
// trip through study.json (to_json, then study_from_json, as the runner and the report do).
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "fuzz_common.h"
#include "study/study_config.h"

using pb_fuzz::finding;
namespace cli = pb::cli;

namespace {

constexpr std::size_t kMaxBeds = 100000;  // what study_config.cpp promises to refuse above

const std::string& temp_file() {
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir && *dir ? dir : "/tmp") + "/porebed-fuzz-study-" + std::to_string(::getpid()) + ".json";
  }();
  return path;
}

struct RemoveAtExit {
  ~RemoveAtExit() { std::remove(temp_file().c_str()); }
} remove_at_exit;

// The CLI prints the message as "porebed: <message>": it must say something.
void require_message(const std::invalid_argument& e, const char* where) {
  if (std::string(e.what()).size() < 8) finding("%s: refused with the message '%s'", where, e.what());
}

void check_ranges(const cli::StudyConfig& c) {
  auto real = [](double v, bool ok, const char* key) {
    if (!(std::isfinite(v) && ok)) finding("study_from_json accepted %s = %.17g", key, v);
  };
  if (c.name.empty()) finding("study_from_json accepted an empty name");
  real(c.d_mean, c.d_mean > 0, "d_mean");
  if (c.sigmas.empty()) finding("study_from_json accepted no sigmas");
  for (double s : c.sigmas) real(s, s >= 0 && s < c.d_mean / 4, "a sigma");
  if (c.n_fractions < 1 || c.n_fractions > 100000) finding("n_fractions = %d", c.n_fractions);
  if (c.n_particles < 4 || c.n_particles > 100000000) finding("n_particles = %lld", c.n_particles);
  real(c.porosity, c.porosity > 0 && c.porosity < 0.9, "porosity");
  for (double k : c.expansion_factors) real(k, k > 0 && k < 0.1, "an expansion factor");
  for (long long s : c.seeds)
    if (s < 0) finding("seed = %lld", s);
  for (const auto& [key, value] : c.rem) real(value, true, ("rem." + key).c_str());
  for (const auto& [key, value] : c.ptm) real(value, true, ("ptm." + key).c_str());
  if (c.ptm_nx < 1 || c.ptm_nx > 100000 || c.ptm_ny < 1 || c.ptm_ny > 100000) finding("ptm_grid = [%d, %d]", c.ptm_nx, c.ptm_ny);
  if (c.samples < 1000 || c.samples > 1000000000) finding("samples = %lld", c.samples);
  real(c.sigma_base, c.sigma_base > 0, "sigma_base");
  for (double s : c.sensitivity_sigmas) real(s, s >= 0 && s != c.sigma_base, "a sensitivity sigma");
  real(c.mu, c.mu > 0, "closure.mu");
  real(c.rho, c.rho > 0, "closure.rho");
  real(c.velocity, c.velocity > 0, "closure.velocity");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const cli::StudyConfig quick = cli::preset("quick");

  // 1. The bytes as JSON (no-throw parse), then the description on top of "quick".
  const nlohmann::json j = nlohmann::json::parse(data, data + size, nullptr, /*allow_exceptions=*/false);
  bool accepted = false;
  cli::StudyConfig c;
  if (!j.is_discarded()) {
    try {
      c = cli::study_from_json(j, quick);
      accepted = true;
    } catch (const std::invalid_argument& e) {
      require_message(e, "study_from_json");
    }
  }

  // 2. The same bytes as a file through load_study(), the `porebed study FILE` path: the same
  // verdict (a file that is not one JSON value is refused).
  {
    std::FILE* f = std::fopen(temp_file().c_str(), "wb");
    if (f == nullptr) finding("cannot create %s", temp_file().c_str());
    if (size > 0) std::fwrite(data, 1, size, f);
    std::fclose(f);
    bool loaded = false;
    cli::StudyConfig from_file;
    try {
      from_file = cli::load_study(temp_file());
      loaded = true;
    } catch (const std::invalid_argument& e) {
      require_message(e, "load_study");
    }
    if (loaded != accepted)
      finding("load_study %s the file, but parsing the same bytes and study_from_json %s them", loaded ? "accepted" : "refused",
              accepted ? "accepted" : "refused");
    if (loaded && from_file.to_json().dump() != c.to_json().dump()) finding("load_study and study_from_json read different studies");
  }
  if (!accepted) return 0;

  check_ranges(c);
  // A length is all of its text: "1\u0000mm" is not 1 m.
  for (const char* key : {"d_mean", "sigma_base", "sigmas", "sensitivity_sigmas"}) {
    if (!j.contains(key)) continue;
    const nlohmann::json& v = j[key];
    for (const auto& e : v.is_array() ? v : nlohmann::json::array({v}))
      if (e.is_string() && e.get<std::string>().find('\0') != std::string::npos)
        finding("study_from_json accepted the length %s with a NUL byte in it", key);
  }

  // 3. The beds: a bounded number (refused with std::invalid_argument, not allocated), distinct.
  std::vector<cli::BedSpec> beds;
  try {
    beds = cli::study_beds(c);
  } catch (const std::invalid_argument& e) {
    require_message(e, "study_beds");
    return 0;
  }
  if (beds.empty() || beds.size() > kMaxBeds) finding("study_beds gave %zu beds", beds.size());
  if (beds.size() != c.expansion_factors.size() * c.sigmas.size() * c.seeds.size())
    finding("study_beds gave %zu beds for %zu x %zu x %zu", beds.size(), c.expansion_factors.size(), c.sigmas.size(), c.seeds.size());

  // 4. study.json: what the runner writes, the report reads back with the same parser.
  const nlohmann::json written = c.to_json();
  const std::string text = written.dump(1);
  cli::StudyConfig back;
  try {
    back = cli::study_from_json(nlohmann::json::parse(text), quick);
  } catch (const std::exception& e) {
    finding("study.json of an accepted study does not read back: %s\n%s", e.what(), text.c_str());
  }
  if (back.to_json().dump() != written.dump()) finding("study.json does not read back as the same study:\n%s\n%s", text.c_str(), back.to_json().dump(1).c_str());
  return 0;
}
