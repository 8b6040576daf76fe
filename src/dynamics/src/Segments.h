// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Distances to the segments bubbles sweep over a step: the lone search's
// capsules (LoneBubbles.cpp) and the overlaps' paths (OverlapGeometry.cpp).
#pragma once

#include <algorithm>

#include "froth/Bubbles.h"

namespace froth {

/// Squared distance between the segments [p0, p1] and [q0, q1].
inline Scalar segmentDistance2(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1)
{
    const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
    const Scalar a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    Scalar s = 0, t = 0;
    if (a <= 1e-300 && e <= 1e-300) return r.squaredNorm();
    if (a <= 1e-300) t = std::clamp(f / e, 0.0, 1.0);
    else
    {
        const Scalar c = d1.dot(r);
        if (e <= 1e-300) s = std::clamp(-c / a, 0.0, 1.0);
        else
        {
            const Scalar b = d1.dot(d2), den = a * e - b * b;
            s = den > 0 ? std::clamp((b * f - c * e) / den, 0.0, 1.0) : 0.0;
            t = (b * s + f) / e;
            if (t < 0) { t = 0; s = std::clamp(-c / a, 0.0, 1.0); }
            else if (t > 1) { t = 1; s = std::clamp((b - c) / a, 0.0, 1.0); }
        }
    }
    return (p0 + s * d1 - (q0 + t * d2)).squaredNorm();
}

/// Squared distance from the point x to the segment [p0, p1].
inline Scalar pointSegmentDistance2(const Vec3& x, const Vec3& p0, const Vec3& p1)
{
    const Vec3 d = p1 - p0;
    const Scalar a = d.squaredNorm();
    const Scalar s = a > 1e-300 ? std::clamp((x - p0).dot(d) / a, 0.0, 1.0) : 0.0;
    return (p0 + s * d - x).squaredNorm();
}

} // namespace froth
