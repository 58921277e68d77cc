// `porebed closure`: closure coefficients for a packed-bed zone (docs/method.md#closures, #command-line).
#pragma once

#include <CLI/CLI.hpp>

namespace pb::cli {

void add_closure_command(CLI::App& app);

}  // namespace pb::cli
