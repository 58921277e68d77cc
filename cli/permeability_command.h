// `porebed permeability FILE`: permeability of a bed file from its pore network, and the
// shortest-path geometric tortuosity over the same network (docs/method.md#command-line, #pore-network).
#pragma once

#include <CLI/CLI.hpp>

namespace pb::cli {

void add_permeability_command(CLI::App& app);

}  // namespace pb::cli
