// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// A uniform grid of cells, each a range of bubbles: one open-addressed
// table and flat arrays, no allocation per cell (a hash map of vectors spent
// most of a neighbour search in the allocator): the lone search's
// (LoneBubbles.cpp) and the overlaps' (OverlapGeometry.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace froth {

class CellLists
{
public:
    explicit CellLists(std::size_t entries)
    {
        std::size_t cap = 16;
        while (cap < 2 * entries) cap <<= 1;
        keys_.assign(cap, empty);
        mask_ = cap - 1;
        slotOf_.reserve(entries);
        member_.reserve(entries);
    }
    /// The key of cell (i, j, k): 21 bits each.
    static std::uint64_t key(long i, long j, long k)
    {
        return (std::uint64_t(i & 0x1FFFFF) << 42) | (std::uint64_t(j & 0x1FFFFF) << 21) | std::uint64_t(k & 0x1FFFFF);
    }
    void add(std::uint64_t key, std::int32_t i)
    {
        const std::size_t h = slot(key);
        keys_[h] = key;
        slotOf_.push_back(std::uint32_t(h));
        member_.push_back(i);
    }
    /// After the last add: each cell's members made contiguous (a counting
    /// sort by cell), latest added first, so that a cell's walk reads
    /// memory in order (lists through scattered entries stall the search
    /// on their loads).
    void finish()
    {
        // start_[h] counts up to the end of cell h, then back down to its
        // beginning as its members are placed, the first added last.
        start_.assign(keys_.size() + 1, 0);
        for (const auto h : slotOf_) ++start_[h];
        for (std::size_t h = 1; h <= keys_.size(); ++h) start_[h] += start_[h - 1];
        sorted_.resize(member_.size());
        for (std::size_t e = 0; e < member_.size(); ++e) sorted_[std::size_t(--start_[slotOf_[e]])] = member_[e];
    }
    /// f(i, j) for every two bubbles of this grid that share a cell, and for
    /// every bubble of this grid with every bubble of `with` in its cell
    /// (once per cell).  Both grids finished.
    template <class F>
    void forEachPairWith(const CellLists& with, F&& f) const
    {
        for (std::size_t h = 0; h < keys_.size(); ++h)
        {
            const std::int32_t b = start_[h], e = start_[h + 1];
            if (b == e) continue;
            const std::size_t w = with.slot(keys_[h]);
            const bool shared = with.keys_[w] == keys_[h];
            const std::int32_t ob = shared ? with.start_[w] : 0, oe = shared ? with.start_[w + 1] : 0;
            for (std::int32_t m = b; m < e; ++m)
            {
                const std::int32_t i = sorted_[std::size_t(m)];
                for (std::int32_t q = m + 1; q < e; ++q) f(i, sorted_[std::size_t(q)]);
                for (std::int32_t q = ob; q < oe; ++q) f(i, with.sorted_[std::size_t(q)]);
            }
        }
    }

    /// f(key, i, j) for every two bubbles that share a cell, once per cell.
    /// Finished.
    template <class F>
    void forEachPairInCell(F&& f) const
    {
        for (std::size_t h = 0; h < keys_.size(); ++h)
            for (std::int32_t m = start_[h]; m < start_[h + 1]; ++m)
                for (std::int32_t q = m + 1; q < start_[h + 1]; ++q)
                    f(keys_[h], sorted_[std::size_t(m)], sorted_[std::size_t(q)]);
    }

private:
    static constexpr std::uint64_t empty = ~std::uint64_t(0); // keys use 63 bits
    std::size_t slot(std::uint64_t key) const
    {
        std::size_t h = std::size_t((key * 0x9E3779B97F4A7C15ull) >> 20) & mask_;
        while (keys_[h] != empty && keys_[h] != key) h = (h + 1) & mask_;
        return h;
    }
    std::vector<std::uint64_t> keys_;
    std::vector<std::uint32_t> slotOf_;
    std::vector<std::int32_t> member_, start_, sorted_;
    std::size_t mask_ = 0;
};

} // namespace froth
