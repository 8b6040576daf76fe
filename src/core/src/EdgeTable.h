// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth — the Delaunay edges, gathered from the tetrahedra.
//
// CGAL has no edge objects; an edge is seen once from every cell around it.
// Each vertex (by its scratch index seq) owns the edges to vertices of larger
// seq, in a row of one cache line; the rare vertex that owns more edges than
// a row holds continues in further rows, chained.  Slots carry flags that
// the cells around an edge OR together.
#pragma once

#include <cstdint>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <vector>

namespace froth {

class EdgeTable
{
public:
    static constexpr int width = 11;

    enum Flag : std::uint8_t
    {
        inCell = 1,     // some tetrahedron around the edge is in the alpha complex
        inTriangle = 2, // some triangle around the edge is in the alpha complex
        attached = 4    // the edge's orthocentre lies outside its power face
    };

    void reset(std::size_t numVertices)
    {
        n_ = numVertices;
        rows_.assign(n_, Row());
    }

    void prefetch(std::int32_t s) const { __builtin_prefetch(&rows_[s]); }

    /// Slot of edge (s, t), created if absent; s != t.
    std::int64_t slot(std::int32_t s, std::int32_t t)
    {
        if (s > t) std::swap(s, t);
        std::int64_t r = s;
        for (;;)
        {
            Row& row = rows_[r];
            const int c = row.count;
#if defined(__SSE2__)
            // Branch-free search of the row (the match position is unpredictable).
            const __m128i key = _mm_set1_epi32(t);
            const __m128i* p = reinterpret_cast<const __m128i*>(row.nbr);
            const unsigned m0 = unsigned(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(_mm_load_si128(p), key))));
            const unsigned m1 =
                unsigned(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(_mm_load_si128(p + 1), key))));
            const unsigned m2 =
                unsigned(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(_mm_load_si128(p + 2), key))));
            const unsigned hit = (m0 | (m1 << 4) | (m2 << 8)) & ((1u << c) - 1u);
            if (hit) return r * width + __builtin_ctz(hit);
#else
            for (int k = 0; k < c; ++k)
                if (row.nbr[k] == t) return r * width + k;
#endif
            if (c < width)
            {
                row.nbr[c] = t;
                row.count = std::uint8_t(c + 1);
                return r * width + c;
            }
            if (row.next == 0)
            {
                const std::int32_t next = std::int32_t(rows_.size());
                row.next = next;
                rows_.emplace_back(); // may move the rows: `row` is not used again
                r = next;
                continue;
            }
            r = row.next;
        }
    }

    std::uint8_t& flags(std::int64_t slot) { return rows_[slot / width].flags[slot % width]; }
    std::uint8_t flags(std::int64_t slot) const { return rows_[slot / width].flags[slot % width]; }

    /// Adds the edges of another table (same vertices), OR-ing the flags.
    void mergeFrom(const EdgeTable& other)
    {
        other.forEach([&](std::int32_t s, std::int32_t t, std::int64_t o) { flags(slot(s, t)) |= other.flags(o); });
    }

    /// Calls f(s, t, slot) for every edge.
    template <class F>
    void forEach(F&& f) const
    {
        for (std::size_t s = 0; s < n_; ++s)
        {
            std::int64_t r = std::int64_t(s);
            do
            {
                const Row& row = rows_[r];
                for (int k = 0; k < row.count; ++k) f(std::int32_t(s), row.nbr[k], r * width + k);
                r = row.next;
            } while (r != 0);
        }
    }

    std::size_t numSlots() const { return rows_.size() * width; }

private:
    // One cache line: count, flags, the next row of the chain (0: none; row
    // 0 is never a continuation), neighbours (the 12th lane of the search
    // reads `pad`, masked off by count).
    struct alignas(64) Row
    {
        std::uint8_t count = 0;
        std::uint8_t flags[width] = {};
        std::int32_t next = 0;
        alignas(16) std::int32_t nbr[width] = {};
        std::int32_t pad = 0;
    };
    static_assert(sizeof(Row) == 64, "EdgeTable::Row should fill one cache line");

    std::size_t n_ = 0;
    std::vector<Row> rows_;
};

} // namespace froth
