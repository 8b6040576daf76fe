// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// PowerDiagram on random dense polydisperse foams (froth/RandomFoam.h,
// radius spread 10x) against independent references:
//   contacts  == CGAL Fixed_alpha_shape_3 at alpha 0 (edges not EXTERIOR);
//   volumes   ~= Monte Carlo: points assigned to the ball of least power
//                among the balls containing them (a grid lookup; no
//                triangulation involved);
//   Σ volumes ~= Monte Carlo union of balls;
//   film area == -2 d ∂V_i/∂w_j (moving j's weight moves only that face of i).
// FROTH_TEST_FULL=1 runs larger sets with more samples.
#include <froth/Constants.h>
#include <froth/PowerDiagram.h>
#include <froth/RandomFoam.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Fixed_alpha_shape_3.h>
#include <CGAL/Fixed_alpha_shape_cell_base_3.h>
#include <CGAL/Fixed_alpha_shape_vertex_base_3.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <set>
#include <utility>
#include <vector>

using namespace froth;

namespace {

bool full()
{
    const char* e = std::getenv("FROTH_TEST_FULL");
    return e && std::string(e) == "1";
}

std::set<std::pair<int, int>> alphaShapeContacts(const RandomFoam& f)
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
    for (std::size_t i = 0; i < f.r.size(); ++i)
        pts.emplace_back(K::Weighted_point_3(K::Point_3(f.x[i], f.y[i], f.z[i]), f.r[i] * f.r[i]), int(i));
    Rt rt(pts.begin(), pts.end());
    EXPECT_EQ(rt.dimension(), 3); // classify(Edge) is undefined below dimension 3
    Fas as(rt, 0.0);
    std::set<std::pair<int, int>> s;
    for (auto e = as.finite_edges_begin(); e != as.finite_edges_end(); ++e)
    {
        // SINGULAR, REGULAR and INTERIOR edges all belong to the alpha complex.
        if (as.classify(*e) == Fas::EXTERIOR) continue;
        const int i = e->first->vertex(e->second)->info(), j = e->first->vertex(e->third)->info();
        s.insert({std::min(i, j), std::max(i, j)});
    }
    return s;
}

struct MonteCarlo
{
    std::vector<double> count; // samples owned by each bubble
    double unionCount = 0;
    double samples = 0;
    double boxVolume = 0;
};

// Samples uniform in the bounding box of the balls; each sample belongs to the
// ball of least power among the balls that contain it.
MonteCarlo monteCarlo(const RandomFoam& f, double samples, std::uint64_t seed)
{
    const std::size_t n = f.r.size();
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300}, rmax = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        const double c[3] = {f.x[i], f.y[i], f.z[i]};
        for (int k = 0; k < 3; ++k)
        {
            lo[k] = std::min(lo[k], c[k] - f.r[i]);
            hi[k] = std::max(hi[k], c[k] + f.r[i]);
        }
        rmax = std::max(rmax, f.r[i]);
    }
    int m[3];
    double h[3];
    for (int k = 0; k < 3; ++k)
    {
        m[k] = std::max(1, int((hi[k] - lo[k]) / rmax));
        h[k] = (hi[k] - lo[k]) / m[k];
    }
    std::vector<std::vector<int>> grid(std::size_t(m[0]) * m[1] * m[2]);
    auto clampCell = [&](double v, int k) { return std::min(m[k] - 1, std::max(0, int((v - lo[k]) / h[k]))); };
    for (std::size_t i = 0; i < n; ++i)
    {
        const double c[3] = {f.x[i], f.y[i], f.z[i]};
        int a[3], b[3];
        for (int k = 0; k < 3; ++k)
        {
            a[k] = clampCell(c[k] - f.r[i], k);
            b[k] = clampCell(c[k] + f.r[i], k);
        }
        for (int x = a[0]; x <= b[0]; ++x)
            for (int y = a[1]; y <= b[1]; ++y)
                for (int z = a[2]; z <= b[2]; ++z) grid[(std::size_t(x) * m[1] + y) * m[2] + z].push_back(int(i));
    }
    MonteCarlo mc;
    mc.count.assign(n, 0.0);
    mc.samples = samples;
    mc.boxVolume = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    for (double s = 0; s < samples; ++s)
    {
        const double p[3] = {lo[0] + (hi[0] - lo[0]) * uni(rng), lo[1] + (hi[1] - lo[1]) * uni(rng),
                             lo[2] + (hi[2] - lo[2]) * uni(rng)};
        const auto& cell = grid[(std::size_t(clampCell(p[0], 0)) * m[1] + clampCell(p[1], 1)) * m[2] +
                                clampCell(p[2], 2)];
        int best = -1;
        double bestPow = 0.0;
        for (int i : cell)
        {
            const double dx = p[0] - f.x[i], dy = p[1] - f.y[i], dz = p[2] - f.z[i];
            const double pw = dx * dx + dy * dy + dz * dz - f.r[i] * f.r[i];
            if (pw < bestPow)
            {
                bestPow = pw;
                best = i;
            }
        }
        if (best >= 0)
        {
            mc.count[best] += 1;
            mc.unionCount += 1;
        }
    }
    return mc;
}

RandomFoam foam(std::size_t n, std::uint64_t seed)
{
    RandomFoam f = makeRandomFoam(n, seed);
    return f;
}

} // namespace

TEST(RandomFoam, ContactsEqualAlphaShape)
{
    for (std::uint64_t seed : {1u, 2u, 3u})
    {
        const std::size_t n = full() ? 20000 : 2000;
        const RandomFoam f = foam(n, seed);
        PowerDiagram pd;
        pd.build(n, f.x.data(), f.y.data(), f.z.data(), f.r.data());
        pd.computeContacts();
        std::set<std::pair<int, int>> mine;
        for (const BubblePair& c : pd.contacts())
        {
            ASSERT_LT(c.i, c.j);
            mine.insert({c.i, c.j});
        }
        EXPECT_EQ(mine.size(), pd.contacts().size()) << "duplicate contacts";
        const std::set<std::pair<int, int>> ref = alphaShapeContacts(f);
        std::vector<std::pair<int, int>> onlyMine, onlyRef;
        std::set_difference(mine.begin(), mine.end(), ref.begin(), ref.end(), std::back_inserter(onlyMine));
        std::set_difference(ref.begin(), ref.end(), mine.begin(), mine.end(), std::back_inserter(onlyRef));
        EXPECT_TRUE(onlyMine.empty()) << onlyMine.size() << " contacts not in the alpha complex, e.g. "
                                      << (onlyMine.empty() ? -1 : onlyMine[0].first);
        EXPECT_TRUE(onlyRef.empty()) << onlyRef.size() << " alpha-complex edges missed, e.g. "
                                     << (onlyRef.empty() ? -1 : onlyRef[0].first);
        // The foam is dense: most bubbles have 6-12 contacts.
        std::vector<int> deg(n, 0);
        for (const auto& c : mine)
        {
            ++deg[c.first];
            ++deg[c.second];
        }
        const double mean = 2.0 * double(mine.size()) / double(n);
        int in612 = 0;
        for (int d : deg) in612 += (d >= 6 && d <= 12);
        std::printf("seed %d: %zu contacts, mean %.2f per bubble, %.1f%% with 6-12, %zu hidden\n", int(seed),
                    mine.size(), mean, 100.0 * in612 / n, pd.hidden().size());
        EXPECT_GT(mean, 6.0); // lowered by the box faces at this size, see RandomFoam.h
        EXPECT_LT(mean, 12.0);
        // Contacts and weak neighbours partition the Delaunay edges.
        std::set<std::pair<int, int>> weak;
        for (const BubblePair& w : pd.weakNeighbours()) weak.insert({w.i, w.j});
        for (const auto& c : mine) EXPECT_EQ(weak.count(c), 0u);
    }
}

TEST(RandomFoam, VolumesAgainstMonteCarlo)
{
    const std::size_t n = full() ? 10000 : 1000;
    const double samples = full() ? 1e8 : 1e7;
    const RandomFoam f = foam(n, 7);
    EXPECT_GE(*std::max_element(f.r.begin(), f.r.end()) / *std::min_element(f.r.begin(), f.r.end()), 10.0);
    PowerDiagram pd;
    pd.build(n, f.x.data(), f.y.data(), f.z.data(), f.r.data());
    pd.computeContactsAndVolumes();
    const std::vector<double> v = pd.volumes();
    ASSERT_EQ(v.size(), n);

    // The separate calls give the same numbers as the fused sweep.
    pd.computeVolumes();
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(pd.volumes()[i], v[i]);

    const MonteCarlo mc = monteCarlo(f, samples, 11);
    // Per bubble: the count is binomial(samples, p_i), p_i = V_i / box; a
    // deviation beyond 4 standard errors has probability 6e-5 per bubble.
    double sumZ2 = 0.0;
    int used = 0, beyond4 = 0;
    double total = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
        EXPECT_TRUE(std::isfinite(v[i]));
        EXPECT_GE(v[i], 0.0);
        EXPECT_LE(v[i], 4.0 / 3.0 * froth::pi * f.r[i] * f.r[i] * f.r[i] * (1 + 1e-12));
        total += v[i];
        const double p = v[i] / mc.boxVolume;
        if (p == 0.0)
        {
            EXPECT_EQ(mc.count[i], 0.0) << "bubble " << i << " has volume 0 but owns samples";
            continue;
        }
        const double se = std::sqrt(samples * p * (1 - p));
        const double z = (mc.count[i] - samples * p) / se;
        sumZ2 += z * z;
        ++used;
        if (std::abs(z) > 4.0)
        {
            ++beyond4;
            ADD_FAILURE() << "bubble " << i << " r " << f.r[i] << " volume " << v[i] << " MC "
                          << mc.count[i] / samples * mc.boxVolume << " z " << z;
        }
    }
    EXPECT_EQ(beyond4, 0);
    // Exact volumes make z ~ N(0,1): mean z^2 is 1 with standard deviation
    // sqrt(2/used) ~ 0.045 for 1000 bubbles; +-0.15 is > 3 sigma.  A relative
    // bias as small as ~1% on the larger bubbles would show here.
    std::printf("%d bubbles compared, mean z^2 %.3f\n", used, sumZ2 / used);
    EXPECT_NEAR(sumZ2 / used, 1.0, 0.15);
    // Σ V_i is the union of balls.
    const double pu = total / mc.boxVolume;
    const double zu = (mc.unionCount - samples * pu) / std::sqrt(samples * pu * (1 - pu));
    EXPECT_LT(std::abs(zu), 4.0) << "union " << total << " MC " << mc.unionCount / samples * mc.boxVolume;
    for (std::int32_t h : pd.hidden()) EXPECT_EQ(v[h], 0.0);
}

TEST(RandomFoam, FilmAreaIsTheVolumeDerivative)
{
    const std::size_t n = 500;
    RandomFoam f = foam(n, 5);
    PowerDiagram pd;
    pd.build(n, f.x.data(), f.y.data(), f.z.data(), f.r.data());
    pd.computeContactsAndVolumes();
    pd.computeFilmAreas();
    const std::vector<BubblePair> contacts = pd.contacts();
    const std::vector<double> films = pd.filmAreas();
    ASSERT_EQ(films.size(), contacts.size());
    for (double a : films) EXPECT_GE(a, 0.0);
    std::mt19937 rng(3);
    int checked = 0;
    for (int t = 0; t < 30; ++t)
    {
        const std::size_t k = rng() % contacts.size();
        const int i = contacts[k].i, j = contacts[k].j;
        const double d = std::sqrt((f.x[i] - f.x[j]) * (f.x[i] - f.x[j]) + (f.y[i] - f.y[j]) * (f.y[i] - f.y[j]) +
                                   (f.z[i] - f.z[j]) * (f.z[i] - f.z[j]));
        const double w = f.r[j] * f.r[j], dw = 1e-5 * w;
        double vi[2];
        for (int s = 0; s < 2; ++s)
        {
            RandomFoam g = f;
            g.r[j] = std::sqrt(w + (s == 0 ? -dw : dw));
            PowerDiagram q;
            q.build(n, g.x.data(), g.y.data(), g.z.data(), g.r.data());
            q.computeVolumes();
            vi[s] = q.volumes()[i];
        }
        // dV_i/dw_j = A_ij * da_ij/dw_j = -A_ij / (2d).  Central difference:
        // error O(dw^2) plus round-off 1e-16 V / dw; 1e-6 relative (or 1e-9
        // absolute for tiny films) is far above both.
        const double fd = -2.0 * d * (vi[1] - vi[0]) / (2.0 * dw);
        EXPECT_NEAR(films[k], fd, 1e-6 * films[k] + 1e-9) << "contact " << i << " " << j;
        ++checked;
    }
    EXPECT_EQ(checked, 30);
}

// Film polygons: built from the orthocentres around each contact edge and
// clipped by the lens disk -- an independent route to the film areas.  Both
// are exact (closed forms), so they agree to round-off (1e-9 relative covers
// the far-away points closing unbounded faces).  Every tessellated point lies
// on the power plane and inside both balls.
TEST(RandomFoam, FilmPolygonsMatchFilmAreas)
{
    const std::size_t n = 1000;
    const RandomFoam f = foam(n, 9);
    PowerDiagram pd;
    pd.build(n, f.x.data(), f.y.data(), f.z.data(), f.r.data());
    pd.computeFilmAreas();
    const double tol = 1e-3; // chord sagitta, in bubble radii (rMin = 1)
    const FilmPolygons poly = pd.filmPolygons(tol);
    ASSERT_EQ(poly.area.size(), pd.contacts().size());
    // Other sweeps leave the film areas alone.
    const std::vector<double> films = pd.filmAreas();
    pd.computeVolumes();
    EXPECT_EQ(pd.filmAreas(), films);
    ASSERT_EQ(poly.offsets.size(), pd.contacts().size() + 1);
    for (std::size_t k = 0; k < pd.contacts().size(); ++k)
    {
        EXPECT_NEAR(poly.area[k], pd.filmAreas()[k], 1e-9 * pd.filmAreas()[k] + 1e-12) << "contact " << k;
        const int i = pd.contacts()[k].i, j = pd.contacts()[k].j;
        EXPECT_GE(poly.offsets[k + 1] - poly.offsets[k], 3);
        double shoelace[3] = {0, 0, 0};
        for (std::int64_t p = poly.offsets[k]; p < poly.offsets[k + 1]; ++p)
        {
            const double* X = &poly.xyz[3 * p];
            const double pi_ = (X[0] - f.x[i]) * (X[0] - f.x[i]) + (X[1] - f.y[i]) * (X[1] - f.y[i]) +
                               (X[2] - f.z[i]) * (X[2] - f.z[i]) - f.r[i] * f.r[i];
            const double pj = (X[0] - f.x[j]) * (X[0] - f.x[j]) + (X[1] - f.y[j]) * (X[1] - f.y[j]) +
                              (X[2] - f.z[j]) * (X[2] - f.z[j]) - f.r[j] * f.r[j];
            EXPECT_NEAR(pi_, pj, 1e-9 * f.r[i] * f.r[i]); // on the power plane
            EXPECT_LE(pi_, 1e-9 * f.r[i] * f.r[i]);        // inside both balls
            const double* Y = &poly.xyz[3 * (p + 1 < poly.offsets[k + 1] ? p + 1 : poly.offsets[k])];
            shoelace[0] += X[1] * Y[2] - X[2] * Y[1];
            shoelace[1] += X[2] * Y[0] - X[0] * Y[2];
            shoelace[2] += X[0] * Y[1] - X[1] * Y[0];
        }
        // The tessellation falls short of the arcs by at most the sagitta
        // times the perimeter (2 pi r_max): a loose but failing-if-wrong bound.
        const double tessellated = 0.5 * std::sqrt(shoelace[0] * shoelace[0] + shoelace[1] * shoelace[1] +
                                                   shoelace[2] * shoelace[2]);
        EXPECT_LE(tessellated, poly.area[k] * (1 + 1e-9) + 1e-12);
        EXPECT_GE(tessellated, poly.area[k] - tol * 2.0 * froth::pi * 12.0);
    }
}

// One or two threads: the same contacts, volumes equal up to the order of the
// floating-point sums (1e-12 relative).
TEST(RandomFoam, ThreadsGiveTheSameResults)
{
    const std::size_t n = 3000;
    const RandomFoam f = foam(n, 13);
    PowerDiagram one, two;
    one.setThreads(1);
    two.setThreads(2);
    for (PowerDiagram* pd : {&one, &two})
    {
        pd->build(n, f.x.data(), f.y.data(), f.z.data(), f.r.data());
        pd->computeContactsAndVolumes();
        pd->computeContactsAndVolumes(); // a second sweep flips the visit parity
    }
    std::set<std::pair<int, int>> a, b;
    for (const BubblePair& c : one.contacts()) a.insert({c.i, c.j});
    for (const BubblePair& c : two.contacts()) b.insert({c.i, c.j});
    EXPECT_EQ(a, b);
    EXPECT_EQ(one.weakNeighbours().size(), two.weakNeighbours().size());
    for (std::size_t i = 0; i < n; ++i)
        EXPECT_NEAR(one.volumes()[i], two.volumes()[i], 1e-12 * (one.volumes()[i] + 1e-300)) << i;
}

// SI units: millimetre bubbles far from the origin.  Scaling by s and
// translating must scale volumes by s^3 and films by s^2 and keep the
// contacts; the offset costs digits (coordinates ~1e3 times the radii), so
// 1e-9 relative.
TEST(RandomFoam, ScaleAndTranslationInvariance)
{
    const std::size_t n = 1000;
    const RandomFoam f = foam(n, 17);
    RandomFoam g = f;
    const double s = 1e-4, off[3] = {0.25, -3.0, 1.5};
    for (std::size_t i = 0; i < n; ++i)
    {
        g.x[i] = off[0] + s * f.x[i];
        g.y[i] = off[1] + s * f.y[i];
        g.z[i] = off[2] + s * f.z[i];
        g.r[i] = s * f.r[i];
    }
    PowerDiagram a, b;
    a.build(n, f.x.data(), f.y.data(), f.z.data(), f.r.data());
    b.build(n, g.x.data(), g.y.data(), g.z.data(), g.r.data());
    for (PowerDiagram* pd : {&a, &b})
    {
        pd->computeContactsAndVolumes();
        pd->computeFilmAreas();
    }
    std::set<std::pair<int, int>> ca, cb;
    for (const BubblePair& c : a.contacts()) ca.insert({c.i, c.j});
    for (const BubblePair& c : b.contacts()) cb.insert({c.i, c.j});
    EXPECT_EQ(ca, cb);
    for (std::size_t i = 0; i < n; ++i)
        EXPECT_NEAR(b.volumes()[i], s * s * s * a.volumes()[i], 1e-9 * s * s * s * (a.volumes()[i] + 1e-3)) << i;
    if (ca == cb)
    {
        double fa = 0, fb = 0;
        for (double x : a.filmAreas()) fa += x;
        for (double x : b.filmAreas()) fb += x;
        EXPECT_NEAR(fb, s * s * fa, 1e-9 * s * s * fa);
    }
}

// A random monolayer (all centres coplanar: dimension 2) against Monte Carlo,
// and a random collinear chain (dimension 1) against ball-minus-caps.
TEST(RandomFoam, LowDimensionalSets)
{
    RandomFoam f = foam(400, 21);
    for (double& z : f.z) z = 0.5;
    PowerDiagram pd;
    pd.build(f.r.size(), f.x.data(), f.y.data(), f.z.data(), f.r.data());
    pd.computeContactsAndVolumes();
    ASSERT_EQ(pd.dimension(), 2);
    const MonteCarlo mc = monteCarlo(f, 4e6, 5);
    double sumZ2 = 0.0;
    int used = 0;
    for (std::size_t i = 0; i < f.r.size(); ++i)
    {
        const double p = pd.volumes()[i] / mc.boxVolume;
        if (p == 0.0) continue;
        const double z = (mc.count[i] - mc.samples * p) / std::sqrt(mc.samples * p * (1 - p));
        EXPECT_LT(std::abs(z), 4.0) << "bubble " << i;
        sumZ2 += z * z;
        ++used;
    }
    EXPECT_NEAR(sumZ2 / used, 1.0, 0.25); // sqrt(2/400) = 0.07 standard deviation

    // The same monolayer in a tilted plane: rounding lifts it to dimension 3
    // with only nearly flat cells.  Volumes must not change (1e-9 relative:
    // the tilt itself rounds the coordinates).
    const std::vector<double> flatVolumes = pd.volumes();
    RandomFoam g = f;
    const double c = 0.6, sn = 0.8; // rotation about the x axis
    for (std::size_t i = 0; i < f.r.size(); ++i)
    {
        g.y[i] = c * f.y[i] - sn * f.z[i];
        g.z[i] = sn * f.y[i] + c * f.z[i];
    }
    pd.build(g.r.size(), g.x.data(), g.y.data(), g.z.data(), g.r.data());
    pd.computeContactsAndVolumes();
    for (std::size_t i = 0; i < f.r.size(); ++i)
        EXPECT_NEAR(pd.volumes()[i], flatVolumes[i], 1e-9 * 4.0 * f.r[i] * f.r[i] * f.r[i])
            << "bubble " << i << " dimension " << pd.dimension();

    // Chain along a tilted line, random spacings and radii.
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    const int m = 50;
    std::vector<double> t(m), r(m), x(m), y(m), z(m);
    double pos = 0.0;
    for (int k = 0; k < m; ++k)
    {
        r[k] = 0.5 + uni(rng);
        t[k] = pos;
        pos += 0.8 + uni(rng); // neighbours overlap or not
    }
    for (bool tilted : {false, true})
    {
    const double dir[3] = {tilted ? 0.6 : 1.0, 0.0, tilted ? 0.8 : 0.0};
    std::vector<int> perm(m);
    for (int k = 0; k < m; ++k) perm[k] = k;
    std::shuffle(perm.begin(), perm.end(), rng); // input order != line order
    for (int k = 0; k < m; ++k)
    {
        x[perm[k]] = 1.0 + t[k] * dir[0];
        y[perm[k]] = -2.0 + t[k] * dir[1];
        z[perm[k]] = 0.5 + t[k] * dir[2];
    }
    std::vector<double> rr(m);
    for (int k = 0; k < m; ++k) rr[perm[k]] = r[k];
    pd.build(m, x.data(), y.data(), z.data(), rr.data());
    pd.computeContactsAndVolumes();
    // Exactly collinear only along an axis; the tilted line is collinear up
    // to rounding, so CGAL (exact predicates) sees a very flat dimension 2:
    // nearly degenerate faces, hence 1e-9 there.
    EXPECT_EQ(pd.dimension(), tilted ? 2 : 1);
    const double tolerance = tilted ? 1e-9 : 1e-12;
    for (int k = 0; k < m; ++k)
    {
        // Brute-force power cell on the line: the interval [lo, hi] where
        // bubble k has the least power; the ball minus what lies outside.
        double lo = -1e300, hi = 1e300;
        for (int q = 0; q < m; ++q)
        {
            if (q == k) continue;
            // pow_k(s) <= pow_q(s)  <=>  2 s (t_q - t_k) <= t_q^2 - t_k^2 - r_q^2 + r_k^2
            const double c = (t[q] * t[q] - t[k] * t[k] - r[q] * r[q] + r[k] * r[k]) / (2.0 * (t[q] - t[k]));
            if (t[q] > t[k]) hi = std::min(hi, c);
            else lo = std::max(lo, c);
        }
        auto cap = [&](double a) { // beyond a plane at signed distance a
            if (a >= r[k]) return 0.0;
            if (a <= -r[k]) return 4.0 / 3.0 * froth::pi * r[k] * r[k] * r[k];
            return froth::pi * (r[k] - a) * (r[k] - a) * (2 * r[k] + a) / 3.0;
        };
        double v = 0.0;
        if (lo < hi) v = 4.0 / 3.0 * froth::pi * r[k] * r[k] * r[k] - cap(hi - t[k]) - cap(t[k] - lo);
        if (lo < hi && hi - t[k] < -r[k]) v = 0.0; // cell entirely beyond the ball
        if (lo < hi && t[k] - lo < -r[k]) v = 0.0;
        EXPECT_NEAR(pd.volumes()[perm[k]], std::max(v, 0.0), tolerance * (4.0 * r[k] * r[k] * r[k])) << k << " tilted " << tilted;
    }
    }
}
