// A complete constant/porosityProperties file for OpenFOAM: the FoamFile header, then the
// DarcyForchheimer entries of pb_closure_openfoam_entry(), one per cell zone.
#pragma once

#include <string>

namespace pb::cli {

// `comment` (one or more lines, without "//") goes below the header, to say what made the file.
std::string porosity_properties_file(const std::string& comment, const std::string& entries);

// Writes that file to `path` atomically (util/atomic_file.h).
void write_porosity_properties(const std::string& path, const std::string& comment, const std::string& entries);

}  // namespace pb::cli
