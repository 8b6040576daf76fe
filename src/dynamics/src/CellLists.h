// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// A uniform grid of cells, each the head of a list of bubbles: one
// open-addressed table and flat arrays, no allocation per cell (a hash map
// of vectors spent most of a neighbour search in the allocator): the lone
// search's (LoneBubbles.cpp).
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
        head_.assign(cap, -1);
        mask_ = cap - 1;
        next_.reserve(entries);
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
        next_.push_back(head_[h]);
        member_.push_back(i);
        head_[h] = std::int32_t(member_.size() - 1);
    }
    /// f(i, j) for every two bubbles of this grid that share a cell, and for
    /// every bubble of this grid with every bubble of `with` in its cell
    /// (once per cell).
    template <class F>
    void forEachPairWith(const CellLists& with, F&& f) const
    {
        for (std::size_t h = 0; h < keys_.size(); ++h)
        {
            if (head_[h] < 0) continue;
            const std::size_t w = with.slot(keys_[h]);
            const std::int32_t other = with.keys_[w] == keys_[h] ? with.head_[w] : -1;
            for (std::int32_t m = head_[h]; m >= 0; m = next_[m])
            {
                for (std::int32_t q = next_[m]; q >= 0; q = next_[q]) f(member_[m], member_[q]);
                for (std::int32_t q = other; q >= 0; q = with.next_[q]) f(member_[m], with.member_[q]);
            }
        }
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
    std::vector<std::int32_t> head_, next_, member_;
    std::size_t mask_ = 0;
};

} // namespace froth
