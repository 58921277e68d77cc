// Parameters of the Radius Expansion Method (docs/method.md#rem). Every field has a documented
// default that follows the paper (section 3.3) or YADE's recipe it used; the C API sets them by
// key (pb_rem_options_set), so the keys below are a stable contract.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pb::rem {

struct RemOptions {
  double expansion_factor = 1e-3;   // "expansion_factor": k, radii x (1 + k) per growth step
                                    // (paper: 1e-4 test A, 1e-3 test B)
  std::uint64_t seed = 1;           // "seed": initial cloud
  double initial_porosity = 0.9;    // "initial_porosity": of the random cloud
  double friction_angle = 0.5;      // "friction_angle" [rad]: initial, mu = tan(angle) (paper 0.5)
  double friction_decay = 0.95;     // "friction_decay": factor per reduction (YADE's recipe 0.95)
  std::int64_t friction_interval = 50;   // "friction_interval": steps between reductions while loaded
  double friction_angle_min = 1e-3; // "friction_angle_min" [rad]: reductions stop here
  double load_unbalanced = 0.05;    // "load_unbalanced": the packing carries load (and friction is
                                    // reduced) only when quasi-static: unbalanced force below this
  double restitution = 0.5;         // "restitution": normal coefficient e of the contact law
  double contact_time = 1e-3;       // "contact_time" [s]: duration t_c of a binary contact
  double tangential_ratio = 2.0 / 7.0;  // "tangential_ratio": k_t / k_n
  double damping = 0.2;             // "damping": non-viscous (Cundall) damping (paper 0.2)
  double density = 2500.0;          // "density" [kg/m^3] of the particles
  double timestep_safety = 0.5;     // "timestep_safety": dt = safety * critical time step
  double overlap_target = 2e-3;     // "overlap_target": mean overlap / mean radius at which the
                                    // stress feedback halts growth (YADE's stress control)
  double overlap_tolerance = 2.5e-3;  // "overlap_tolerance": relaxation ends below this mean overlap
  double max_overlap_tolerance = 1e-2;  // "max_overlap_tolerance": and below this max overlap
  double speed_tolerance = 1e-3;    // "speed_tolerance": and rms speed * t_c / mean radius below this
  bool relax = true;                // "relax": 1 to relax at fixed radii after growth, 0 to stop
  std::int64_t max_steps = 2000000; // "max_steps": DEM step budget of the whole run
  std::int64_t stall_steps = 20000; // "stall_steps": growth halted this long at the lowest friction
                                    // means the target is out of reach
  int threads = 0;                  // "threads": 0 = adaptive up to the OpenMP default
                                    // (thread_governor.h), N > 0 = exactly N
  double skin = 0.3;                // "skin": Verlet skin / mean radius
  std::int64_t max_particles = 20000000;  // "max_particles": refused above (memory guard)
};

// Sets `key` (one of the quoted names above) to `value`, validating the range; pb::Error
// naming the key and its range otherwise.
void set_option(RemOptions& options, const std::string& key, double value);
double get_option(const RemOptions& options, const std::string& key);
std::vector<std::string> option_keys();

}  // namespace pb::rem
