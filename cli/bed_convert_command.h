// `porebed bed convert IN OUT`: a bed from one file format into another (porebed CSV, LAMMPS /
// LIGGGHTS dump and data files, XYZR / XYZD, YADE text).
#pragma once

#include <CLI/CLI.hpp>

namespace pb::cli {

// Adds the "convert" subcommand to `bed` (the "porebed bed" command).
void add_bed_convert_command(CLI::App* bed);

}  // namespace pb::cli
