// Files for people from a tortuosity grid: the tau map as CSV and as an SVG heat map (like the
// paper's Fig. 16), and the paths as VTK polylines for ParaView. All are written atomically.
#pragma once

#include <string>

#include "ptm/tortuosity_grid.h"

namespace pb::ptm {

// "i,j,x,y,z,tau,status,path_id": start point (i, j) in bed coordinates; tau "nan" when failed.
void write_tau_map_csv(const GridResult& result, const std::string& path);

// One cell per start point (j up), a colour bar with the tau range, failed cells grey.
void write_tau_heatmap_svg(const GridResult& result, const std::string& path);

// Distinct ok paths as polylines with cell arrays tau and starts; pb::Error Unsupported unless
// the grid kept polylines.
void write_paths_vtk(const GridResult& result, const std::string& path);

}  // namespace pb::ptm
