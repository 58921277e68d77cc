// `porebed study quick|paper|FILE --out DIR [--jobs N]` (docs/method.md#study, #command-line; docs/study.md).
#pragma once

#include <CLI/CLI.hpp>

namespace pb::cli {

void add_study_command(CLI::App& app);

}  // namespace pb::cli
