// porebed: command-line driver over the C API. Exit status 0 on success; otherwise a one-line
// message on stderr and a non-zero status (docs/method.md#command-line).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "bed_command.h"
#include "closure_command.h"
#include "direct_command.h"
#include "fit_command.h"
#include "model_command.h"
#include "permeability_command.h"
#include "porebed/porebed.h"
#include "study_command.h"
#include "tortuosity_command.h"

int main(int argc, char** argv) {
  CLI::App app{"porebed: particle size distribution -> packed-bed parameters for CFD"};
  app.require_subcommand(1);
  app.set_version_flag("--version", pb_build_info());
  pb::cli::add_direct_command(app);
  pb::cli::add_fit_command(app);
  pb::cli::add_closure_command(app);
  pb::cli::add_model_command(app);
  pb::cli::add_bed_command(app);
  pb::cli::add_tortuosity_command(app);
  pb::cli::add_permeability_command(app);
  pb::cli::add_study_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "porebed: %s\n", e.what());
    return 1;
  }
  return 0;
}
