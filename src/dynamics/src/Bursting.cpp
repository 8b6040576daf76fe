#include "froth/Bursting.h"

#include <cmath>

namespace froth {

Scalar burstProbability(const Parameters& p, Scalar r, Scalar age, Scalar h)
{
    const Scalar tau = p.burstRate;
    if (!(tau > 0)) return 0;
    if (p.burstLaw == BurstLaw::paper) return -std::expm1(-tau * r * (age + h));
    const Scalar href = p.burstReferenceStep;
    return -std::expm1(-tau * r * (age * h + 0.5 * h * h + 0.5 * h * href) / href);
}

Scalar hazardSurvival(const Parameters& p, Scalar r, Scalar t)
{
    const Scalar href = p.burstReferenceStep;
    return std::exp(-p.burstRate * r * (t * t + t * href) / (2 * href));
}

} // namespace froth
