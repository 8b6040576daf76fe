// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth dynamics — counter-based random numbers (method.md §7): a draw is a
// pure function of (seed, bubble id, step), so results do not depend on the
// order of bubbles, on decomposition or on restarts.
#pragma once

#include <cstdint>

namespace froth {

/// SplitMix64's finaliser: a bijection with full avalanche.
inline std::uint64_t splitMixFinalise(std::uint64_t z)
{
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

/// SplitMix64's increment (the golden ratio's 64 bits).
constexpr std::uint64_t splitMixIncrement = 0x9E3779B97F4A7C15ull;

/// One SplitMix64 step from the state z: a well-mixed 64-bit hash of z.
inline std::uint64_t mix64(std::uint64_t z) { return splitMixFinalise(z + splitMixIncrement); }

/// Uniform in (0, 1) from the key (seed, id, step).
inline double uniform01(std::uint64_t seed, std::uint64_t id, std::uint64_t step)
{
    const std::uint64_t h = mix64(mix64(mix64(seed) ^ id) ^ step);
    return (double(h >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

} // namespace froth
