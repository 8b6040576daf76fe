// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth — building the power diagram and keeping it across steps: the
// regular triangulation of the balls (CGAL), the numbering of its vertices,
// hidden and duplicate bubbles, and update()'s certificate and repairs.  The
// sweeps that derive contacts, volumes and films are in
// PowerDiagramSweeps.cpp.
#include <froth/PowerDiagram.h>

#include "FlipRepair.h"
#include "PowerDiagramImpl.h"
#include "Triangulation.h"

#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/spatial_sort.h>
#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

namespace froth {

PowerDiagram::PowerDiagram() : impl_(new Impl) {}
PowerDiagram::~PowerDiagram() = default;
PowerDiagram::PowerDiagram(PowerDiagram&&) noexcept = default;
PowerDiagram& PowerDiagram::operator=(PowerDiagram&&) noexcept = default;

namespace {

// The sweep multiplies up to six lengths in plain doubles (the orthocentre's
// flatness test: three squared edge lengths): lengths up to 1e50 stay
// finite, and a set that spans at least 1e-35 keeps the sixth powers of its
// (round-off limited) differences normal.
constexpr double kMaxLength = 1e50, kMinSpan = 1e-35;

void checkBubbles(std::size_t n, const double* x, const double* y, const double* z, const double* r)
{
    if (n > std::size_t(INT32_MAX)) throw std::invalid_argument("froth::PowerDiagram: too many bubbles");
    double span = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(z[i]) || !std::isfinite(r[i]) ||
            r[i] < 0.0)
            throw std::invalid_argument("froth::PowerDiagram: bubble " + std::to_string(i) +
                                        " has a non-finite centre or an invalid radius");
        const double m = std::max(std::max(std::abs(x[i]), std::abs(y[i])), std::max(std::abs(z[i]), r[i]));
        if (m > kMaxLength)
            throw std::invalid_argument("froth::PowerDiagram: bubble " + std::to_string(i) +
                                        " has a coordinate or radius beyond 1e50 (products of lengths would overflow)");
        span = std::max(span, m);
    }
    if (span > 0.0 && span < kMinSpan)
        throw std::invalid_argument("froth::PowerDiagram: every coordinate and radius is below 1e-35 in magnitude "
                                    "(products of lengths would underflow): scale the set");
}

} // namespace

void PowerDiagram::build(std::size_t n, const double* x, const double* y, const double* z, const double* r)
{
    rebuild(n, x, y, z, r, false);
}

void PowerDiagram::rebuild(std::size_t n, const double* x, const double* y, const double* z, const double* r,
                           bool lastOrder)
{
    checkBubbles(n, x, y, z, r);
    // CGAL's range insert with info sorts indices and then reads the points
    // through them, at random (a cache miss per point at 1M); sorting the
    // points with their info and inserting them in that order reads memory
    // in sequence.  Same spatial sort, same insertion, same triangulation.
    struct Item
    {
        cgal::Point p;
        double w;
        cgal::VertexInfo info;
    };
    //
    // The same bubbles a step later (lastOrder) are inserted in the order of
    // the last build: they moved by less than a radius, so that order is
    // still spatially coherent (CGAL's spatial_sort, a biased randomised
    // order along Hilbert curves), and the sort is not paid again.
    Impl& m = *impl_;
    std::vector<Item> items;
    items.reserve(n);
    // Sorted again every 32 builds all the same: over many steps a rising
    // foam moves far.
    const bool reuse = lastOrder && m.insertion.size() == n && m.reuses < 32;
    m.reuses = reuse ? m.reuses + 1 : 0;
    for (std::size_t k = 0; k < n; ++k)
    {
        const std::size_t i = reuse ? std::size_t(m.insertion[k]) : k;
        items.push_back({cgal::Point(x[i], y[i], z[i]), r[i] * r[i], cgal::VertexInfo{std::int32_t(i), -1}});
    }
    m.clearResults();
    m.rt.clear();
    m.n = n;
    if (!reuse)
    {
        auto point = [](const Item& it) -> const cgal::Point& { return it.p; };
        typedef boost::function_property_map<decltype(point), Item, const cgal::Point&> PointMap;
        CGAL::spatial_sort(items.begin(), items.end(),
                           CGAL::Spatial_sort_traits_adapter_3<cgal::K, PointMap>(PointMap(point)));
        m.insertion.resize(n);
        for (std::size_t k = 0; k < n; ++k) m.insertion[k] = items[k].info.id;
    }
    Cell_handle hint;
    for (const Item& it : items)
    {
        const Weighted_point p(it.p, it.w);
        Rt::Locate_type lt;
        int li, lj;
        const Cell_handle c = m.rt.locate(p, lt, li, lj, hint);
        const Vertex_handle v = m.rt.insert(p, lt, c, li, lj);
        if (v != Vertex_handle())
        {
            v->info() = it.info;
            hint = v->cell();
        }
        else
            hint = c;
    }
    std::vector<Item>().swap(items);

    m.remap(n, true);
    m.findDuplicates(x, y, z, r);
    m.built = true;
}

// Which hidden bubbles are exact duplicates of a kept one.
void PowerDiagram::Impl::findDuplicates(const double* x, const double* y, const double* z, const double* r)
{
    duplicates.clear();
    if (hidden.empty()) return;
    auto key = [](double a, double b, double c, double d) {
        std::uint64_t h = 1469598103934665603ull;
        for (double v : {a, b, c, d})
        {
            std::uint64_t bits;
            std::memcpy(&bits, &v, sizeof bits);
            h = (h ^ bits) * 1099511628211ull;
        }
        return h;
    };
    std::unordered_multimap<std::uint64_t, std::int32_t> byKey;
    // A bit per key hash in front of the map: most vertices are no duplicate
    // and are turned away by one bit test.
    std::vector<std::uint64_t> maybe(std::size_t(1) << 14, 0); // 2^20 bits
    auto bit = [](std::uint64_t h) { return (h >> 7) & ((std::uint64_t(1) << 20) - 1); };
    for (std::int32_t i : hidden)
    {
        const std::uint64_t h = key(x[i], y[i], z[i], r[i] * r[i]);
        byKey.emplace(h, i);
        maybe[bit(h) >> 6] |= std::uint64_t(1) << (bit(h) & 63);
    }
    for (const Vertex_handle v : vertexOfSeq)
    {
        const Weighted_point& p = v->point();
        const std::uint64_t h = key(p.x(), p.y(), p.z(), p.weight());
        if (!(maybe[bit(h) >> 6] >> (bit(h) & 63) & 1)) continue;
        auto range = byKey.equal_range(h);
        for (auto it = range.first; it != range.second; ++it)
        {
            const std::int32_t i = it->second;
            if (x[i] == p.x() && y[i] == p.y() && z[i] == p.z() && r[i] * r[i] == p.weight())
                duplicates.push_back({i, v->info().id});
        }
    }
    std::sort(duplicates.begin(), duplicates.end(),
              [](const BubblePair& a, const BubblePair& b) { return a.i < b.i; });
}

// Is the triangulation, with its vertices at their current points, still the
// regular triangulation of them?  Positively oriented finite cells, every
// facet locally regular (the mirror vertex outside the cell's power sphere)
// and a locally convex hull certify it: the lifted surface is then locally,
// hence globally, convex, so it is the lower hull of the lifted points and no
// vertex is redundant.  CGAL's own predicates (exact, perturbed as in its
// construction) decide.  `once` skips finite facets seen from the other side.
int PowerDiagram::Impl::failingFacet(Cell_handle c, bool once) const
{
    if (rt.is_infinite(c))
    {
        // The side of its hull facet's plane: the neighbours' apices (the
        // finite cell's, the adjacent hull facets' far vertices) lie inside.
        for (int k = 0; k < 4; ++k)
        {
            const Cell_handle d = c->neighbor(k);
            const Vertex_handle q = d->vertex(d->index(c));
            if (!rt.is_infinite(q) && rt.side_of_power_sphere(c, q->point(), true) == CGAL::ON_BOUNDED_SIDE)
                return k;
        }
        return regular;
    }
    const auto orientation = rt.geom_traits().orientation_3_object();
    if (orientation(c->vertex(0)->point().point(), c->vertex(1)->point().point(), c->vertex(2)->point().point(),
                    c->vertex(3)->point().point()) != CGAL::POSITIVE)
        return inverted;
    for (int k = 0; k < 4; ++k)
    {
        const Cell_handle d = c->neighbor(k);
        if (rt.is_infinite(d))
        {
            if (rt.side_of_power_sphere(d, c->vertex(k)->point(), true) == CGAL::ON_BOUNDED_SIDE) return k;
            continue;
        }
        const Vertex_handle q = d->vertex(d->index(c));
        // Once: from the side whose far vertex has the smaller bubble index.
        // Not by address: replicated foams (one per MPI rank) must take the
        // same decisions in the same order, whatever their heaps look like.
        if (once && q->info().id < c->vertex(k)->info().id) continue;
        if (rt.side_of_power_sphere(c, q->point(), true) == CGAL::ON_BOUNDED_SIDE) return k;
    }
    return regular;
}

void PowerDiagram::Impl::remap(std::size_t nBubbles, bool fresh)
{
    const std::size_t nv = rt.number_of_vertices();
    vertexOfSeq.resize(nv);
    idOfSeq.resize(nv);
    radius.resize(nv);
    seqOfBubble.assign(nBubbles, -1);
    std::int32_t s = 0;
    auto number = [&](Vertex_handle v) {
        v->info().seq = s;
        vertexOfSeq[s] = v;
        idOfSeq[s] = v->info().id;
        radius[s] = std::sqrt(v->point().weight());
        seqOfBubble[v->info().id] = s;
        ++s;
    };
    if (inputOrder)
    {
        // In the caller's order (see setInputOrder).
        std::vector<Vertex_handle> byBubble(nBubbles);
        for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v) byBubble[v->info().id] = v;
        for (const Vertex_handle v : byBubble)
            if (v != Vertex_handle()) number(v);
    }
    else
        for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v) number(v);
    // Hull facets, marked once so that sweeps need not look at neighbours.
    sweeps = 0;
    collectCells(!fresh);
    infiniteCells.clear();
    if (rt.dimension() == 3)
    {
        rt.incident_cells(rt.infinite_vertex(), std::back_inserter(infiniteCells));
        for (Cell_handle ci : infiniteCells)
        {
            const Cell_handle fc = ci->neighbor(ci->index(rt.infinite_vertex()));
            fc->info() |= 1u << (cgal::hullShift + fc->index(ci));
        }
    }
    hidden.clear();
    for (std::size_t i = 0; i < nBubbles; ++i)
        if (seqOfBubble[i] < 0) hidden.push_back(std::int32_t(i));
}

bool PowerDiagram::update(std::size_t n, const double* x, const double* y, const double* z, const double* r)
{
    return update(n, x, y, z, r, nullptr);
}

bool PowerDiagram::Impl::changeBubbles(std::size_t nNew, const std::int32_t* previous)
{
    // Which old bubble each new one is, and the reverse; a bad map is the
    // caller's error.
    std::vector<std::int32_t> next(n, -1);
    std::size_t stay = 0;
    for (std::size_t i = 0; i < nNew; ++i)
    {
        const std::int32_t k = previous[i];
        if (k < 0) continue;
        if (std::size_t(k) >= n || next[k] >= 0)
            throw std::invalid_argument("froth::PowerDiagram::update: previous indices must be distinct bubbles of the last call");
        next[k] = std::int32_t(i);
        ++stay;
    }
    // Leaving and arriving bubbles cost a removal or an insertion each
    // (about twenty vertices' share of a rebuild for a removal).
    if ((n - stay) + (nNew - stay) > std::max<std::size_t>(n / 40, 16)) return false;
    // Those that left, removed at their old points (the triangulation is
    // still the regular one of those); the others renumbered.  The new ones
    // join the hidden bubbles, which update() inserts when they show.
    std::vector<Vertex_handle> leaving;
    for (const Vertex_handle v : vertexOfSeq)
        if (next[v->info().id] < 0) leaving.push_back(v);
    for (const Vertex_handle v : leaving) rt.remove(v);
    if (rt.dimension() != 3) return false;
    for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v) v->info().id = next[v->info().id];
    n = nNew;
    insertion.clear(); // a rebuild sorts again
    remap(nNew, false);
    return true;
}

bool PowerDiagram::update(std::size_t n, const double* x, const double* y, const double* z, const double* r,
                          const std::int32_t* previous)
{
    Impl& m = *impl_;
    m.repairs = m.flips = 0;
    bool changed = false;
    if (previous && m.built && m.rt.dimension() == 3 && m.wait == 0)
    {
        bool same = n == m.n;
        for (std::size_t i = 0; same && i < n; ++i) same = previous[i] == std::int32_t(i);
        if (!same)
        {
            checkBubbles(n, x, y, z, r);
            if (!m.changeBubbles(n, previous))
            {
                rebuild(n, x, y, z, r, false);
                return false;
            }
            changed = true;
        }
    }
    // After two failed updates in a row, the next ones rebuild straight away
    // for a while (1, 2, 4 .. 16): a foam in fast motion pays no
    // certificates it will fail, one that fails now and then tries again
    // at the next step.
    if (!m.built || n != m.n || m.rt.dimension() != 3 || m.wait > 0)
    {
        if (m.wait > 0) --m.wait;
        rebuild(n, x, y, z, r, m.built && n == m.n && !previous);
        return false;
    }
    checkBubbles(n, x, y, z, r);
    m.clearResults();
    const std::size_t nv = m.vertexOfSeq.size();
    auto target = [&](std::int32_t i) { return Weighted_point(cgal::Point(x[i], y[i], z[i]), r[i] * r[i]); };
    std::vector<Weighted_point>& old = m.oldPoints;
    old.resize(nv);
    for (std::size_t s = 0; s < nv; ++s)
    {
        const Vertex_handle v = m.vertexOfSeq[s];
        old[s] = v->point();
        v->set_point(target(v->info().id));
        m.radius[s] = r[v->info().id];
    }
    // Vertices of the cells that fail go back to where they were; the cells
    // around them are checked again, until no cell fails (at worst every
    // vertex is back: the old, regular triangulation).
    std::vector<std::uint8_t>& back = m.sentBack;
    back.assign(nv, 0);
    std::vector<std::int32_t>& moved = m.moved; // seqs sent back
    moved.clear();
    std::vector<Cell_handle>& work = m.work;
    work.clear();
    auto sendBack = [&](Vertex_handle v) {
        if (m.rt.is_infinite(v)) return;
        const std::int32_t sq = v->info().seq;
        if (back[sq]) return;
        back[sq] = 1;
        v->set_point(old[sq]);
        moved.push_back(sq);
        m.rt.incident_cells(v, std::back_inserter(work));
    };
    // The vertices of a failing test: the cell's, and the mirror vertex of a
    // failing facet.
    auto fail = [&](Cell_handle c, int f) {
        for (int k = 0; k < 4; ++k) sendBack(c->vertex(k));
        if (f >= 0)
        {
            const Cell_handle d = c->neighbor(f);
            sendBack(d->vertex(d->index(c)));
        }
    };
    // Cells that are inverted or break the hull's convexity send their
    // vertices back; cells that are only not locally regular are flipped
    // (FlipRepair.h: a creeping foam flips cells in proportion to how far it
    // creeps, and a flip costs a few predicates where a reinsertion costs
    // about 20 vertices' share of a rebuild, measured ~0.12 ms against
    // 5.5 us at 100K).  Beyond 2.5 % of the vertices sent back, or when the
    // flips get stuck, a rebuild is cheaper.
    const std::size_t limit = std::max<std::size_t>(nv / 40, 16);
    std::vector<Cell_handle>& suspects = m.suspects;
    suspects.clear();
    auto triage = [&](Cell_handle c, int f) {
        if (f == Impl::regular) return;
        if (f == Impl::inverted || m.rt.is_infinite(c) || m.rt.is_infinite(c->neighbor(f))) fail(c, f);
        else suspects.push_back(c);
    };
    for (const auto* list : {&m.cells, &m.infiniteCells})
        for (auto c = list->begin(); c != list->end() && moved.size() <= limit; ++c) triage(*c, m.failingFacet(*c, true));
    while (!work.empty() && moved.size() <= limit)
    {
        const Cell_handle c = work.back();
        work.pop_back();
        triage(c, m.failingFacet(c, false));
    }
    cgal::FlipReport flipped;
    flipped.regular = true;
    if (moved.size() <= limit && !suspects.empty()) flipped = cgal::flipToRegular(m.rt, suspects, nv);
    if (moved.size() > limit || !flipped.regular)
    {
        ++m.failures;
        m.wait = m.failures >= 3 ? std::min(1 << std::min(m.failures - 3, 4), 16) : 0;
        rebuild(n, x, y, z, r, true);
        return false;
    }
    const std::size_t flips = flipped.flips;
    const bool kept = moved.empty() && flips == 0 && !changed;
    if (!moved.empty())
    {
        // The triangulation is regular again; move the vertices sent back by
        // removing them and inserting their new points (CGAL keeps it
        // regular; a point may come out hidden).
        std::vector<std::int32_t> ids(moved.size());
        for (std::size_t k = 0; k < moved.size(); ++k)
        {
            const Vertex_handle v = m.vertexOfSeq[moved[k]];
            ids[k] = v->info().id;
            m.rt.remove(v);
        }
        Cell_handle hint;
        for (const std::int32_t i : ids)
        {
            const Vertex_handle v = m.rt.insert(target(i), hint);
            if (v != Vertex_handle())
            {
                v->info().id = i;
                hint = v->cell();
            }
        }
    }
    // The hidden bubbles must stay hidden: not in conflict with the cell that
    // holds them (a vertex at the same place hides an equal or lighter one).
    // Those that come out are inserted (which can only hide others more).
    Cell_handle hint = m.cells.empty() || !kept ? m.rt.infinite_cell() : m.cells.front();
    bool inserted = false;
    std::size_t unhidden = 0;
    for (const std::int32_t i : m.hidden)
    {
        const Weighted_point p = target(i);
        Rt::Locate_type lt;
        int li, lj;
        const Cell_handle c = m.rt.locate(p, lt, li, lj, hint);
        const bool stays = lt == Rt::VERTEX ? p.weight() <= c->vertex(li)->point().weight()
                                            : m.rt.side_of_power_sphere(c, p, true) != CGAL::ON_BOUNDED_SIDE;
        hint = c;
        if (stays) continue;
        const Vertex_handle v = m.rt.insert(p, c);
        if (v != Vertex_handle())
        {
            v->info().id = i;
            hint = v->cell();
            inserted = true;
            ++unhidden;
        }
    }
    if (!kept || inserted || changed) m.remap(n, false);
    m.findDuplicates(x, y, z, r);
    m.failures = 0;
    m.repairs = moved.size() + unhidden;
    m.flips = flips;
    return true;
}

namespace {

// Centres as a structure of arrays, for the SoA entry points.
struct CentreArrays
{
    std::vector<double> x, y, z;
    CentreArrays(const std::vector<Eigen::Vector3d>& centres, const std::vector<double>& radii)
    {
        if (centres.size() != radii.size())
            throw std::invalid_argument("froth::PowerDiagram: centres and radii differ in size");
        const std::size_t n = centres.size();
        x.resize(n);
        y.resize(n);
        z.resize(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            x[i] = centres[i].x();
            y[i] = centres[i].y();
            z[i] = centres[i].z();
        }
    }
};

} // namespace

void PowerDiagram::build(const std::vector<Eigen::Vector3d>& centres, const std::vector<double>& radii)
{
    const CentreArrays c(centres, radii);
    build(radii.size(), c.x.data(), c.y.data(), c.z.data(), radii.data());
}

bool PowerDiagram::update(const std::vector<Eigen::Vector3d>& centres, const std::vector<double>& radii)
{
    const CentreArrays c(centres, radii);
    return update(radii.size(), c.x.data(), c.y.data(), c.z.data(), radii.data());
}

bool PowerDiagram::update(const std::vector<Eigen::Vector3d>& centres, const std::vector<double>& radii,
                          const std::vector<std::int32_t>& previous)
{
    if (previous.size() != radii.size())
        throw std::invalid_argument("froth::PowerDiagram::update: one previous index per bubble");
    const CentreArrays c(centres, radii);
    return update(radii.size(), c.x.data(), c.y.data(), c.z.data(), radii.data(), previous.data());
}

void PowerDiagram::forgetFailures() { impl_->failures = impl_->wait = 0; }
void PowerDiagram::setThreads(int threads) { impl_->threads = std::max(1, std::min(threads, 2)); }
void PowerDiagram::setInputOrder(bool inputOrder) { impl_->inputOrder = inputOrder; }

std::size_t PowerDiagram::lastRepairs() const { return impl_->repairs; }
std::size_t PowerDiagram::lastFlips() const { return impl_->flips; }
std::size_t PowerDiagram::numBubbles() const { return impl_->n; }
int PowerDiagram::dimension() const { return impl_->rt.dimension(); }
const std::vector<std::int32_t>& PowerDiagram::hidden() const { return impl_->hidden; }
const std::vector<BubblePair>& PowerDiagram::duplicates() const { return impl_->duplicates; }
const std::vector<BubblePair>& PowerDiagram::contacts() const { return impl_->contacts; }
const std::vector<BubblePair>& PowerDiagram::weakNeighbours() const { return impl_->weak; }
const std::vector<double>& PowerDiagram::volumes() const { return impl_->volumes; }
const std::vector<double>& PowerDiagram::filmAreas() const { return impl_->films; }

} // namespace froth
