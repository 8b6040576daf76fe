// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
#include "froth/Bursting.h"

#include <cmath>

namespace froth {

Scalar burstProbability(const Parameters& p, Scalar r, Scalar age, Scalar h, Scalar factor)
{
    const Scalar tau = factor * p.burstRate;
    if (!(tau > 0)) return 0;
    if (p.burstLaw == BurstLaw::paper) return -std::expm1(-tau * r * (age + h));
    const Scalar href = p.burstReferenceStep;
    return -std::expm1(-tau * r * (age * h + 0.5 * h * h + 0.5 * h * href) / href);
}

Scalar burstFactor(const Parameters& p, Scalar r, Scalar psi)
{
    return psi < r + p.wallBurstDistance ? p.wallBurstFactor : 1; // psi = +inf or NaN: no solid
}

Scalar hazardSurvival(const Parameters& p, Scalar r, Scalar t, Scalar factor)
{
    const Scalar href = p.burstReferenceStep;
    return std::exp(-factor * p.burstRate * r * (t * t + t * href) / (2 * href));
}

} // namespace froth
