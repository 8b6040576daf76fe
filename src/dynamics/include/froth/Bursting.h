// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth dynamics — bursting and coalescing (method.md §7).
//
// Paper law: each step, P = 1 - exp(-tau r e), e the age: the number of draws,
// hence the lifetime, depends on h.  Default (hazard) law: the rate
//     lambda(e) = tau r (e + h_ref / 2) / h_ref
// whose integral over a step gives
//     P = 1 - exp(-tau r (e h + h^2 / 2 + h h_ref / 2) / h_ref),
// the same survival as the paper's law at h = h_ref, for every h.
//
// Near a solid the rate is multiplied by wallBurstFactor (both laws): a
// constant factor on the hazard keeps the survival independent of h
// (S_wall = S^factor).
//
// Hanging bubbles: an air bubble is held up by the foam it belongs to when
// its cluster of contacts reaches the liquid (a liquid or surface bubble),
// or by a solid it is stuck to (its ball meets the solid and pinning or
// solid adhesion holds it there).  One that nothing holds is a foam cut off
// from its liquid: its films drain with nothing to feed them, and it bursts
// at the rate 1 / hangingTime (doc/parameters.md), counted as burst.
#pragma once

#include <cstdint>
#include <vector>

#include "froth/Forces.h"
#include "froth/Parameters.h"
#include "froth/Topology.h"

namespace froth {

/// Probability that a bubble of radius r and age e (at the start of the
/// step) is removed during a step of length h; factor multiplies the rate.
Scalar burstProbability(const Parameters& p, Scalar r, Scalar age, Scalar h, Scalar factor = 1);

/// Rate factor of a bubble of radius r whose centre is at distance psi from
/// the solid: wallBurstFactor if psi < r + wallBurstDistance, else 1.
Scalar burstFactor(const Parameters& p, Scalar r, Scalar psi);

/// Survival S(t) of the hazard law (for tests): exp(-factor tau r (t^2 + t h_ref) / (2 h_ref)).
Scalar hazardSurvival(const Parameters& p, Scalar r, Scalar t, Scalar factor = 1);

/// 1 for the air bubbles that nothing holds up (above), by the contacts of
/// topo and the classes and solid samples of s.
std::vector<std::uint8_t> hangingBubbles(const Bubbles& b, const Topology& topo, const BubbleSamples& s,
                                         const Parameters& p);

/// Probability that a hanging bubble bursts during a step of length h.
Scalar hangingProbability(const Parameters& p, Scalar h);

} // namespace froth
