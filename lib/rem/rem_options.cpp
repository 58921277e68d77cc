#include "rem/rem_options.h"

#include "util/option_table.h"

namespace pb::rem {
namespace {

const OptionTable<RemOptions>& table() {
  using O = RemOptions;
  static const OptionTable<O> options(
      "REM option",
      {
          {"expansion_factor", option_field(&O::expansion_factor, 0, 0.1, "in (0, 0.1)", true, true)},
          {"seed", option_field(&O::seed, 0, 9007199254740992.0, "a whole number 0..2^53")},
          {"initial_porosity", option_field(&O::initial_porosity, 0.5, 0.999, "in [0.5, 0.999]")},
          {"friction_angle", option_field(&O::friction_angle, 0, 1.5, "in [0, 1.5] rad")},
          {"friction_decay", option_field(&O::friction_decay, 0.1, 1, "in [0.1, 1]")},
          {"friction_interval", option_field(&O::friction_interval, 1, 1e9, "1..1e9 steps")},
          {"friction_angle_min", option_field(&O::friction_angle_min, 0, 1.5, "in [0, 1.5] rad")},
          {"load_unbalanced", option_field(&O::load_unbalanced, 1e-4, 1, "in [1e-4, 1]")},
          {"restitution", option_field(&O::restitution, 0.01, 1, "in [0.01, 1]")},
          {"contact_time", option_field(&O::contact_time, 1e-9, 1e3, "in [1e-9, 1e3] s")},
          {"tangential_ratio", option_field(&O::tangential_ratio, 0, 1, "in [0, 1]")},
          {"damping", option_field(&O::damping, 0, 0.99, "in [0, 0.99]")},
          {"density", option_field(&O::density, 1e-3, 1e6, "in [1e-3, 1e6] kg/m^3")},
          {"timestep_safety", option_field(&O::timestep_safety, 0.01, 1, "in [0.01, 1]")},
          {"overlap_target", option_field(&O::overlap_target, 1e-5, 0.1, "in [1e-5, 0.1]")},
          {"overlap_tolerance", option_field(&O::overlap_tolerance, 1e-7, 0.1, "in [1e-7, 0.1]")},
          {"max_overlap_tolerance", option_field(&O::max_overlap_tolerance, 1e-6, 0.5, "in [1e-6, 0.5]")},
          {"speed_tolerance", option_field(&O::speed_tolerance, 1e-12, 1, "in [1e-12, 1]")},
          {"relax", option_field(&O::relax, 0, 1, "0 or 1")},
          {"max_steps", option_field(&O::max_steps, 1, 1e12, "1..1e12")},
          {"stall_steps", option_field(&O::stall_steps, 100, 1e12, "100..1e12")},
          {"threads", option_field(&O::threads, 0, 1024, "0..1024 (0 = adaptive, up to the OpenMP default)")},
          {"skin", option_field(&O::skin, 0.01, 2, "in [0.01, 2] mean radii")},
          {"max_particles", option_field(&O::max_particles, 1, 1e10, "1..1e10")},
      });
  return options;
}

}  // namespace

void set_option(RemOptions& options, const std::string& key, double value) { table().set(options, key, value); }

double get_option(const RemOptions& options, const std::string& key) { return table().get(options, key); }

std::vector<std::string> option_keys() { return table().keys(); }

}  // namespace pb::rem
