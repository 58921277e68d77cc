#include "units.h"

#include <cctype>
#include <cstdlib>
#include <stdexcept>

namespace pb::cli {

double parse_length(const std::string& text, const std::string& option) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  if (end == begin)
    throw std::invalid_argument(option + ": '" + text + "' is not a length (e.g. 6.072mm or 0.006072)");
  std::string unit(end, static_cast<std::size_t>(text.c_str() + text.size() - end));  // the rest, also past a NUL
  while (!unit.empty() && std::isspace(static_cast<unsigned char>(unit.front()))) unit.erase(0, 1);
  double scale = 0;
  if (unit.empty() || unit == "m") scale = 1;
  else if (unit == "cm") scale = 1e-2;
  else if (unit == "mm") scale = 1e-3;
  else if (unit == "um" || unit == "µm") scale = 1e-6;
  else if (unit == "nm") scale = 1e-9;
  else
    throw std::invalid_argument(option + ": unknown unit '" + unit + "' in '" + text +
                                "'; use m, cm, mm, um or nm");
  return value * scale;
}

}  // namespace pb::cli
