// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// frothFuzz — the geometry core on random and adversarial sets of balls.
//
//   frothFuzz [--seconds S] [--cases C] [--seed N] [--case-seconds T] [--max-bubbles N] [--json FILE]
//             [--allow KIND,KIND...] [--only CATEGORY,CATEGORY...]
//   (--cases: stop after C cases, so that a test covers the same cases on a
//   fast and a slow machine)
//   frothFuzz --replay CATEGORY SEED [--dump]  (one case, its failures in full;
//                                               --dump: its balls, x y z r a line, and
//                                               after "update" those update() gets)
//
// Categories (round robin until --seconds are spent or --cases run):
//   random          dense overlapping balls, radii over a 5x range
//   coincident      some centres repeated exactly, equal or other radii
//   nearCoincident  centres repeated up to 1e-16 .. 1e-6 radii apart
//   coplanar        on z = const, or on a tilted plane (flat up to round-off)
//   collinear       on an axis, or on a tilted line
//   radiusSpread    radii over up to 1e6, small balls on the big ones' spheres
//   huge            a set scaled by up to 1e150 and/or moved by up to 1e300
//   tiny            a set scaled by down to 1e-300
//   nested          balls inside balls: concentric, internally tangent, chains
//   lattice         cubic and square lattices, touching or overlapping
//   zeroRadius      some or all radii 0
//   nonFinite       NaN, +-Inf or a negative radius in build() or update():
//                   must throw std::invalid_argument (froth::InvalidInput's base)
//   ballGeometry    the orthoscheme closed forms (BallGeometry.h) on random legs
//
// Each case runs in a child process under alarm(--case-seconds): a crash or
// a hang is a failure of its own, and the next case runs.  A valid set must
// either be rejected with std::invalid_argument (out of the documented
// range) or give finite results that agree with independent references:
//   contacts  CGAL Fixed_alpha_shape_3 at alpha 0 (dimension 3), or a brute
//             force (dimension < 3): the power face of (i, j) clipped in its
//             plane by every other ball's constraint, and its distance to the
//             lens centre against the lens radius.  A disagreement counts as
//             "ambiguous" (not a failure) when that brute force, with every
//             constraint loosened and tightened by 1e-10 of its terms, says
//             both (a tangency or a degenerate face decided by round-off).
//   volumes   Monte Carlo per ball: points uniform in B_i, the fraction with
//             pow_i below every other power (long double), against
//             vol(B_i ∩ P_i) / vol(B_i) within 6 binomial sigma + 3/M;
//   films     0 <= area <= lens disk, and the area and the polygon's exact
//             area (filmPolygons) against Monte Carlo in the lens disk
//             (plus 1e-9 of pi r^2: a tangency's disk is all round-off);
//   hidden    volume 0, in no pair; sum of volumes <= sum of balls;
//   update    update() of the same balls moved (1e-3 and 0.3 radii) gives
//             a fresh build's contacts (ambiguous ones aside) and volumes
//             (within 1e-7 of the ball: round-off of nearly cancelling pieces).
// The references take the weights as froth does, r^2 rounded to double, and
// sum power differences so that nearly coincident centres do not cancel.
// One JSON object per category and a summary are printed (and written to
// --json); the exit status is 1 if any case failed, unless every failure is
// of a kind --allow names (known and open: they are still counted and
// printed, as "allowed").
#include <froth/BallGeometry.h>
#include <froth/PowerDiagram.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Fixed_alpha_shape_3.h>
#include <CGAL/Fixed_alpha_shape_cell_base_3.h>
#include <CGAL/Fixed_alpha_shape_vertex_base_3.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

typedef long double Real;
typedef std::mt19937_64 Rng;
typedef std::set<std::pair<int, int>> PairSet;

const char* const categories[] = {"random",    "coincident", "nearCoincident", "coplanar", "collinear",
                                  "radiusSpread", "huge",    "tiny",           "nested",   "lattice",
                                  "zeroRadius", "nonFinite", "ballGeometry"};
const int nCategories = int(sizeof(categories) / sizeof(categories[0]));

int maxBubbles = 60;
bool verbose = false, dump = false;

struct Balls
{
    std::vector<double> x, y, z, r;
    std::size_t size() const { return r.size(); }
    void add(double px, double py, double pz, double pr)
    {
        x.push_back(px);
        y.push_back(py);
        z.push_back(pz);
        r.push_back(pr);
    }
};

// What a case found: counts and the first few messages.
struct Outcome
{
    long pairs = 0, ambiguous = 0, samples = 0, rejected = 0, failures = 0;
    std::string kind, message;
    void fail(const std::string& k, const std::string& m)
    {
        if (failures++ == 0)
        {
            kind = k;
            message = m;
        }
        if (verbose) std::fprintf(stderr, "  FAIL %s: %s\n", k.c_str(), m.c_str());
    }
};

double uniform(Rng& g, double a, double b) { return std::uniform_real_distribution<double>(a, b)(g); }
int uniformInt(Rng& g, int a, int b) { return std::uniform_int_distribution<int>(a, b)(g); }
double logUniform(Rng& g, double a, double b) { return std::exp(uniform(g, std::log(a), std::log(b))); }

void unitVector(Rng& g, double u[3])
{
    std::normal_distribution<double> n;
    double s;
    do
    {
        u[0] = n(g), u[1] = n(g), u[2] = n(g);
        s = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    } while (s < 1e-3);
    for (int k = 0; k < 3; ++k) u[k] /= s;
}

// Dense random balls in a cube, radii in [r0, 5 r0].
Balls randomBalls(Rng& g, int n, double r0 = 1.0)
{
    Balls b;
    const double L = 1.6 * r0 * std::cbrt(double(n)) + r0;
    for (int i = 0; i < n; ++i) b.add(uniform(g, 0, L), uniform(g, 0, L), uniform(g, 0, L), r0 * uniform(g, 0.5, 2.5));
    return b;
}

Balls generate(const std::string& cat, Rng& g)
{
    const int n = uniformInt(g, 1, maxBubbles);
    if (cat == "random") return randomBalls(g, uniformInt(g, 1, maxBubbles), logUniform(g, 1e-3, 1e3));
    if (cat == "coincident" || cat == "nearCoincident")
    {
        Balls b = randomBalls(g, std::max(2, n / 2));
        const int extra = n - int(b.size()) + 1;
        for (int e = 0; e < extra; ++e)
        {
            const int k = uniformInt(g, 0, int(b.size()) - 1);
            double px = b.x[k], py = b.y[k], pz = b.z[k], pr = b.r[k];
            if (cat == "nearCoincident")
            {
                double u[3];
                unitVector(g, u);
                const double d = pr * std::pow(10.0, uniform(g, -16, -6));
                px += d * u[0], py += d * u[1], pz += d * u[2];
                if (uniformInt(g, 0, 1)) pr *= 1.0 + std::pow(10.0, uniform(g, -16, -8));
            }
            else if (uniformInt(g, 0, 2) == 0)
                pr *= uniform(g, 0.5, 1.5);
            b.add(px, py, pz, pr);
        }
        return b;
    }
    if (cat == "coplanar" || cat == "collinear")
    {
        Balls b;
        const bool tilted = uniformInt(g, 0, 1);
        double u[3] = {1, 0, 0}, v[3] = {0, 1, 0}, o[3] = {0, 0, uniform(g, -3, 3)};
        if (tilted)
        {
            unitVector(g, u);
            unitVector(g, v);
            for (int k = 0; k < 3; ++k) o[k] = uniform(g, -10, 10);
        }
        const double L = 2.0 * std::sqrt(double(n)) + 1;
        for (int i = 0; i < n; ++i)
        {
            const double s = uniform(g, 0, L), t = cat == "coplanar" ? uniform(g, 0, L) : 0.0;
            b.add(o[0] + s * u[0] + t * v[0], o[1] + s * u[1] + t * v[1], o[2] + s * u[2] + t * v[2],
                  uniform(g, 0.5, 2.0));
        }
        // Sometimes one ball off the plane or line: a flat 3D set.
        if (uniformInt(g, 0, 3) == 0) b.add(o[0], o[1], o[2] + std::pow(10.0, uniform(g, -12, 0)), 1.0);
        return b;
    }
    if (cat == "radiusSpread")
    {
        Balls b;
        const double spread = std::pow(10.0, uniform(g, 1, 6));
        const int big = uniformInt(g, 1, 4);
        for (int i = 0; i < big; ++i)
            b.add(uniform(g, -spread, spread), uniform(g, -spread, spread), uniform(g, -spread, spread),
                  spread * uniform(g, 0.8, 1.5));
        for (int i = big; i < n; ++i)
        {
            const double rs = logUniform(g, 1.0, spread);
            if (uniformInt(g, 0, 1))
            {
                // On a big one's sphere, inside, straddling or just outside.
                const int k = uniformInt(g, 0, big - 1);
                double u[3];
                unitVector(g, u);
                const double d = b.r[k] + rs * uniform(g, -1.5, 1.5);
                b.add(b.x[k] + d * u[0], b.y[k] + d * u[1], b.z[k] + d * u[2], rs);
            }
            else
                b.add(uniform(g, -spread, spread), uniform(g, -spread, spread), uniform(g, -spread, spread), rs);
        }
        return b;
    }
    if (cat == "huge" || cat == "tiny")
    {
        const std::string base[] = {"random", "coplanar", "nested", "radiusSpread"};
        Balls b = generate(base[uniformInt(g, 0, 3)], g);
        double s = cat == "huge" ? std::pow(10.0, uniform(g, 0, 150)) : std::pow(10.0, uniform(g, -300, 0));
        double o = 0;
        if (cat == "huge" && uniformInt(g, 0, 1))
        {
            o = std::pow(10.0, uniform(g, 0, 300));
            if (uniformInt(g, 0, 1)) s = 1;
        }
        for (std::size_t i = 0; i < b.size(); ++i)
        {
            b.x[i] = b.x[i] * s + o;
            b.y[i] = b.y[i] * s - o;
            b.z[i] = b.z[i] * s + 0.5 * o;
            b.r[i] *= s;
        }
        return b;
    }
    if (cat == "nested")
    {
        Balls b;
        while (int(b.size()) < n)
        {
            const double R = uniform(g, 1, 3);
            const double cx = uniform(g, 0, 10), cy = uniform(g, 0, 10), cz = uniform(g, 0, 10);
            b.add(cx, cy, cz, R);
            double rr = R, px = cx, py = cy, pz = cz;
            for (int k = uniformInt(g, 1, 4); k > 0 && int(b.size()) < n; --k)
            {
                const int mode = uniformInt(g, 0, 2);
                const double rs = rr * uniform(g, 0.1, 0.95);
                double u[3];
                unitVector(g, u);
                // 0: concentric, 1: internally tangent, 2: strictly inside.
                const double d = mode == 0 ? 0.0 : mode == 1 ? rr - rs : (rr - rs) * uniform(g, 0, 0.99);
                px += d * u[0], py += d * u[1], pz += d * u[2];
                rr = rs;
                b.add(px, py, pz, rr);
            }
        }
        return b;
    }
    if (cat == "lattice")
    {
        Balls b;
        const bool planar = uniformInt(g, 0, 2) == 0;
        const int m = planar ? std::max(2, int(std::sqrt(double(n)))) : std::max(2, int(std::cbrt(double(n))));
        const double r = 1.0, h = uniformInt(g, 0, 1) ? 2.0 : uniform(g, 1.0, 2.0);
        for (int i = 0; i < m; ++i)
            for (int j = 0; j < m; ++j)
                for (int k = 0; k < (planar ? 1 : m); ++k) b.add(i * h, j * h, k * h, r);
        return b;
    }
    if (cat == "zeroRadius")
    {
        Balls b = randomBalls(g, n);
        const bool all = uniformInt(g, 0, 3) == 0;
        for (std::size_t i = 0; i < b.size(); ++i)
            if (all || uniformInt(g, 0, 2) == 0) b.r[i] = 0.0;
        return b;
    }
    throw std::logic_error("unknown category " + cat);
}

// ---------------------------------------------------------------------------
// References

PairSet alphaShapeContacts(const Balls& b, const std::vector<int>& rep)
{
    typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
    typedef CGAL::Regular_triangulation_vertex_base_3<K> Rvb;
    typedef CGAL::Fixed_alpha_shape_vertex_base_3<K, Rvb> Avb;
    typedef CGAL::Triangulation_vertex_base_with_info_3<int, K, Avb> Vb;
    typedef CGAL::Regular_triangulation_cell_base_3<K> Rcb;
    typedef CGAL::Fixed_alpha_shape_cell_base_3<K, Rcb> Cb;
    typedef CGAL::Triangulation_data_structure_3<Vb, Cb> Tds;
    typedef CGAL::Regular_triangulation_3<K, Tds> Rt;
    typedef CGAL::Fixed_alpha_shape_3<Rt> Fas;

    std::vector<std::pair<K::Weighted_point_3, int>> pts;
    for (std::size_t i = 0; i < b.size(); ++i)
        pts.emplace_back(K::Weighted_point_3(K::Point_3(b.x[i], b.y[i], b.z[i]), b.r[i] * b.r[i]), int(i));
    Rt rt(pts.begin(), pts.end());
    Fas as(rt, 0.0);
    PairSet s;
    for (auto e = as.finite_edges_begin(); e != as.finite_edges_end(); ++e)
    {
        if (as.classify(*e) == Fas::EXTERIOR) continue;
        const int i = rep[e->first->vertex(e->second)->info()], j = rep[e->first->vertex(e->third)->info()];
        s.insert({std::min(i, j), std::max(i, j)});
    }
    return s;
}

// The weight of ball k as froth and CGAL take it: r_k^2 rounded to double.
// The references use it too: centres 1e-16 radii apart have a bisector that
// half an ulp of r^2 moves by a radius, so only the same weights can agree.
Real weight(const Balls& b, int k) { return Real(b.r[k] * b.r[k]); }

// pow_k(p) - pow_i(p) for p relative to x_i: |e|^2 - 2 p.e + (w_i - w_k),
// e = x_k - x_i, summed so that nearly coincident centres do not cancel.
Real powerGap(const Balls& b, int i, int k, const Real* p)
{
    const Real e[3] = {Real(b.x[k]) - b.x[i], Real(b.y[k]) - b.y[i], Real(b.z[k]) - b.z[i]};
    return e[0] * (e[0] - 2 * p[0]) + e[1] * (e[1] - 2 * p[1]) + e[2] * (e[2] - 2 * p[2]) + (weight(b, i) - weight(b, k));
}

// Brute-force film test of the pair (i, j): the power face in the plane of
// the pair, clipped by every other ball's constraint pow_i <= pow_k, against
// the lens disk.  slack > 0 loosens every constraint by slack times the size
// of its terms, slack < 0 tightens it.  Coordinates relative to x_i, in long
// double.
bool bruteContact(const Balls& b, int i, int j, Real slack)
{
    const Real wi = weight(b, i), wj = weight(b, j);
    const Real d[3] = {Real(b.x[j]) - b.x[i], Real(b.y[j]) - b.y[i], Real(b.z[j]) - b.z[i]};
    const Real D2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    if (!(D2 > 0)) return false; // coincident centres: one is hidden, or a duplicate
    const Real D = std::sqrt(D2);
    const Real u[3] = {d[0] / D, d[1] / D, d[2] / D};
    const Real a = (D2 + (wi - wj)) / (2 * D);
    const Real rho2 = wi - a * a + slack * (D2 + wi + wj);
    if (rho2 < 0) return false;
    // e1, e2: an orthonormal basis of the plane.
    Real t[3] = {1, 0, 0};
    if (std::fabs(u[0]) > 0.6) t[0] = 0, t[1] = 1;
    Real e1[3] = {u[1] * t[2] - u[2] * t[1], u[2] * t[0] - u[0] * t[2], u[0] * t[1] - u[1] * t[0]};
    const Real n1 = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
    for (int k = 0; k < 3; ++k) e1[k] /= n1;
    const Real e2[3] = {u[1] * e1[2] - u[2] * e1[1], u[2] * e1[0] - u[0] * e1[2], u[0] * e1[1] - u[1] * e1[0]};
    const Real L = std::sqrt(rho2) * 4 + 1e-300L;
    std::vector<std::pair<Real, Real>> poly = {{-L, -L}, {L, -L}, {L, L}, {-L, L}}, next;
    for (std::size_t k = 0; k < b.size() && !poly.empty(); ++k)
    {
        if (int(k) == i || int(k) == j) continue;
        const Real e[3] = {Real(b.x[k]) - b.x[i], Real(b.y[k]) - b.y[i], Real(b.z[k]) - b.z[i]};
        const Real wk = weight(b, int(k));
        const Real ee = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
        // 2 (c + s e1 + t e2).e <= |e|^2 - w_k + w_i, c = a u.
        const Real A = 2 * (e1[0] * e[0] + e1[1] * e[1] + e1[2] * e[2]);
        const Real B = 2 * (e2[0] * e[0] + e2[1] * e[1] + e2[2] * e[2]);
        const Real ce = 2 * a * (u[0] * e[0] + u[1] * e[1] + u[2] * e[2]);
        const Real C = ee + (wi - wk) - ce + slack * (ee + wk + wi + std::fabs(ce));
        next.clear();
        for (std::size_t m = 0; m < poly.size(); ++m)
        {
            const auto& p = poly[m];
            const auto& q = poly[(m + 1) % poly.size()];
            const Real fp = A * p.first + B * p.second - C, fq = A * q.first + B * q.second - C;
            if (fp <= 0) next.push_back(p);
            if ((fp < 0 && fq > 0) || (fp > 0 && fq < 0))
            {
                const Real s = fp / (fp - fq);
                next.push_back({p.first + s * (q.first - p.first), p.second + s * (q.second - p.second)});
            }
        }
        poly.swap(next);
    }
    if (poly.empty()) return false;
    // Squared distance of the lens centre (the origin here) from the polygon.
    bool inside = true;
    Real best = std::numeric_limits<Real>::infinity();
    for (std::size_t m = 0; m < poly.size(); ++m)
    {
        const auto& p = poly[m];
        const auto& q = poly[(m + 1) % poly.size()];
        const Real ex = q.first - p.first, ey = q.second - p.second;
        if (ex * (-p.second) - ey * (-p.first) < 0) inside = false;
        const Real ll = ex * ex + ey * ey;
        Real s = ll > 0 ? -(p.first * ex + p.second * ey) / ll : 0;
        s = std::min(Real(1), std::max(Real(0), s));
        const Real qx = p.first + s * ex, qy = p.second + s * ey;
        best = std::min(best, qx * qx + qy * qy);
    }
    const Real dist2 = inside ? 0 : best;
    return dist2 <= rho2;
}

// ---------------------------------------------------------------------------
// One valid set against the references.

std::string str(const Balls& b, int i)
{
    char s[200];
    std::snprintf(s, sizeof s, "%d (%.17g %.17g %.17g; %.17g)", i, b.x[i], b.y[i], b.z[i], b.r[i]);
    return s;
}

std::string num(double v)
{
    char s[40];
    std::snprintf(s, sizeof s, "%.17g", v);
    return s;
}

bool sameBall(const Balls& b, int i, int k)
{
    return b.x[i] == b.x[k] && b.y[i] == b.y[k] && b.z[i] == b.z[k] && b.r[i] == b.r[k];
}

// rep[i]: the least index of the balls equal to i (exact duplicates).
std::vector<int> representatives(const Balls& b)
{
    std::map<std::vector<double>, int> first;
    std::vector<int> rep(b.size());
    for (std::size_t i = 0; i < b.size(); ++i)
        rep[i] = first.emplace(std::vector<double>{b.x[i], b.y[i], b.z[i], b.r[i]}, int(i)).first->second;
    return rep;
}

PairSet contactSet(const froth::PowerDiagram& pd, const std::vector<int>& rep)
{
    PairSet s;
    for (const froth::BubblePair& p : pd.contacts())
    {
        const int i = rep[p.i], j = rep[p.j];
        s.insert({std::min(i, j), std::max(i, j)});
    }
    return s;
}

// Contacts of pd against the reference set; mismatches decided by the brute force.
void compareContacts(const Balls& b, const PairSet& got, const PairSet& ref, const char* what, Outcome& o)
{
    std::vector<std::pair<int, int>> diff;
    std::set_symmetric_difference(got.begin(), got.end(), ref.begin(), ref.end(), std::back_inserter(diff));
    o.pairs += long(ref.size());
    for (const auto& p : diff)
    {
        const bool loose = bruteContact(b, p.first, p.second, 1e-10L);
        const bool tight = bruteContact(b, p.first, p.second, -1e-10L);
        if (loose != tight)
        {
            ++o.ambiguous;
            continue;
        }
        const bool inGot = got.count(p);
        o.fail("contacts", std::string(what) + (inGot ? ": extra contact " : ": missing contact ") + str(b, p.first) +
                               " - " + str(b, p.second) + (loose == inGot ? " (brute force agrees with froth)" : ""));
    }
}

bool finiteResults(const froth::PowerDiagram& pd, Outcome& o)
{
    for (std::size_t i = 0; i < pd.volumes().size(); ++i)
        if (!std::isfinite(pd.volumes()[i]))
        {
            o.fail("nonFinite", "volume of bubble " + std::to_string(i) + " = " + std::to_string(pd.volumes()[i]));
            return false;
        }
    for (std::size_t k = 0; k < pd.filmAreas().size(); ++k)
        if (!std::isfinite(pd.filmAreas()[k]))
        {
            o.fail("nonFinite", "film area of contact " + std::to_string(k));
            return false;
        }
    return true;
}

void checkValid(const Balls& b, Rng& g, Outcome& o)
{
    const std::size_t n = b.size();
    froth::PowerDiagram pd;
    try
    {
        pd.build(n, b.x.data(), b.y.data(), b.z.data(), b.r.data());
    }
    catch (const std::invalid_argument&)
    {
        ++o.rejected;
        return;
    }
    pd.computeContactsAndVolumes();
    pd.computeFilmAreas();
    if (verbose)
        std::fprintf(stderr, "  %zu balls, dimension %d, %zu contacts, %zu hidden\n", n, pd.dimension(),
                     pd.contacts().size(), pd.hidden().size());
    if (!finiteResults(pd, o)) return;
    const std::vector<int> rep = representatives(b);

    // Hidden bubbles, duplicates.
    std::vector<char> hidden(n, 0);
    for (int h : pd.hidden()) hidden[h] = 1;
    for (int h : pd.hidden())
        if (pd.volumes()[h] != 0.0) o.fail("hidden", "hidden bubble " + str(b, h) + " has a volume");
    for (const froth::BubblePair& p : pd.contacts())
        if (hidden[p.i] || hidden[p.j]) o.fail("hidden", "hidden bubble in a contact");
    for (const froth::BubblePair& p : pd.duplicates())
        if (!sameBall(b, p.i, p.j)) o.fail("hidden", "duplicate pair of different balls " + str(b, p.i) + ", " + str(b, p.j));

    // Contacts.
    const PairSet got = contactSet(pd, rep);
    if (pd.dimension() == 3)
    {
        const PairSet alpha = alphaShapeContacts(b, rep);
        compareContacts(b, got, alpha, "alpha shape", o);
        // The brute force itself against the alpha shape (it decides the
        // ambiguous pairs above and is the reference below dimension 3).
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = i + 1; j < n; ++j)
            {
                if (rep[i] != int(i) || rep[j] != int(j)) continue;
                const bool loose = bruteContact(b, int(i), int(j), 1e-10L), tight = bruteContact(b, int(i), int(j), -1e-10L);
                if (loose == tight && loose != bool(alpha.count({int(i), int(j)})))
                    o.fail("reference", "brute force and alpha shape differ on " + str(b, int(i)) + " - " + str(b, int(j)));
            }
    }
    else
    {
        PairSet ref;
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = i + 1; j < n; ++j)
                if (rep[i] == int(i) && rep[j] == int(j) && bruteContact(b, int(i), int(j), 0)) ref.insert({int(i), int(j)});
        compareContacts(b, got, ref, "brute force (dimension < 3)", o);
    }

    // Films: within the lens disk, and against Monte Carlo in the disk (the
    // share of its points where i and j have less power than every other
    // ball); the polygons' exact areas likewise.
    double rMin = 1e300;
    for (double r : b.r)
        if (r > 0) rMin = std::min(rMin, r);
    const froth::FilmPolygons fp = pd.filmPolygons(1e-3 * rMin);
    const int MF = 1000;
    for (std::size_t k = 0; k < pd.contacts().size(); ++k)
    {
        const int i = pd.contacts()[k].i, j = pd.contacts()[k].j;
        const Real d[3] = {Real(b.x[j]) - b.x[i], Real(b.y[j]) - b.y[i], Real(b.z[j]) - b.z[i]};
        const Real D2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2], D = std::sqrt(D2), ri = b.r[i], rj = b.r[j];
        const Real a = (D2 + (weight(b, i) - weight(b, j))) / (2 * D);
        const Real rho2 = std::max(Real(0), weight(b, i) - a * a);
        const double disk = double(froth::pi * rho2);
        const double A = pd.filmAreas()[k];
        const double tolA = 1e-9 * froth::pi * double(std::max(ri, rj) * std::max(ri, rj)) + 1e-300;
        if (!(A >= -tolA && A <= disk + tolA))
        {
            o.fail("films", "film " + str(b, i) + " - " + str(b, j) + " area " + num(A) + " outside [0, " +
                                num(disk) + "]");
            continue;
        }
        if (!(D2 > 0) || !(rho2 > 0)) continue;
        // Points uniform in the disk: c + rho sqrt(s) (cos t e1 + sin t e2).
        const Real u[3] = {d[0] / D, d[1] / D, d[2] / D};
        Real t[3] = {1, 0, 0};
        if (std::fabs(u[0]) > 0.6) t[0] = 0, t[1] = 1;
        Real e1[3] = {u[1] * t[2] - u[2] * t[1], u[2] * t[0] - u[0] * t[2], u[0] * t[1] - u[1] * t[0]};
        const Real n1 = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
        for (int c = 0; c < 3; ++c) e1[c] /= n1;
        const Real e2[3] = {u[1] * e1[2] - u[2] * e1[1], u[2] * e1[0] - u[0] * e1[2], u[0] * e1[1] - u[1] * e1[0]};
        const Real rho = std::sqrt(rho2);
        int in = 0;
        for (int s = 0; s < MF; ++s)
        {
            const Real q = rho * std::sqrt(Real(uniform(g, 0, 1))), th = uniform(g, 0, 2 * froth::pi);
            Real p[3];
            for (int c = 0; c < 3; ++c) p[c] = a * u[c] + q * (std::cos(th) * e1[c] + std::sin(th) * e2[c]);
            bool least = true;
            for (std::size_t m = 0; m < n && least; ++m)
            {
                if (rep[m] == rep[i] || rep[m] == rep[j]) continue;
                if (powerGap(b, i, int(m), p) < 0) least = false;
            }
            in += least;
        }
        o.samples += MF;
        const double f = double(in) / MF;
        // Plus tolA: the disk's rho^2 = w_i - a^2 is known to round-off of
        // r^2 only, all of a tangency's disk (nested balls touching inside).
        auto off = [&](double area) {
            const double pr = std::min(1.0, std::max(0.0, area / disk));
            return std::fabs(f - pr) > 6.0 * std::sqrt(pr * (1 - pr) / MF) + 3.0 / MF + tolA / disk;
        };
        const std::string where = " (dimension " + std::to_string(pd.dimension()) + ")";
        if (off(A))
            o.fail("films", "film " + str(b, i) + " - " + str(b, j) + ": area / disk " + num(A / disk) +
                                ", Monte Carlo " + num(f) + where);
        if (k < fp.area.size() && off(fp.area[k]))
            o.fail("filmPolygons", "film " + str(b, i) + " - " + str(b, j) + ": polygon area / disk " +
                                       num(fp.area[k] / disk) + ", Monte Carlo " + num(f) + where);
    }

    // Volumes against Monte Carlo, per ball.
    const int M = int(std::max<std::size_t>(400, std::min<std::size_t>(4000, 120000 / std::max<std::size_t>(n, 1))));
    double sumV = 0, sumBall = 0;
    std::normal_distribution<double> normal;
    for (std::size_t i = 0; i < n; ++i)
    {
        const double ball = 4.0 / 3.0 * froth::pi * b.r[i] * b.r[i] * b.r[i];
        sumV += pd.volumes()[i];
        sumBall += ball;
        if (!(pd.volumes()[i] >= -1e-12 * ball && pd.volumes()[i] <= ball * (1 + 1e-9) + 1e-300))
            o.fail("volumes", "bubble " + str(b, int(i)) + ": volume " + std::to_string(pd.volumes()[i]) +
                                  " outside [0, ball]");
        if (rep[i] != int(i) || b.r[i] == 0.0) continue;
        double V = 0; // the duplicates' volumes together
        for (std::size_t k = 0; k < n; ++k)
            if (rep[k] == int(i)) V += pd.volumes()[k];
        int in = 0;
        for (int s = 0; s < M; ++s)
        {
            double u[3];
            unitVector(g, u);
            const Real rad = b.r[i] * std::cbrt(uniform(g, 0, 1));
            const Real p[3] = {rad * u[0], rad * u[1], rad * u[2]}; // relative to x_i
            bool least = true;
            for (std::size_t k = 0; k < n && least; ++k)
            {
                if (rep[k] == int(i)) continue;
                if (powerGap(b, int(i), int(k), p) <= 0) least = false;
            }
            in += least;
        }
        o.samples += M;
        const double f = double(in) / M, pr = std::min(1.0, std::max(0.0, V / ball));
        const double tol = 6.0 * std::sqrt(pr * (1 - pr) / M) + 3.0 / M;
        if (std::fabs(f - pr) > tol)
        {
            char s[200];
            std::snprintf(s, sizeof s, ": vol(B ∩ P)/vol(B) = %.6g, Monte Carlo %.6g (%d samples)", pr, f, M);
            o.fail("volumes", "bubble " + str(b, int(i)) + s + (pd.dimension() < 3 ? " (dimension < 3)" : ""));
        }
    }
    if (sumV > sumBall * (1 + 1e-9)) o.fail("volumes", "sum of volumes exceeds the sum of the balls");

    // update(): the same balls moved, against a fresh build.
    if (pd.dimension() == 3 && n >= 5)
        for (double step : {1e-3, 0.3})
        {
            Balls m = b;
            for (std::size_t i = 0; i < n; ++i)
            {
                m.x[i] += step * b.r[i] * normal(g);
                m.y[i] += step * b.r[i] * normal(g);
                m.z[i] += step * b.r[i] * normal(g);
                m.r[i] *= 1 + 0.1 * step * normal(g);
                if (!(m.r[i] >= 0)) m.r[i] = 0;
            }
            if (dump)
            {
                std::printf("update\n");
                for (std::size_t i = 0; i < n; ++i) std::printf("%.17g %.17g %.17g %.17g\n", m.x[i], m.y[i], m.z[i], m.r[i]);
            }
            froth::PowerDiagram fresh;
            try
            {
                pd.update(n, m.x.data(), m.y.data(), m.z.data(), m.r.data());
                fresh.build(n, m.x.data(), m.y.data(), m.z.data(), m.r.data());
            }
            catch (const std::invalid_argument&)
            {
                ++o.rejected;
                break;
            }
            pd.computeContactsAndVolumes();
            fresh.computeContactsAndVolumes();
            if (!finiteResults(pd, o)) break;
            const std::vector<int> mrep = representatives(m);
            compareContacts(m, contactSet(pd, mrep), contactSet(fresh, mrep), "update vs build", o);
            for (std::size_t i = 0; i < n; ++i)
            {
                const double ball = 4.0 / 3.0 * froth::pi * m.r[i] * m.r[i] * m.r[i];
                if (std::fabs(pd.volumes()[i] - fresh.volumes()[i]) > 1e-7 * ball + 1e-300)
                {
                    o.fail("update", "volume of " + str(m, int(i)) + ": update " + num(pd.volumes()[i]) +
                                         ", build " + num(fresh.volumes()[i]));
                    break;
                }
            }
        }
}

// NaN, Inf or a negative radius must be refused by build() and update().
void checkInvalid(Rng& g, Outcome& o)
{
    Balls b = randomBalls(g, uniformInt(g, 1, maxBubbles));
    const double bad[] = {std::nan(""), froth::inf, -froth::inf, -1.0, -1e-300};
    const int k = uniformInt(g, 0, int(b.size()) - 1), field = uniformInt(g, 0, 3);
    const double v = bad[uniformInt(g, field == 3 ? 0 : 0, field == 3 ? 4 : 2)];
    Balls c = b;
    (field == 0 ? c.x : field == 1 ? c.y : field == 2 ? c.z : c.r)[k] = v;
    froth::PowerDiagram pd;
    const bool viaUpdate = uniformInt(g, 0, 1);
    try
    {
        if (viaUpdate) pd.build(b.size(), b.x.data(), b.y.data(), b.z.data(), b.r.data());
        if (viaUpdate)
            pd.update(c.size(), c.x.data(), c.y.data(), c.z.data(), c.r.data());
        else
            pd.build(c.size(), c.x.data(), c.y.data(), c.z.data(), c.r.data());
        o.fail("notRejected", std::string(viaUpdate ? "update" : "build") + " accepted " + str(c, k));
    }
    catch (const std::invalid_argument&)
    {
        ++o.rejected;
    }
    // The diagram is usable after the refusal.
    pd.build(b.size(), b.x.data(), b.y.data(), b.z.data(), b.r.data());
    pd.computeContactsAndVolumes();
    finiteResults(pd, o);
}

// The orthoscheme closed forms against Monte Carlo in the orthoscheme.
void checkBallGeometry(Rng& g, Outcome& o)
{
    auto leg = [&](bool allowInf) {
        const int m = uniformInt(g, 0, 9);
        if (m == 0) return 0.0;
        if (m == 1 && allowInf) return froth::inf;
        if (m == 2) return std::pow(10.0, uniform(g, -12, -3));
        if (m == 3) return std::pow(10.0, uniform(g, 3, 12));
        return uniform(g, 0, 2);
    };
    const double r = uniformInt(g, 0, 5) == 0 ? std::pow(10.0, uniform(g, -100, 100)) : uniform(g, 0, 2);
    const double a = leg(false), bb = leg(true), h = std::isinf(bb) ? froth::inf : leg(true);
    const froth::OrthoschemeVolume v = froth::orthoschemeVolume(a, bb, h, r);
    char s[200];
    std::snprintf(s, sizeof s, "a %.17g b %.17g h %.17g r %.17g", a, bb, h, r);
    if (!std::isfinite(v.full) || !std::isfinite(v.plane) || !std::isfinite(v.film))
    {
        o.fail("nonFinite", std::string("orthoscheme ") + s);
        return;
    }
    const double ball = 4.0 / 3.0 * froth::pi * r * r * r;
    const double box = std::isinf(h) ? froth::inf : a * bb * h / 6.0;
    const double tol = 1e-12 * ball + 1e-300;
    if (v.full < -tol || v.full > ball / 8 + tol || v.full > box * (1 + 1e-12) + 1e-300)
        o.fail("ballGeometry", std::string("orthoscheme volume out of bounds: ") + s);
    if (v.film < 0 || (std::isfinite(bb) && std::isfinite(h) && v.film > 0.5 * bb * h * (1 + 1e-12)))
        o.fail("ballGeometry", std::string("orthoscheme film out of bounds: ") + s);
    if (std::isinf(h) || !(a > 0) || !(bb > 0) || !(h > 0) || !(r > 0)) return;
    // Uniform in O: x = a u1, y = b u2, z = h u3 with u1 >= u2 >= u3 (sorted uniforms).
    const int M = 20000;
    int in = 0;
    for (int k = 0; k < M; ++k)
    {
        double u[3] = {uniform(g, 0, 1), uniform(g, 0, 1), uniform(g, 0, 1)};
        std::sort(u, u + 3);
        const Real px = Real(a) * u[2], py = Real(bb) * u[1], pz = Real(h) * u[0];
        in += px * px + py * py + pz * pz <= Real(r) * r;
    }
    o.samples += M;
    const double f = double(in) / M, pr = std::min(1.0, v.full / box);
    if (std::fabs(f - pr) > 6.0 * std::sqrt(pr * (1 - pr) / M) + 3.0 / M)
        o.fail("ballGeometry", std::string("orthoscheme volume vs Monte Carlo: ") + s + " got " +
                                   std::to_string(pr) + " of the orthoscheme, sampled " + std::to_string(f));
}

void runCase(const std::string& cat, std::uint64_t seed, Outcome& o)
{
    Rng g(seed);
    if (cat == "nonFinite")
        checkInvalid(g, o);
    else if (cat == "ballGeometry")
        checkBallGeometry(g, o);
    else
    {
        const Balls b = generate(cat, g);
        if (dump)
            for (std::size_t i = 0; i < b.size(); ++i)
                std::printf("%.17g %.17g %.17g %.17g\n", b.x[i], b.y[i], b.z[i], b.r[i]);
        checkValid(b, g, o);
    }
}

// ---------------------------------------------------------------------------
// The driver: each case in a child process under a watchdog.

struct Tally
{
    long cases = 0, pairs = 0, ambiguous = 0, samples = 0, rejected = 0, failed = 0, crashes = 0,
         hangs = 0;
    std::map<std::string, long> kinds;
    std::vector<std::string> first;
};

// Runs one case in a child; false (with o.kind set) if it crashed or hung.
void runForked(const std::string& cat, std::uint64_t seed, int caseSeconds, Outcome& o)
{
    int fd[2];
    if (pipe(fd) != 0)
    {
        std::perror("pipe");
        std::exit(2);
    }
    std::fflush(stdout);
    std::fflush(stderr);
    const pid_t pid = fork();
    if (pid == 0)
    {
        close(fd[0]);
        alarm(unsigned(caseSeconds));
        Outcome c;
        try
        {
            runCase(cat, seed, c);
        }
        catch (const std::exception& e)
        {
            c.fail("exception", e.what());
        }
        std::string line = std::to_string(c.pairs) + " " + std::to_string(c.ambiguous) + " " +
                           std::to_string(c.samples) + " " + std::to_string(c.rejected) + " " +
                           std::to_string(c.failures) + " " + (c.kind.empty() ? "-" : c.kind) + " " + c.message;
        if (write(fd[1], line.data(), line.size()) < 0) _exit(3);
        close(fd[1]);
        _exit(0);
    }
    close(fd[1]);
    std::string text;
    char buf[4096];
    ssize_t k;
    while ((k = read(fd[0], buf, sizeof buf)) > 0) text.append(buf, std::size_t(k));
    close(fd[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFSIGNALED(status))
    {
        const int sig = WTERMSIG(status);
        o.failures = 1;
        o.kind = sig == SIGALRM ? "hang" : "crash";
        o.message = std::string("signal ") + strsignal(sig);
        return;
    }
    char kind[64] = "-";
    int used = 0;
    if (std::sscanf(text.c_str(), "%ld %ld %ld %ld %ld %63s %n", &o.pairs, &o.ambiguous, &o.samples, &o.rejected,
                    &o.failures, kind, &used) < 6)
    {
        o.failures = 1;
        o.kind = "crash";
        o.message = "no result from the case (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
        return;
    }
    o.kind = kind;
    o.message = text.substr(std::size_t(used));
}

std::string jsonEscape(const std::string& s)
{
    std::string e;
    for (char c : s)
    {
        if (c == '"' || c == '\\') e += '\\';
        if (c == '\n') { e += "\\n"; continue; }
        e += c;
    }
    return e;
}

[[noreturn]] void usage(const std::string& error)
{
    std::fprintf(stderr,
                 "frothFuzz: %s\n"
                 "usage: frothFuzz [--seconds S] [--cases C] [--seed N] [--case-seconds T] [--max-bubbles N] [--json FILE]\n"
                 "                 [--allow KIND,KIND...] [--only CATEGORY,CATEGORY...]\n"
                 "       frothFuzz --replay CATEGORY SEED [--dump]\n",
                 error.c_str());
    std::exit(2);
}

} // namespace

int main(int argc, char** argv)
{
    double seconds = 45;
    long maxCases = -1;
    std::uint64_t seed = 1;
    int caseSeconds = 20;
    std::string json, replayCat, allow, only;
    std::uint64_t replaySeed = 0;
    for (int a = 1; a < argc; ++a)
    {
        const std::string o = argv[a];
        auto value = [&]() -> std::string {
            if (a + 1 >= argc) usage("option " + o + " needs a value");
            return argv[++a];
        };
        if (o == "--seconds") seconds = std::atof(value().c_str());
        else if (o == "--cases") maxCases = std::atol(value().c_str());
        else if (o == "--seed") seed = std::strtoull(value().c_str(), nullptr, 10);
        else if (o == "--case-seconds") caseSeconds = std::atoi(value().c_str());
        else if (o == "--max-bubbles") maxBubbles = std::max(1, std::atoi(value().c_str()));
        else if (o == "--json") json = value();
        else if (o == "--allow") allow = "," + value() + ",";
        else if (o == "--only") only = "," + value() + ",";
        else if (o == "--dump") dump = true;
        else if (o == "--replay")
        {
            replayCat = value();
            replaySeed = std::strtoull(value().c_str(), nullptr, 10);
        }
        else if (o == "-h" || o == "--help") usage("the geometry core on random and adversarial inputs");
        else usage("unknown option " + o);
    }
    if (!replayCat.empty())
    {
        verbose = true;
        Outcome o;
        runCase(replayCat, replaySeed, o);
        std::printf("%s %llu: %ld failures, %ld pairs, %ld ambiguous, %ld rejected\n", replayCat.c_str(),
                    (unsigned long long)replaySeed, o.failures, o.pairs, o.ambiguous, o.rejected);
        return o.failures ? 1 : 0;
    }

    std::vector<Tally> tally(nCategories);
    const auto t0 = std::chrono::steady_clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    Rng seeds(seed);
    long total = 0, turn = 0, unallowed = 0;
    while (elapsed() < seconds && (maxCases < 0 || total < maxCases))
    {
        // --only skips the other categories' turns, not their seeds: a case
        // gets the same seed as in a run of every category.
        const int c = int(turn++ % nCategories);
        const std::uint64_t s = seeds();
        if (!only.empty() && only.find("," + std::string(categories[c]) + ",") == std::string::npos) continue;
        ++total;
        Outcome o;
        runForked(categories[c], s, caseSeconds, o);
        Tally& t = tally[c];
        ++t.cases;
        t.pairs += o.pairs;
        t.ambiguous += o.ambiguous;
        t.samples += o.samples;
        t.rejected += o.rejected;
        if (o.failures)
        {
            ++t.failed;
            ++t.kinds[o.kind];
            if (o.kind == "crash") ++t.crashes;
            if (o.kind == "hang") ++t.hangs;
            const bool allowed = allow.find("," + o.kind + ",") != std::string::npos;
            unallowed += !allowed;
            const std::string line = std::string(categories[c]) + " " + std::to_string(s) + " " + o.kind + ": " + o.message;
            if (t.first.size() < 3) t.first.push_back(line);
            std::fprintf(stderr, "frothFuzz: FAILED%s (replay: frothFuzz --replay %s)\n", allowed ? " (allowed)" : "",
                         line.c_str());
        }
    }

    std::string out;
    Tally all;
    for (int c = 0; c < nCategories; ++c)
    {
        const Tally& t = tally[c];
        std::string kinds;
        for (const auto& k : t.kinds) kinds += (kinds.empty() ? "" : ", ") + ("\"" + k.first + "\": " + std::to_string(k.second));
        std::string first;
        for (const auto& f : t.first) first += (first.empty() ? "\"" : ", \"") + jsonEscape(f) + "\"";
        out += "{\"category\": \"" + std::string(categories[c]) + "\", \"cases\": " + std::to_string(t.cases) +
               ", \"rejected\": " + std::to_string(t.rejected) + ", \"pairs\": " + std::to_string(t.pairs) +
               ", \"ambiguous\": " + std::to_string(t.ambiguous) + ", \"samples\": " + std::to_string(t.samples) +
               ", \"failed\": " + std::to_string(t.failed) + ", \"kinds\": {" + kinds + "}, \"first\": [" + first +
               "]}\n";
        all.cases += t.cases;
        all.rejected += t.rejected;
        all.pairs += t.pairs;
        all.ambiguous += t.ambiguous;
        all.samples += t.samples;
        all.failed += t.failed;
        all.crashes += t.crashes;
        all.hangs += t.hangs;
    }
    char summary[400];
    std::snprintf(summary, sizeof summary,
                  "{\"summary\": true, \"seconds\": %.1f, \"seed\": %llu, \"max_bubbles\": %d, \"cases\": %ld, "
                  "\"rejected\": %ld, \"pairs\": %ld, \"ambiguous\": %ld, \"samples\": %ld, \"failed\": %ld, "
                  "\"crashes\": %ld, \"hangs\": %ld}\n",
                  elapsed(), (unsigned long long)seed, maxBubbles, all.cases, all.rejected, all.pairs, all.ambiguous,
                  all.samples, all.failed, all.crashes, all.hangs);
    out += summary;
    std::fputs(out.c_str(), stdout);
    if (!json.empty())
    {
        FILE* f = std::fopen(json.c_str(), "w");
        if (!f) usage("cannot write " + json);
        std::fputs(out.c_str(), f);
        std::fclose(f);
    }
    if (all.failed)
        std::fprintf(stderr, "frothFuzz: %ld of %ld cases failed, %ld of a kind not allowed\n", all.failed, all.cases,
                     unallowed);
    return unallowed ? 1 : 0;
}
