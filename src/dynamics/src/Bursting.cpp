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

std::vector<std::uint8_t> hangingBubbles(const Bubbles& b, const Topology& topo, const BubbleSamples& s,
                                         const Parameters& p)
{
    const std::size_t n = b.size();
    // Held: touching the liquid, or stuck to a solid; then whatever their
    // contacts reach.
    std::vector<std::uint8_t> held(n, 0);
    std::vector<std::int32_t> front;
    const bool solids = s.psi.size() == n && s.gradPsi.size() == n;
    for (std::size_t i = 0; i < n; ++i)
    {
        bool h = b.cls[i] != BubbleClass::air;
        if (!h && solids && s.psi[i] < b.r[i])
            h = pinningForce(p, b.r[i], s.psi[i]) > 0 || (p.solidAdhesion > 0 && b.touchedSolid[i]);
        if (h) { held[i] = 1; front.push_back(std::int32_t(i)); }
    }
    std::vector<std::int32_t> offset(n + 1, 0), index(2 * topo.contacts.size());
    auto valid = [n](std::int32_t i, std::int32_t j) { return i >= 0 && j >= 0 && std::size_t(i) < n && std::size_t(j) < n; };
    for (const auto& [i, j] : topo.contacts)
        if (valid(i, j)) { ++offset[i + 1]; ++offset[j + 1]; }
    for (std::size_t i = 0; i < n; ++i) offset[i + 1] += offset[i];
    {
        std::vector<std::int32_t> at(offset.begin(), offset.end() - 1);
        for (const auto& [i, j] : topo.contacts)
            if (valid(i, j)) { index[at[i]++] = j; index[at[j]++] = i; }
    }
    while (!front.empty())
    {
        const std::int32_t i = front.back();
        front.pop_back();
        for (auto k = offset[i]; k < offset[i + 1]; ++k)
            if (!held[index[k]]) { held[index[k]] = 1; front.push_back(index[k]); }
    }
    std::vector<std::uint8_t> hanging(n);
    for (std::size_t i = 0; i < n; ++i) hanging[i] = !held[i];
    return hanging;
}

Scalar hangingProbability(const Parameters& p, Scalar h)
{
    return p.hangingTime > 0 ? -std::expm1(-h / p.hangingTime) : 0;
}

} // namespace froth
