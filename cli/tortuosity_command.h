// `porebed tortuosity FILE`: geometric tortuosity of a bed file by the Path Tracking Method on a
// regular grid (DESIGN.md sections 7, 12).
#pragma once

#include <CLI/CLI.hpp>

namespace pb::cli {

void add_tortuosity_command(CLI::App& app);

}  // namespace pb::cli
