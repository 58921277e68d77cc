#include "openfoam_file.h"

#include <cstdio>
#include <sstream>

#include "util/atomic_file.h"

namespace pb::cli {

std::string porosity_properties_file(const std::string& comment, const std::string& entries) {
  std::string out =
      "/*--------------------------------*- C++ -*----------------------------------*\\\n"
      "  Written by porebed: DarcyForchheimer porosity zones (docs/runtime.md)\n"
      "\\*---------------------------------------------------------------------------*/\n"
      "FoamFile\n"
      "{\n"
      "    version     2.0;\n"
      "    format      ascii;\n"
      "    class       dictionary;\n"
      "    location    \"constant\";\n"
      "    object      porosityProperties;\n"
      "}\n"
      "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out += "// " + line + "\n";
  return out + "\n" + entries + "\n"
               "// ************************************************************************* //\n";
}

void write_porosity_properties(const std::string& path, const std::string& comment, const std::string& entries) {
  const std::string file = porosity_properties_file(comment, entries);
  pb::write_file_atomically(path, [&](std::FILE* f) { std::fwrite(file.data(), 1, file.size(), f); });
}

}  // namespace pb::cli
