// froth dynamics — bursting and coalescing (method.md §7).
//
// Paper law: each step, P = 1 - exp(-tau r e), e the age: the number of draws,
// hence the lifetime, depends on h.  Default (hazard) law: the rate
//     lambda(e) = tau r (e + h_ref / 2) / h_ref
// whose integral over a step gives
//     P = 1 - exp(-tau r (e h + h^2 / 2 + h h_ref / 2) / h_ref),
// the same survival as the paper's law at h = h_ref, for every h.
#pragma once

#include "froth/Parameters.h"

namespace froth {

/// Probability that a bubble of radius r and age e (at the start of the
/// step) is removed during a step of length h.
Scalar burstProbability(const Parameters& p, Scalar r, Scalar age, Scalar h);

/// Survival S(t) of the hazard law (for tests): exp(-tau r (t^2 + t h_ref) / (2 h_ref)).
Scalar hazardSurvival(const Parameters& p, Scalar r, Scalar t);

} // namespace froth
