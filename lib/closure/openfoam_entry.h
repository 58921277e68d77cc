// A ready `constant/porosityProperties` entry for OpenFOAM's DarcyForchheimer porosity model
// (docs/method.md#closures). OpenFOAM adds the momentum source S = -(mu d + rho |U| f / 2) U, so
// Eq. 1's coefficients map as d = A and f = 2B (ClosureCoefficients::d and ::f), isotropically.
#pragma once

#include <string>

#include "closure/closure_laws.h"

namespace pb {

// Returns the text of one dictionary entry named `zone_name` that applies the isotropic
// coefficients (d d d) and (f f f) to the cell zone `cell_zone`, in an identity Cartesian
// coordinate system. Numbers are printed with 17 significant digits, so they read back to the
// same doubles. The entry ends with a newline; several entries may be concatenated into one
// porosityProperties file below its FoamFile header.
//
// Refuses (pb::Error, OutOfRange) a negative d or f, and (InvalidArgument) a NaN or infinite
// one: OpenFOAM reads a negative component as "this many times the largest component", a
// different model, so porebed never writes one. Both names must be non-empty OpenFOAM words:
// printable ASCII without whitespace, quotes, '/', ';', '{', '}', and, so that OpenFOAM's
// tokenizer reads them as plain words, without '(', ')', '[', ']', '$', '#', '\\' and not
// starting with a digit, '+', '-' or '.'.
std::string openfoam_darcy_forchheimer_entry(const ClosureCoefficients& coefficients,
                                             const std::string& zone_name,
                                             const std::string& cell_zone);

}  // namespace pb
