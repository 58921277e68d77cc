#include "ptm/ptm_options.h"

#include "util/option_table.h"

namespace pb::ptm {
namespace {

const OptionTable<PtmOptions>& table() {
  using O = PtmOptions;
  static const OptionTable<O> options(
      "PTM option",
      {
          {"axis", option_field(&O::axis, 0, 2, "0 (x), 1 (y) or 2 (z)")},
          {"margin", option_field(&O::margin, 0, 1e9, "a length >= 0 m")},
          {"vertical_start", option_field(&O::vertical_start, 0, 1, "0 or 1")},
          {"particle_choice", OptionField<O>{0, 1, false, false, true,
                                             [](O& o, double v) { o.particle_choice = static_cast<ParticleChoice>(v); },
                                             [](const O& o) { return static_cast<double>(o.particle_choice); },
                                             "0 (centre distance) or 1 (surface distance)"}},
          {"ideal_location", OptionField<O>{0, 1, false, false, true,
                                            [](O& o, double v) { o.ideal_location = static_cast<IdealLocation>(v); },
                                            [](const O& o) { return static_cast<double>(o.ideal_location); },
                                            "0 (regular tetrahedron apex) or 1 (touching sphere of mean size)"}},
          {"end_rule", OptionField<O>{0, 1, false, false, true,
                                      [](O& o, double v) { o.end_rule = static_cast<EndRule>(v); },
                                      [](const O& o) { return static_cast<double>(o.end_rule); },
                                      "0 (no candidate left) or 1 (ideal location above the top plane)"}},
          {"end_reach", option_field(&O::end_reach, 0, 10, "in [0, 10] mean radii")},
          {"core_fraction", option_field(&O::core_fraction, 0, 0.5, "in [0, 0.5)", false, true)},
          {"close_distance", option_field(&O::close_distance, 0, 1e3, "in [0, 1000] largest diameters")},
          {"step_guard", option_field(&O::step_guard, 0, 1e3, "in (0, 1000] largest diameters", true)},
          {"degenerate_tolerance", option_field(&O::degenerate_tolerance, 0, 1, "in [0, 1)", false, true)},
          {"start_candidates", option_field(&O::start_candidates, 3, 1000, "3..1000")},
          {"polylines", option_field(&O::polylines, 0, 1, "0 or 1")},
          {"threads", option_field(&O::threads, 0, 1024, "0..1024 (0 = OpenMP default)")},
      });
  return options;
}

struct Variant {
  const char* name;
  bool vertical_start;
  ParticleChoice choice;
  IdealLocation ideal;
};

constexpr Variant kVariants[] = {
    {"S0", true, ParticleChoice::CentreDistance, IdealLocation::TetrahedronApex},
    {"S2", false, ParticleChoice::CentreDistance, IdealLocation::TetrahedronApex},
    {"S4", true, ParticleChoice::SurfaceDistance, IdealLocation::TetrahedronApex},
    {"V3", true, ParticleChoice::CentreDistance, IdealLocation::TouchingMeanSphere},
};

}  // namespace

void set_option(PtmOptions& options, const std::string& key, double value) { table().set(options, key, value); }

double get_option(const PtmOptions& options, const std::string& key) { return table().get(options, key); }

std::vector<std::string> option_keys() { return table().keys(); }

void apply_variant(PtmOptions& options, const std::string& name) {
  for (const Variant& v : kVariants)
    if (name == v.name) {
      options.vertical_start = v.vertical_start;
      options.particle_choice = v.choice;
      options.ideal_location = v.ideal;
      return;
    }
  throw Error(ErrorKind::InvalidArgument, "variant = \"" + name + "\" is not a PTM rule set; known: S0, S2, S4, V3");
}

std::vector<std::string> variant_names() {
  std::vector<std::string> names;
  for (const Variant& v : kVariants) names.emplace_back(v.name);
  return names;
}

std::string variant_of(const PtmOptions& options) {
  for (const Variant& v : kVariants)
    if (options.vertical_start == v.vertical_start && options.particle_choice == v.choice &&
        options.ideal_location == v.ideal)
      return v.name;
  return "custom";
}

}  // namespace pb::ptm
