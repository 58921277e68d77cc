// Definitions of the opaque C handles: each wraps one core object.
#pragma once

#include "porebed/porebed.h"
#include "psd/size_distribution.h"

struct pb_psd_s {
  explicit pb_psd_s(pb::SizeDistribution d) : distribution(std::move(d)) {}
  const pb::SizeDistribution distribution;
};

#include "fit/fit_result.h"

struct pb_fit_s {
  explicit pb_fit_s(pb::fit::FitResult r) : result(std::move(r)) {}
  const pb::fit::FitResult result;
};

#include "bed/bed.h"
#include "rem/rem_options.h"

struct pb_bed_s {
  pb::Bed bed;
};

struct pb_rem_options_s {
  pb::rem::RemOptions options;
};

#include "ptm/ptm_options.h"
#include "ptm/tortuosity_grid.h"

struct pb_ptm_options_s {
  pb::ptm::PtmOptions options;
};

struct pb_ptm_result_s {
  explicit pb_ptm_result_s(pb::ptm::GridResult r) : result(std::move(r)) {}
  const pb::ptm::GridResult result;
};

#include "pore/permeability.h"
#include "pore/pore_options.h"

struct pb_pore_options_s {
  pb::pore::PoreOptions options;
};

struct pb_pore_result_s {
  explicit pb_pore_result_s(pb::pore::PermeabilityResult r) : result(std::move(r)) {}
  const pb::pore::PermeabilityResult result;
};

#include "phi_model/phi_model.h"

struct pb_phi_model_s {
  explicit pb_phi_model_s(pb::phi::PhiModel m) : model(std::move(m)) {}
  pb::phi::PhiModel model;
};
