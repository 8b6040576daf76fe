// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth — the foam as a surface mesh: clipped icospheres and film polygons.
#include <froth/FoamSurface.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace froth {

namespace {

typedef Eigen::Vector3d Vec3;
typedef std::array<std::int32_t, 3> Triangle;

constexpr int kMaxLevel = 6;

// The unit icosphere of a level: the icosahedron, each triangle split in
// four `level` times, new vertices pushed out onto the sphere.
struct UnitSphere
{
    std::vector<Vec3> points;
    std::vector<Triangle> triangles; // counter-clockwise from outside
};

UnitSphere icosahedron()
{
    const double p = (1.0 + std::sqrt(5.0)) / 2.0;
    UnitSphere s;
    s.points = {{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0}, {0, -1, p}, {0, 1, p},
                {0, -1, -p}, {0, 1, -p}, {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}};
    for (Vec3& q : s.points) q.normalize();
    s.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                   {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                   {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (Triangle& t : s.triangles)
    {
        const Vec3 &a = s.points[t[0]], &b = s.points[t[1]], &c = s.points[t[2]];
        if ((b - a).cross(c - a).dot(a + b + c) < 0.0) std::swap(t[1], t[2]);
    }
    return s;
}

UnitSphere subdivide(const UnitSphere& s)
{
    UnitSphere out;
    out.points = s.points;
    std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> mid;
    auto midpoint = [&](std::int32_t a, std::int32_t b) {
        const auto key = std::make_pair(std::min(a, b), std::max(a, b));
        const auto it = mid.find(key);
        if (it != mid.end()) return it->second;
        const std::int32_t k = std::int32_t(out.points.size());
        out.points.push_back((s.points[a] + s.points[b]).normalized());
        mid.emplace(key, k);
        return k;
    };
    for (const Triangle& t : s.triangles)
    {
        const std::int32_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
        out.triangles.push_back({t[0], ab, ca});
        out.triangles.push_back({ab, t[1], bc});
        out.triangles.push_back({ca, bc, t[2]});
        out.triangles.push_back({ab, bc, ca});
    }
    return out;
}

// The power plane of a neighbour in the bubble's frame (origin at its
// centre): points q with q·n = a; the bubble keeps q·n <= a.
struct Plane
{
    Vec3 n;
    double a;
};

// A vertex of a clipped triangle: its position in the bubble's frame, the
// icosphere vertex it is (-1: a cut), and the planes it lies on (up to two;
// -2 in the second slot: three or more, left where it is).
struct Corner
{
    Vec3 q;
    std::int32_t vertex;
    std::int32_t on[2];
};

// The same cut of the same edge, reached from either of its triangles,
// must give the same bits: interpolate from a fixed end point.
bool before(const Corner& u, const Corner& v)
{
    if (u.vertex >= 0 && v.vertex >= 0) return u.vertex < v.vertex;
    return std::lexicographical_compare(u.q.data(), u.q.data() + 3, v.q.data(), v.q.data() + 3);
}

Corner cut(const Corner& p, const Corner& q, double sp, double sq, std::int32_t plane)
{
    const bool pFirst = before(p, q);
    const Corner& u = pFirst ? p : q;
    const Corner& v = pFirst ? q : p;
    const double su = pFirst ? sp : sq, sv = pFirst ? sq : sp;
    Corner c;
    c.q = u.q + (su / (su - sv)) * (v.q - u.q);
    c.vertex = -1;
    // The planes of the edge (those both ends lie on), and this one.
    std::int32_t shared[2] = {-1, -1}, nShared = 0;
    for (const std::int32_t a : u.on)
        if (a >= 0 && (a == v.on[0] || a == v.on[1])) shared[nShared++] = a;
    if (nShared == 0) c.on[0] = plane, c.on[1] = -1;
    else if (nShared == 1) c.on[0] = shared[0], c.on[1] = plane;
    else c.on[0] = shared[0], c.on[1] = -2; // on three planes: left where it is
    return c;
}

// Onto the sphere |q| = r, staying on the plane(s) the corner lies on.
Vec3 snap(const Corner& c, const std::vector<Plane>& planes, double r)
{
    if (c.on[0] < 0 || c.on[1] == -2) return c.q;
    if (c.on[1] < 0)
    {
        const Plane& p = planes[c.on[0]];
        const Vec3 centre = p.a * p.n;
        Vec3 w = c.q - centre;
        w -= w.dot(p.n) * p.n;
        const double len = w.norm();
        const double rho = std::sqrt(std::max(r * r - p.a * p.a, 0.0));
        return len > 0.0 ? Vec3(centre + (rho / len) * w) : c.q;
    }
    // Along the line of the two planes.
    Vec3 t = planes[c.on[0]].n.cross(planes[c.on[1]].n);
    const double len = t.norm();
    if (!(len > 1e-12)) return c.q;
    t /= len;
    const double b = c.q.dot(t), disc = b * b - (c.q.squaredNorm() - r * r);
    if (disc < 0.0) return c.q;
    const double s1 = -b + std::sqrt(disc), s2 = -b - std::sqrt(disc);
    return c.q + (std::abs(s1) < std::abs(s2) ? s1 : s2) * t;
}

// Cut points of one bubble by their bits: open addressing, cleared in O(1)
// per bubble by a generation stamp (a few hundred cuts a bubble).
class CutTable
{
public:
    void clear(std::size_t expect)
    {
        std::size_t cap = 64;
        while (cap < 2 * expect) cap *= 2;
        if (cap > slots_.size()) slots_.assign(cap, Slot());
        ++generation_;
        count_ = 0;
    }
    // The point stored for key, or -1 with slot reserved: set(found, id).
    std::int32_t find(const Vec3& q, std::size_t& slot) const
    {
        std::uint64_t k[3];
        std::memcpy(k, q.data(), sizeof k);
        std::uint64_t h = 1469598103934665603ull;
        for (const std::uint64_t v : k) h = (h ^ v) * 1099511628211ull;
        const std::size_t mask = slots_.size() - 1;
        for (slot = std::size_t(h ^ (h >> 29)) & mask;; slot = (slot + 1) & mask)
        {
            const Slot& e = slots_[slot];
            if (e.generation != generation_) return -1;
            if (std::memcmp(e.key, k, sizeof k) == 0) return e.id;
        }
    }
    void set(std::size_t slot, const Vec3& q, std::int32_t id)
    {
        Slot& e = slots_[slot];
        std::memcpy(e.key, q.data(), sizeof e.key);
        e.id = id;
        e.generation = generation_;
        if (2 * ++count_ > slots_.size()) grow();
    }

private:
    struct Slot
    {
        std::uint64_t key[3];
        std::int32_t id = -1;
        std::uint32_t generation = 0;
    };

    void grow()
    {
        std::vector<Slot> old(2 * slots_.size());
        old.swap(slots_);
        const std::size_t n = count_;
        for (const Slot& e : old)
            if (e.generation == generation_)
            {
                Vec3 q;
                std::memcpy(q.data(), e.key, sizeof e.key);
                std::size_t slot;
                find(q, slot);
                slots_[slot] = e;
            }
        count_ = n;
    }

    std::vector<Slot> slots_;
    std::uint32_t generation_ = 0;
    std::size_t count_ = 0;
};

// One bubble's outer surface, appended to out.
class CapBuilder
{
public:
    explicit CapBuilder(FoamSurface& out) : out_(out) {}

    void add(std::int32_t bubble, const Vec3& x, double r, const std::vector<Plane>& planes, const UnitSphere& sphere)
    {
        const std::size_t nv = sphere.points.size();
        positions_.resize(nv);
        for (std::size_t k = 0; k < nv; ++k) positions_[k] = r * sphere.points[k];
        // The planes each vertex lies beyond, by vertex (CSR).
        beyond_.clear();
        for (std::size_t p = 0; p < planes.size(); ++p)
            for (std::size_t k = 0; k < nv; ++k)
                if (positions_[k].dot(planes[p].n) > planes[p].a) beyond_.push_back({std::int32_t(k), std::int32_t(p)});
        // By vertex, planes ascending.
        std::sort(beyond_.begin(), beyond_.end());
        firstBeyond_.assign(nv + 1, 0);
        for (const auto& b : beyond_) ++firstBeyond_[std::size_t(b.first) + 1];
        for (std::size_t k = 0; k < nv; ++k) firstBeyond_[k + 1] += firstBeyond_[k];
        pointOf_.assign(nv, -1);
        cuts_.clear(beyond_.size() * 2);
        x_ = x;
        r_ = r;
        bubble_ = bubble;
        for (const Triangle& t : sphere.triangles)
        {
            auto beyond = [&](std::int32_t v) { return firstBeyond_[std::size_t(v) + 1] > firstBeyond_[std::size_t(v)]; };
            if (!beyond(t[0]) && !beyond(t[1]) && !beyond(t[2]))
            {
                emit({original(t[0]), original(t[1]), original(t[2])});
                continue;
            }
            // Only planes that a corner lies beyond cut the triangle (it is
            // convex); the same planes in the same order on both sides of an
            // edge give the same cuts.
            cutting_.clear();
            for (int v = 0; v < 3; ++v)
                for (std::int32_t b = firstBeyond_[std::size_t(t[v])]; b < firstBeyond_[std::size_t(t[v]) + 1]; ++b)
                    cutting_.push_back(beyond_[std::size_t(b)].second);
            std::sort(cutting_.begin(), cutting_.end());
            // A plane that all three corners lie beyond takes the whole
            // triangle (inside the foam, most of them).
            bool gone = false;
            for (std::size_t a = 0; a + 2 < cutting_.size() && !gone; ++a) gone = cutting_[a] == cutting_[a + 2];
            if (gone) continue;
            cutting_.erase(std::unique(cutting_.begin(), cutting_.end()), cutting_.end());
            poly_.clear();
            for (int v = 0; v < 3; ++v) poly_.push_back({positions_[t[v]], t[v], {-1, -1}});
            for (std::size_t a = 0; a < cutting_.size() && !poly_.empty(); ++a) clip(planes[cutting_[a]], cutting_[a]);
            if (poly_.size() < 3) continue;
            ids_.clear();
            for (const Corner& c : poly_) ids_.push_back(c.vertex >= 0 ? original(c.vertex) : cutPoint(c, planes));
            for (std::size_t k = 1; k + 1 < ids_.size(); ++k) emit({ids_[0], ids_[k], ids_[k + 1]});
        }
    }

private:
    void clip(const Plane& p, std::int32_t plane)
    {
        bool any = false;
        polySide_.resize(poly_.size());
        for (std::size_t k = 0; k < poly_.size(); ++k)
        {
            polySide_[k] = poly_[k].q.dot(p.n) - p.a;
            any = any || polySide_[k] > 0.0;
        }
        if (!any) return;
        next_.clear();
        const std::size_t m = poly_.size();
        for (std::size_t k = 0; k < m; ++k)
        {
            const std::size_t l = (k + 1) % m;
            const double sk = polySide_[k], sl = polySide_[l];
            if (sk <= 0.0) next_.push_back(poly_[k]);
            if ((sk <= 0.0) != (sl <= 0.0))
            {
                next_.push_back(cut(poly_[k], poly_[l], sk, sl, plane));
            }
        }
        poly_.swap(next_);
    }

    std::int32_t original(std::int32_t v)
    {
        if (pointOf_[v] < 0) pointOf_[v] = push(positions_[v]);
        return pointOf_[v];
    }

    std::int32_t cutPoint(const Corner& c, const std::vector<Plane>& planes)
    {
        std::size_t slot;
        const std::int32_t found = cuts_.find(c.q, slot);
        if (found >= 0) return found;
        const std::int32_t id = push(snap(c, planes, r_));
        cuts_.set(slot, c.q, id);
        return id;
    }

    std::int32_t push(const Vec3& q)
    {
        const std::size_t k = out_.numPoints();
        if (k >= std::size_t(INT32_MAX)) throw std::invalid_argument("froth::foamSurface: more than 2^31 points");
        for (int c = 0; c < 3; ++c) out_.xyz.push_back(x_[c] + q[c]);
        return std::int32_t(k);
    }

    void emit(const Triangle& t)
    {
        out_.index.insert(out_.index.end(), t.begin(), t.end());
        out_.offsets.push_back(std::int64_t(out_.index.size()));
        out_.bubble.push_back(bubble_);
        out_.other.push_back(-1);
    }

    FoamSurface& out_;
    Vec3 x_;
    double r_ = 0.0;
    std::int32_t bubble_ = -1;
    std::vector<Vec3> positions_;
    std::vector<std::int32_t> pointOf_, ids_;
    std::vector<Corner> poly_, next_;
    std::vector<std::pair<std::int32_t, std::int32_t>> beyond_; // (vertex, plane it lies beyond)
    std::vector<std::int32_t> firstBeyond_, cutting_;
    std::vector<double> polySide_;
    CutTable cuts_;
};

} // namespace

FoamSurface foamSurface(const PowerDiagram& pd, const std::vector<Eigen::Vector3d>& centres,
                        const std::vector<double>& radii, const SurfaceOptions& options)
{
    const std::size_t n = centres.size();
    if (radii.size() != n) throw std::invalid_argument("froth::foamSurface: centres and radii differ in size");
    if (pd.numBubbles() != n)
        throw std::invalid_argument("froth::foamSurface: the power diagram has " + std::to_string(pd.numBubbles()) +
                                    " bubbles, not " + std::to_string(n));
    if (!options.levels.empty() && options.levels.size() != n)
        throw std::invalid_argument("froth::foamSurface: levels has " + std::to_string(options.levels.size()) +
                                    " entries for " + std::to_string(n) + " bubbles");
    auto levelOf = [&](std::size_t i) { return options.levels.empty() ? options.level : options.levels[i]; };
    int maxLevel = options.level;
    for (const int l : options.levels) maxLevel = std::max(maxLevel, l);
    for (std::size_t i = 0; i < (options.levels.empty() ? 1 : n); ++i)
        if (levelOf(i) < 0 || levelOf(i) > kMaxLevel)
            throw std::invalid_argument("froth::foamSurface: level " + std::to_string(levelOf(i)) +
                                        " is not in 0 .. " + std::to_string(kMaxLevel));
    if (!(options.filmTolerance >= 0.0) || !std::isfinite(options.filmTolerance))
        throw std::invalid_argument("froth::foamSurface: filmTolerance must be >= 0 and finite");

    std::vector<UnitSphere> spheres{icosahedron()};
    while (int(spheres.size()) <= maxLevel) spheres.push_back(subdivide(spheres.back()));

    // Neighbours of each bubble: every Delaunay edge (a power plane that
    // cuts the sphere belongs to one; contacts or not).
    std::vector<std::int64_t> start(n + 1, 0);
    for (const auto* list : {&pd.contacts(), &pd.weakNeighbours()})
        for (const BubblePair& e : *list)
        {
            ++start[e.i + 1];
            ++start[e.j + 1];
        }
    for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
    std::vector<std::int32_t> adjacent(static_cast<std::size_t>(start[n]));
    std::vector<std::int64_t> fill(start.begin(), start.end() - 1);
    for (const auto* list : {&pd.contacts(), &pd.weakNeighbours()})
        for (const BubblePair& e : *list)
        {
            adjacent[std::size_t(fill[e.i]++)] = e.j;
            adjacent[std::size_t(fill[e.j]++)] = e.i;
        }
    std::vector<std::uint8_t> hidden(n, 0);
    for (const std::int32_t h : pd.hidden()) hidden[h] = 1;

    FoamSurface out;
    std::size_t expect = 0;
    for (std::size_t i = 0; i < n; ++i) expect += spheres[levelOf(i)].triangles.size();
    out.bubble.reserve(expect);
    out.other.reserve(expect);
    out.offsets.reserve(expect + pd.contacts().size() + 1);
    out.index.reserve(3 * expect);

    CapBuilder caps(out);
    std::vector<Plane> planes;
    for (std::size_t i = 0; i < n; ++i)
    {
        const double r = radii[i];
        if (hidden[i] || !(r > 0.0)) continue;
        planes.clear();
        bool covered = false;
        for (std::int64_t k = start[i]; k < start[i + 1]; ++k)
        {
            const std::int32_t j = adjacent[std::size_t(k)];
            const Vec3 d = centres[j] - centres[i];
            const double L2 = d.squaredNorm();
            if (!(L2 > 0.0)) continue;
            const double L = std::sqrt(L2);
            const double a = (L2 + r * r - radii[j] * radii[j]) / (2.0 * L);
            if (a >= r) continue; // misses the sphere
            if (a <= -r)
            {
                covered = true; // the whole sphere lies in ball j
                break;
            }
            planes.push_back({d / L, a});
        }
        if (covered) continue;
        caps.add(std::int32_t(i), centres[i], r, planes, spheres[levelOf(i)]);
    }

    // Films: their arcs as fine as the icospheres' edges on a mean bubble.
    double tol = options.filmTolerance;
    if (tol == 0.0 && n > 0)
    {
        double sum = 0.0;
        for (std::size_t i = 0; i < n; ++i)
            sum += radii[i] * (1.0 - std::cos(0.5 * 1.1071487177940904 / double(1 << levelOf(i))));
        tol = sum / double(n);
    }
    const FilmPolygons films = pd.filmPolygons(tol);
    const std::vector<BubblePair>& contacts = pd.contacts();
    for (std::size_t k = 0; k < contacts.size(); ++k)
    {
        const std::int64_t b = films.offsets[k], e = films.offsets[k + 1];
        if (e - b < 3) continue;
        for (std::int64_t p = b; p < e; ++p)
        {
            const std::size_t id = out.numPoints();
            if (id >= std::size_t(INT32_MAX)) throw std::invalid_argument("froth::foamSurface: more than 2^31 points");
            out.xyz.insert(out.xyz.end(), films.xyz.begin() + 3 * p, films.xyz.begin() + 3 * p + 3);
            out.index.push_back(std::int32_t(id));
        }
        out.offsets.push_back(std::int64_t(out.index.size()));
        out.bubble.push_back(contacts[k].i);
        out.other.push_back(contacts[k].j);
    }
    return out;
}

double faceArea(const FoamSurface& s, std::size_t k)
{
    const std::int64_t b = s.offsets[k], e = s.offsets[k + 1];
    auto point = [&](std::int64_t p) { return Eigen::Map<const Vec3>(s.xyz.data() + 3 * std::size_t(s.index[p])); };
    Vec3 sum = Vec3::Zero();
    for (std::int64_t p = b + 1; p + 1 < e; ++p) sum += (point(p) - point(b)).cross(point(p + 1) - point(b));
    return 0.5 * sum.norm();
}

namespace {

// Binary output through a buffer: one ostream::write per megabyte.
class Binary
{
public:
    explicit Binary(std::ostream& os) : os_(os) { buf_.reserve(size_t(1) << 20); }
    ~Binary() { flush(); }
    template <class T>
    void put(T v)
    {
        char bytes[sizeof(T)];
        std::memcpy(bytes, &v, sizeof(T)); // little-endian hosts only (x86-64, aarch64)
        buf_.insert(buf_.end(), bytes, bytes + sizeof(T));
        if (buf_.size() >= (size_t(1) << 20)) flush();
    }
    void flush()
    {
        os_.write(buf_.data(), std::streamsize(buf_.size()));
        buf_.clear();
    }

private:
    std::ostream& os_;
    std::vector<char> buf_;
};

} // namespace

void writePly(std::ostream& os, const FoamSurface& s, const std::vector<std::int64_t>& ids)
{
    // PLY's vertex lists count in a uchar: a longer film goes as a fan of
    // pieces of up to 255 corners.
    constexpr std::int64_t maxCorners = 255;
    auto pieces = [&](std::size_t k) {
        const std::int64_t m = s.offsets[k + 1] - s.offsets[k];
        return m <= maxCorners ? std::int64_t(1) : (m - 2 + maxCorners - 3) / (maxCorners - 2);
    };
    const std::size_t np = s.numPoints(), nf = s.numFaces();
    std::size_t nPly = 0;
    for (std::size_t k = 0; k < nf; ++k) nPly += std::size_t(pieces(k));
    os << "ply\nformat binary_little_endian 1.0\ncomment froth foam surface: outer surfaces (film 0) and films (film 1)\n"
       << "element vertex " << np << "\nproperty float x\nproperty float y\nproperty float z\n"
       << "element face " << nPly << "\nproperty list uchar int vertex_indices\n"
       << "property int bubble\nproperty int other\nproperty uchar film\nend_header\n";
    auto id = [&](std::int32_t b) -> std::int32_t {
        if (b < 0) return -1;
        return ids.empty() ? b : std::int32_t(ids[std::size_t(b)]);
    };
    Binary out(os);
    for (std::size_t p = 0; p < np; ++p)
        for (int c = 0; c < 3; ++c) out.put(float(s.xyz[3 * p + c]));
    for (std::size_t k = 0; k < nf; ++k)
    {
        const std::int64_t b = s.offsets[k], e = s.offsets[k + 1];
        auto face = [&](std::int64_t first, std::int64_t last) { // corners b, first .. last - 1
            out.put(std::uint8_t(last - first + (first == b ? 0 : 1)));
            if (first != b) out.put(s.index[b]);
            for (std::int64_t p = first; p < last; ++p) out.put(s.index[p]);
            out.put(id(s.bubble[k]));
            out.put(id(s.other[k]));
            out.put(std::uint8_t(s.isFilm(k) ? 1 : 0));
        };
        if (e - b <= maxCorners)
            face(b, e);
        else
            for (std::int64_t f = b + 1; f + 1 < e; f += maxCorners - 2)
                face(f, std::min(e, f + maxCorners - 1));
    }
}

} // namespace froth
