// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth — atan2 for the sweep's angle sums.
//
// glibc's atan2 is correctly rounded, more than the sweep needs, and slow
// for it; the sweep calls it once per film sector of a tetrahedron.  This one reduces to
// an octant, then to |t| <= tan(pi/8) (atan s = pi/4 + atan((s-1)/(s+1))),
// and evaluates atan t = t P(t^2) with P the degree-10 Chebyshev fit of
// atan(sqrt z)/sqrt z on [0, tan^2(pi/8)] (mpmath.chebyfit; fit error
// 3.5e-17): 5.6e-17 absolute on the reduced interval in double arithmetic,
// within 4.5e-16 of std::atan2 overall.  Selects instead of branches: the
// octant is unpredictable.  atan2(+-0, -0) gives +-0 (not +-pi).
#pragma once

#include <algorithm>
#include <cmath>

#include "froth/Constants.h"

namespace froth {

inline double atan2Fast(double y, double x)
{
    const double ax = std::abs(x), ay = std::abs(y);
    const double num = std::min(ax, ay), den = std::max(ax, ay);
    const bool upper = num > 0.41421356237309504880 * den;
    const double a = upper ? num - den : num, b = upper ? num + den : den;
    const double t = b > 0.0 ? a / b : 0.0;
    const double z = t * t;
    double p = 0.021135373157693246;
    p = p * z - 0.04348052215716462;
    p = p * z + 0.056883492268090106;
    p = p * z - 0.06640233930429408;
    p = p * z + 0.07689953496306857;
    p = p * z - 0.09090773074808414;
    p = p * z + 0.11111106180455946;
    p = p * z - 0.14285714180976467;
    p = p * z + 0.1999999999885511;
    p = p * z - 0.3333333333332844;
    double r = (upper ? 0.78539816339744830962 : 0.0) + (t + t * z * p);
    r = ay > ax ? 1.57079632679489661923 - r : r;
    r = x < 0.0 ? pi - r : r;
    return std::copysign(r, y);
}

} // namespace froth
