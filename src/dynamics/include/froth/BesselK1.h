// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth dynamics — the modified Bessel function K1 of the flotation force
// (WeakInteraction.cpp), evaluated for every pair of floating neighbours at
// every sub-step.  libstdc++'s cyl_bessel_k sums a series there (a few
// percent of a coke scene's sub-step, doc/speed-vs-error.md); the rational
// approximations of Abramowitz & Stegun 9.8.3, 9.8.7 and 9.8.8 are within
// 3e-7 of it, far below what the force law itself claims.
#pragma once

#include <cmath>

#include "froth/Types.h"

namespace froth {

/// e^x K1(x) for x > 0 (scaled, so that it neither overflows near 0 nor
/// underflows far out: K1(x) ~ sqrt(pi / 2x) e^-x).
inline Scalar scaledBesselK1(Scalar x)
{
    if (x <= 2)
    {
        // A&S 9.8.3 (I1 for |x| <= 3.75) and 9.8.7 (K1 for 0 < x <= 2).
        const Scalar u = (x / 3.75) * (x / 3.75);
        const Scalar i1 =
            x * (0.5 + u * (0.87890594 + u * (0.51498869 + u * (0.15084934 + u * (0.02658733 + u * (0.00301532 + u * 0.00032411))))));
        const Scalar t = (x / 2) * (x / 2);
        const Scalar xk1 = x * std::log(x / 2) * i1 +
                           (1 + t * (0.15443144 + t * (-0.67278579 + t * (-0.18156897 + t * (-0.01919402 + t * (-0.00110404 + t * -0.00004686))))));
        return std::exp(x) * xk1 / x;
    }
    // A&S 9.8.8 (2 <= x).
    const Scalar y = 2 / x;
    return (1.25331414 + y * (0.23498619 + y * (-0.03655620 + y * (0.01504268 + y * (-0.00780353 + y * (0.00325614 + y * -0.00068245)))))) /
           std::sqrt(x);
}

/// K1(a) / K1(b) for a, b > 0.
inline Scalar besselK1Ratio(Scalar a, Scalar b)
{
    return scaledBesselK1(a) / scaledBesselK1(b) * std::exp(std::min<Scalar>(b - a, 50));
}

} // namespace froth
