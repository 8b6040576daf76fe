// froth — the Delaunay edges, gathered from the tetrahedra.
//
// CGAL has no edge objects; an edge is seen once from every cell around it.
// Each vertex (by its scratch index seq) owns the edges to vertices of larger
// seq, in a small inline table with an overflow map for rare high degrees.
// Slots carry flags that the cells around an edge OR together.
#pragma once

#include <cstdint>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <unordered_map>
#include <vector>

namespace froth {

class EdgeTable
{
public:
    static constexpr int width = 12;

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
        overflowNbr_.clear();
        overflowFlags_.clear();
        overflow_.clear();
    }

    /// Slot of edge (s, t), created if absent; s != t.
    std::int64_t slot(std::int32_t s, std::int32_t t)
    {
        if (s > t) std::swap(s, t);
        Row& row = rows_[s];
        const int c = row.count;
#if defined(__SSE2__)
        // Branch-free search of the row (the match position is unpredictable).
        const __m128i key = _mm_set1_epi32(t);
        const __m128i* p = reinterpret_cast<const __m128i*>(row.nbr);
        const unsigned m0 = unsigned(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(_mm_load_si128(p), key))));
        const unsigned m1 = unsigned(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(_mm_load_si128(p + 1), key))));
        const unsigned m2 = unsigned(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(_mm_load_si128(p + 2), key))));
        const unsigned hit = (m0 | (m1 << 4) | (m2 << 8)) & ((1u << c) - 1u);
        if (hit) return std::int64_t(s) * width + __builtin_ctz(hit);
#else
        for (int k = 0; k < c; ++k)
            if (row.nbr[k] == t) return std::int64_t(s) * width + k;
#endif
        if (c < width)
        {
            row.nbr[c] = t;
            row.count = std::uint8_t(c + 1);
            return std::int64_t(s) * width + c;
        }
        return overflowSlot(s, t);
    }

    void prefetch(std::int32_t s) const { __builtin_prefetch(&rows_[s]); }

    std::uint8_t& flags(std::int64_t slot)
    {
        const std::int64_t inl = std::int64_t(n_) * width;
        return slot < inl ? rows_[slot / width].flags[slot % width] : overflowFlags_[slot - inl];
    }

    std::uint8_t flags(std::int64_t slot) const
    {
        const std::int64_t inl = std::int64_t(n_) * width;
        return slot < inl ? rows_[slot / width].flags[slot % width] : overflowFlags_[slot - inl];
    }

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
            const Row& row = rows_[s];
            for (int k = 0; k < row.count; ++k) f(std::int32_t(s), row.nbr[k], std::int64_t(s) * width + k);
            if (row.count >= width)
            {
                auto it = overflow_.find(std::int32_t(s));
                if (it == overflow_.end()) continue;
                for (std::int32_t o : it->second)
                    f(std::int32_t(s), overflowNbr_[o], std::int64_t(n_) * width + o);
            }
        }
    }

    std::size_t numSlots() const { return n_ * width + overflowNbr_.size(); }

private:
    std::int64_t overflowSlot(std::int32_t s, std::int32_t t)
    {
        std::vector<std::int32_t>& list = overflow_[s];
        for (std::int32_t o : list)
            if (overflowNbr_[o] == t) return std::int64_t(n_) * width + o;
        const std::int32_t o = std::int32_t(overflowNbr_.size());
        overflowNbr_.push_back(t);
        overflowFlags_.push_back(0);
        list.push_back(o);
        return std::int64_t(n_) * width + o;
    }

    // One cache line per vertex: count, flags, neighbours.
    struct alignas(64) Row
    {
        std::uint8_t count = 0; // == width: row full, the rest is in the overflow
        std::uint8_t flags[width] = {};
        alignas(16) std::int32_t nbr[width];
    };
    static_assert(sizeof(Row) == 64, "EdgeTable::Row should fill one cache line");

    std::size_t n_ = 0;
    std::vector<Row> rows_;
    std::vector<std::int32_t> overflowNbr_;
    std::vector<std::uint8_t> overflowFlags_;
    std::unordered_map<std::int32_t, std::vector<std::int32_t>> overflow_;
};

} // namespace froth
