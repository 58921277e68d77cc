// The pore network for ParaView: a VTK legacy ASCII PolyData file (docs/method.md#pore-network).
#pragma once

#include <string>

#include "pore/permeability.h"

namespace pb::pore {

// Writes `path` atomically (util/atomic_file.h), 17 significant digits per value. Points are the
// pore centres; cells are one vertex per pore (cells 0..pores-1) and then one line per throat
// joining its two pore centres. Point data: "pressure" [Pa, for a 1 Pa drop], "fluid_volume"
// [m^3], "boundary" (0 interior, 1 inlet, 2 outlet). Cell data: "flux" [m^3/s for dp = 1 Pa,
// mu = 1 Pa s], "conductance" [m^3], "fluid_area" [m^2], "hydraulic_radius" [m], all 0 on the
// vertex cells, and "throat" (0 on the vertex cells, 1 on the lines) to threshold the lines out.
// pb::Error NumericalFailure if a throat names a pore that does not exist.
void write_network_vtk(const PermeabilityResult& result, const std::string& path);

}  // namespace pb::pore
