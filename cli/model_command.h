// `porebed model`: what a Phi model holds (docs/runtime.md), and its values at one distribution.
#pragma once

#include <CLI/CLI.hpp>

namespace pb::cli {

void add_model_command(CLI::App& app);

}  // namespace pb::cli
