// `porebed direct`: direct properties of a distribution per sigma (docs/method.md#direct-properties, #command-line).
#pragma once

#include <CLI/CLI.hpp>

namespace pb::cli {

// Adds the subcommand to `app`; it runs from the app's callback and throws on failure.
void add_direct_command(CLI::App& app);

}  // namespace pb::cli
