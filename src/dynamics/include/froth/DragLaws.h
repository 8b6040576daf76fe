// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth dynamics — drag laws (method.md §4.3, doc/parameters.md "Drag"):
// the drag coefficient C_D of a bubble as a function of its Reynolds number
// Re = rho_l |u - v| d / mu_l and Eötvös number Eo = (rho_l - rho_g) g d^2 / sigma,
// d the volume-equivalent diameter.
//
//   constant              C_D fixed (Parameters::dragCoefficient)
//   schillerNaumann       a rigid sphere: 24/Re (1 + 0.15 Re^0.687), 0.44
//                         above Re = 1000 (a bubble whose surface
//                         surfactants immobilise: contaminated, small)
//   meiKlausnerLawrence   a clean spherical bubble (mobile surface):
//                         16/Re (1 + [8/Re + (1 + 3.315 Re^-1/2)/2]^-1),
//                         Hadamard–Rybczynski's 16/Re to Moore's 48/Re
//   tomiyamaPure          Tomiyama et al. 1998: max(min(16/Re (1 + 0.15 Re^0.687),
//                         48/Re), 8/3 Eo/(Eo + 4)), clean and deformed
//   tomiyamaContaminated  max(24/Re (1 + 0.15 Re^0.687), 8/3 Eo/(Eo + 4)):
//                         contaminated and deformed
//
// Every law's drag force |f| = pi/8 C_D rho_l d^2 s^2 grows with the speed s
// (C_D Re does not decrease with Re), so the terminal velocity is unique.
#pragma once

#include <string>
#include <vector>

#include "froth/Parameters.h"

namespace froth {

std::vector<std::string> dragLawNames();
/// The law's name ("constant", ...); throws InvalidInput("dragLaw", ...) for an unknown one.
DragLaw dragLawFromName(const std::string& name);
const char* toString(DragLaw law);

/// The drag of a bubble of radius r at relative speed s as f = a (u - v):
/// the rate a = |f| / s [kg/s] and its log-slope q = d ln a / d ln s, in
/// [0, 1] (1: quadratic drag, 0: Stokes), so that
/// ∂f/∂v = -a (I + q ŵ ŵᵀ), ŵ = (u - v)/s.
struct DragRate
{
    Scalar rate = 0, slope = 1;
};
DragRate dragRate(const Parameters& p, Scalar r, Scalar s);

/// C_D of a bubble of radius r at relative speed s (for the report and tests).
Scalar dragCoefficientAt(const Parameters& p, Scalar r, Scalar s);

/// The speed at which (a(v) + b) v = lift > 0 under a law other than
/// constant (froth::terminalVelocity calls it).
Scalar lawTerminalVelocity(const Parameters& p, Scalar r, Scalar lift, Scalar b);

} // namespace froth
