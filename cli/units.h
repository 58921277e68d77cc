// Lengths on the command line: SI metres by default, or with a unit suffix ("6.072mm", "0.1 mm",
// "600um", "0.6e-3m"), as docs/method.md#command-line says.
#pragma once

#include <string>

namespace pb::cli {

// Parses a length and returns metres; throws std::invalid_argument with a message naming the
// option on malformed text or an unknown unit.
double parse_length(const std::string& text, const std::string& option);

}  // namespace pb::cli
