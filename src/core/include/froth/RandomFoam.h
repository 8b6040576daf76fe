// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth — the random polydisperse foam used by the tests and by frothBench.
//
// Radii: log-normal about the geometric middle of [rMin, spread * rMin] with
// standard deviation sigma (in ln r), truncated to that range (sigma = 0:
// log-uniform).  Centres come from random sequential addition, largest
// bubbles first, with hard cores of radius core * r_i that may not overlap
// (up to maxTries attempts per bubble, then the bubble is placed anyway so
// that generation always ends), in a cube whose side makes the hard cores
// fill `coreFill` of it.  Besides the cores, each centre must lie on its own
// side of the power plane of every pair, so no bubble is swallowed by a
// bigger one.  The balls then overlap their near neighbours.
//
// Defaults (spread 12, sigma 0.45, core 0.58, coreFill 0.3), 20K bubbles:
// radii spread 11.9x, 8.9 contacts per bubble, 54 % of the bubbles with 6-12
// (small ones fewer, large ones more), 0.3 % hidden (placed after maxTries
// failures).  Fewer contacts near the box faces, so small sets average less.
// Bubbles are returned in random order.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <cstdint>
#include <random>
#include <vector>

#include "froth/Constants.h"

namespace froth {

struct RandomFoam
{
    std::vector<double> x, y, z, r;
    double side = 0.0;
};

inline RandomFoam makeRandomFoam(std::size_t n, std::uint64_t seed, double spread = 12.0,
                                 double core = 0.58, double coreFill = 0.3, double rMin = 1.0,
                                 int maxTries = 60, double sigma = 0.45)
{
    RandomFoam f;
    f.x.resize(n);
    f.y.resize(n);
    f.z.resize(n);
    f.r.resize(n);
    if (n == 0) return f;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    std::vector<double> radii(n);
    double coreVolume = 0.0;
    std::normal_distribution<double> gauss(0.5 * std::log(spread), sigma);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (sigma > 0.0)
        {
            double l;
            do
                l = gauss(rng);
            while (l < 0.0 || l > std::log(spread));
            radii[i] = rMin * std::exp(l);
        }
        else
            radii[i] = rMin * std::exp(uni(rng) * std::log(spread));
        const double c = core * radii[i];
        coreVolume += 4.0 / 3.0 * pi * c * c * c;
    }
    std::sort(radii.begin(), radii.end(), std::greater<double>());
    f.side = std::cbrt(coreVolume / coreFill);

    // Uniform grid of cores, cell size = largest core diameter.
    const double cell = std::max(2.0 * core, 1.05) * radii[0];
    const int m = std::max(1, int(f.side / cell));
    const double h = f.side / m;
    std::vector<std::vector<std::uint32_t>> grid(std::size_t(m) * m * m);
    auto cellOf = [&](double v) { return std::min(m - 1, std::max(0, int(v / h))); };

    // Random output order, so that index order says nothing about space.
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);

    for (std::size_t k = 0; k < n; ++k)
    {
        const double rc = core * radii[k];
        double px = 0, py = 0, pz = 0;
        for (int t = 0; t < maxTries; ++t)
        {
            px = f.side * uni(rng);
            py = f.side * uni(rng);
            pz = f.side * uni(rng);
            const int cx = cellOf(px), cy = cellOf(py), cz = cellOf(pz);
            bool ok = true;
            for (int dx = -1; dx <= 1 && ok; ++dx)
                for (int dy = -1; dy <= 1 && ok; ++dy)
                    for (int dz = -1; dz <= 1 && ok; ++dz)
                    {
                        const int gx = cx + dx, gy = cy + dy, gz = cz + dz;
                        if (gx < 0 || gy < 0 || gz < 0 || gx >= m || gy >= m || gz >= m) continue;
                        for (std::uint32_t o : grid[(std::size_t(gx) * m + gy) * m + gz])
                        {
                            const std::size_t q = order[o];
                            const double ex = f.x[q] - px, ey = f.y[q] - py, ez = f.z[q] - pz;
                            // Cores apart, and each centre on its own side of the power
                            // plane of the pair (no bubble swallowed by a bigger one).
                            const double s = rc + core * radii[o];
                            const double s2 = std::max(s * s, 1.1 * (radii[o] * radii[o] - radii[k] * radii[k]));
                            if (ex * ex + ey * ey + ez * ez < s2)
                            {
                                ok = false;
                                break;
                            }
                        }
                    }
            if (ok) break;
        }
        const std::size_t q = order[k];
        f.x[q] = px;
        f.y[q] = py;
        f.z[q] = pz;
        f.r[q] = radii[k];
        grid[(std::size_t(cellOf(px)) * m + cellOf(py)) * m + cellOf(pz)].push_back(std::uint32_t(k));
    }
    return f;
}

} // namespace froth
