// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Gravity (method.md §4.8): f = m_g g, m_g the weight of the gas and, out of
// the liquid, of the film liquid an air bubble carries.
#include "froth/Forces.h"

namespace froth {

void addGravity(const ForceInput& in, ForceAccumulator& out)
{
    for (std::size_t i = 0; i < in.b.size(); ++i)
        out.f[i] += gravitationalMass(in.p, in.volume[i], in.s.submerged[i]) * in.p.g;
}

} // namespace froth
