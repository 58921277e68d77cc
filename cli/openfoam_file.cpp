#include "openfoam_file.h"

#include <sstream>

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

}  // namespace pb::cli
