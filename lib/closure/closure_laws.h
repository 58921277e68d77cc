// Pressure-drop closures of the form of the paper's Eq. 1 (docs/method.md#closures):
//
//     -dp/dx = A mu v + B rho v^2,
//
// v the superficial (filtration) velocity [m/s], mu the dynamic viscosity [Pa s], rho the
// density [kg/m^3]. A [1/m^2] and B [1/m] depend on the bed only, so one set of coefficients
// serves every fluid; that is also why OpenFOAM's DarcyForchheimer model can take them directly
// (d = A, f = 2B, see openfoam_entry.h).
#pragma once

namespace pb {

struct ClosureCoefficients {
  double A;  // viscous (Darcy) coefficient [1/m^2]
  double B;  // inertial (Forchheimer) coefficient [1/m]; 0 for a Darcy-only law
  double K;  // permeability 1/A [m^2]
  double d;  // OpenFOAM DarcyForchheimer d = A [1/m^2]
  double f;  // OpenFOAM DarcyForchheimer f = 2B [1/m] (its source term carries rho|U|f/2)
};

// The laws' arithmetic without argument checks, for callers that have checked porosity in (0, 1)
// and d, S0 > 0 themselves and evaluate many cells (phi_model/model_closure.cpp); the checked laws
// below compute through these, so both give the same bits.
struct LawTerms {
  double A;  // [1/m^2]
  double B;  // [1/m]
};
// (1 - phi)^2 / phi^3 and (1 - phi) / phi^3: the bed factors shared by all laws.
inline double viscous_bed_factor(double phi) { return (1.0 - phi) * (1.0 - phi) / (phi * phi * phi); }
inline double inertial_bed_factor(double phi) { return (1.0 - phi) / (phi * phi * phi); }
inline LawTerms kozeny_carman_terms(double phi, double s0_carman, double k0, double tau_factor) {
  return {k0 * tau_factor * s0_carman * s0_carman * viscous_bed_factor(phi), 0.0};
}
inline LawTerms ergun_terms(double phi, double d) {
  return {150.0 * viscous_bed_factor(phi) / (d * d), 1.75 * inertial_bed_factor(phi) / d};
}
inline LawTerms macdonald_terms(double phi, double d, double roughness_b) {
  return {180.0 * viscous_bed_factor(phi) / (d * d), roughness_b * inertial_bed_factor(phi) / d};
}

// Builds the derived fields (K, d, f) from A > 0 and B >= 0, e.g. for coefficients fitted
// elsewhere. Every law below returns through this function.
ClosureCoefficients closure_from_coefficients(double A, double B);

// Kozeny-Carman: A = k0 tau_f S0^2 (1 - phi)^2 / phi^3, B = 0.
// porosity in (0, 1); s0_carman = Sp/Vs [1/m] > 0 (Carman's specific surface, per solid volume,
// DirectProperties::S0_carman); k0 > 0 the pore-shape (Kozeny) constant; tau_factor >= 1 the
// tortuosity factor tau^2. k0 and tau_f are separate because the classical constant 5 is their
// product (k0 ~ 2.5 times Carman's tau_f ~ 2), see the two presets.
ClosureCoefficients kozeny_carman(double porosity, double s0_carman, double k0, double tau_factor);

// The classical constants: k0 = 2.5, tau_f = 2, so k0 tau_f = 5. For monodisperse spheres
// (S0 = 6/d) this is A = 180 (1 - phi)^2 / (phi^3 d^2), Macdonald's (and Carman's) 180.
inline constexpr double kKozenyCarmanK0 = 2.5;
inline constexpr double kKozenyCarmanTauFactor = 2.0;
ClosureCoefficients kozeny_carman_classic(double porosity, double s0_carman);

// The paper's literal form (Sobieski & Lipinski 2019 section 1 and its refs. [39, 42]):
// C_KC = 5 together with tau_f = tau^2 from a measured geometric tortuosity tau >= 1.
// Beware: this counts tortuosity twice. The 5 was fitted to packed beds with Carman's tau_f ~ 2
// already inside it, so multiplying by a measured tau^2 (~1.46 for tau = 1.208) raises A by that
// factor again. Kept as a named preset to reproduce the paper, not as a recommendation.
inline constexpr double kKozenyCarmanPaperConstant = 5.0;
ClosureCoefficients kozeny_carman_paper(double porosity, double s0_carman, double tortuosity);

// Ergun (1952): A = 150 (1 - phi)^2 / (phi^3 d^2), B = 1.75 (1 - phi) / (phi^3 d).
// d > 0 [m] the particle diameter. For a polydisperse bed pass the Sauter diameter
// d32 = 6 / S0,Carman (DirectProperties::d32): Ergun's d enters only through the specific
// surface 6/d, so d32 is the diameter with the bed's true surface per solid volume.
ClosureCoefficients ergun(double porosity, double d);

// Macdonald et al. (1979): A = 180 (1 - phi)^2 / (phi^3 d^2), B = b (1 - phi) / (phi^3 d) with
// b = 1.8 for smooth particles up to 4.0 for the roughest they measured; b must lie in
// [kMacdonaldSmooth, kMacdonaldRough]. d as for Ergun (d32 for polydisperse beds).
inline constexpr double kMacdonaldSmooth = 1.8;
inline constexpr double kMacdonaldRough = 4.0;
ClosureCoefficients macdonald(double porosity, double d, double roughness_b);

// -dp/dx [Pa/m] = A mu v + B rho |v| v. For v >= 0 this is Eq. 1; writing |v| v keeps the
// pressure drop opposite to the flow for v < 0, as OpenFOAM's |U| U does.
// mu > 0 [Pa s], rho > 0 [kg/m^3], v finite [m/s].
double pressure_gradient(const ClosureCoefficients& coefficients, double mu, double rho, double v);

}  // namespace pb
