// The Radius Expansion Method as a soft-sphere discrete-element simulation (docs/rem.md,
// docs/method.md#rem; paper section 2.2.2): a random cloud in a walled box grows (all radii x
// (1 + k) per step, slowed by stress feedback) until the porosity reaches the target, then relaxes
// at fixed radii. Linear spring-dashpot normal contacts, tangential springs with Coulomb friction,
// rotations, non-viscous damping, no gravity; friction is reduced in steps while the packing
// carries load, as in YADE's recipe the paper used.
#pragma once

#include <functional>
#include <vector>

#include "bed/bed.h"
#include "rem/rem_options.h"
#include "rem/rem_report.h"
#include "util/progress.h"

namespace pb::rem {

// Stages reported: "growth", "relaxation". Cancelling leaves the bed as it was then.
using pb::Progress;

// Grows a bed of spheres with the requested radii `base_radii` in `bed.box` to the target
// porosity. On return bed.x/y/z/r hold the packing. Throws pb::Error NotConverged (with the
// report filled, see `report`) when the target cannot be reached within the budgets.
void run_rem(Bed& bed, const std::vector<double>& base_radii, double target_porosity,
             const RemOptions& options, const Progress& progress, RemReport& report);

}  // namespace pb::rem
