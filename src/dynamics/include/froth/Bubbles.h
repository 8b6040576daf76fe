// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth dynamics — the bubble state, structure of arrays (method.md §1).
#pragma once

#include <vector>

#include "froth/Types.h"

namespace froth {

/// Every array has size(); index i is a position in the arrays (it changes
/// when bubbles are removed), id[i] is the bubble's identity (it never does).
struct Bubbles
{
    std::vector<BubbleId> id;
    std::vector<Vec3> x;          ///< centre [m]
    std::vector<Vec3> v;          ///< velocity [m/s]
    std::vector<Scalar> r;        ///< radius, power weight r^2 [m]
    std::vector<Scalar> V0;       ///< target (gas) volume [m^3]
    std::vector<Scalar> age;      ///< time out of the liquid [s]
    std::vector<BubbleClass> cls; ///< liquid / surface / air
    std::vector<std::uint8_t> touchedSolid; ///< has ever touched a solid
    std::vector<Hint> hint;       ///< caller's opaque hint (mesh cell)
    std::vector<Vec3> dv;         ///< last velocity change (PCG warm start)

    std::size_t size() const { return id.size(); }
    bool empty() const { return id.empty(); }
    void reserve(std::size_t n);
    void clear();
    /// Appends one bubble (no validation: see BubbleFoam::inject).
    void push(BubbleId id, const Vec3& x, const Vec3& v, Scalar r, Scalar V0, Hint hint);
    /// Appends bubble i of another set, every array (age, class, ... too).
    void append(const Bubbles& from, std::size_t i);
    /// Keeps the bubbles with keep[i] != 0, in order (all arrays together).
    void compact(const std::vector<std::uint8_t>& keep);
    /// Stores bubble order[k] at k, for every k (all arrays together; order
    /// is a permutation of 0..size()-1).
    void permute(const std::vector<std::int32_t>& order);
    /// Throws InvalidInput when the arrays differ in size or hold NaN/Inf or
    /// non-positive radii; `where` prefixes the message.
    void check(const char* where) const;
};

} // namespace froth
