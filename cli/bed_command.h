// `porebed bed generate` and `porebed bed props` (docs/method.md#rem, #indirect-properties, #command-line).
#pragma once

#include <CLI/CLI.hpp>

namespace pb::cli {

void add_bed_command(CLI::App& app);

}  // namespace pb::cli
