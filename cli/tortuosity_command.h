// `porebed tortuosity FILE`: geometric tortuosity of a bed file by the Path Tracking Method on a
// regular grid (docs/method.md#ptm-rules, #command-line).
#pragma once

#include <CLI/CLI.hpp>

namespace pb::cli {

void add_tortuosity_command(CLI::App& app);

}  // namespace pb::cli
