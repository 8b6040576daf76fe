// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// frothBench --scene soap4k|coke16k|coke100k — the paper's timing scenes.
//
// Rebuilt from the paper's text (§7): the container, the liquid depth, the
// bubble sizes and counts, and how the bubbles enter.  Foam only, in a
// still liquid with a flat surface (FlatLiquid, BoxContainer open at the
// top), one Foam::advance(1/30 s) per frame, one core.  Each scene has an
// entry phase (soap: fed in at the floor at 2,000 bubbles/s; coke: released
// at random in the liquid at t = 0) with the preset's bursting, then a rest
// phase with no feeding and no bursting.
//
// Per frame one JSON line; at the end a summary line ("summary": true).
// What they measure (doc/speed-vs-error.md, "The paper's scenes"):
//   seconds             the advance (the foam's own timers, not the checks)
//   substeps, pcg       sub-steps and PCG iterations of the frame
//   speed_ratio         the largest |v| / v_t(r) over the bubbles, v_t the
//                       terminal rise velocity of that size under the drag
//                       law in use (froth::terminalVelocity)
//   restless            share of bubbles faster than 1 radius per second
//   vol_p50/p99/max     relative volume error |V - V0| / V0 of a fresh exact
//                       geometry of the frame's state (not timed)
//   below_half, hidden  bubbles under half their volume, bubbles with no cell
//   layers              foam height above the surface (99th percentile of
//                       the tops of the non-liquid bubbles) in median
//                       diameters of those bubbles; a floating monolayer is 0.5
//   kept                share of the frame's geometries that kept the
//                       triangulation
#include "SceneBenchmark.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "froth/AnalyticFields.h"
#include "froth/Foam.h"
#include "froth/PowerDiagram.h"

namespace froth {

namespace {

constexpr Scalar pi = 3.14159265358979323846;

struct Scene
{
    std::string name, preset;
    Vec3 lo, hi;            ///< container [m]
    Scalar level;           ///< liquid surface height [m]
    Scalar rMin, rMax;      ///< radii, log-uniform [m]
    std::size_t bubbles;
    Scalar feedRate;        ///< bubbles/s fed in at the floor; 0: all released in the liquid at t = 0
    Scalar entry, rest;     ///< seconds of each phase
};

Scene sceneNamed(const std::string& name)
{
    // Diameters from the paper's text; radii below.
    if (name == "soap4k") return {name, "soap", Vec3(0, 0, 0), Vec3(0.16, 0.16, 0.16), 0.04, 1.25e-3, 5e-3, 4000, 2000, 2.0, 2.0};
    if (name == "coke16k") return {name, "coke", Vec3(0, 0, 0), Vec3(0.08, 0.08, 0.12), 0.10, 0.1875e-3, 0.625e-3, 16000, 0, 2.0, 2.0};
    if (name == "coke100k") return {name, "coke", Vec3(0, 0, 0), Vec3(0.10, 0.10, 0.15), 0.12, 0.075e-3, 1.5e-3, 100000, 0, 2.0, 2.0};
    return {};
}

// Deterministic uniform numbers in [0, 1) (splitmix64).
struct Uniform
{
    std::uint64_t s;
    double operator()()
    {
        std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return double((z ^ (z >> 31)) >> 11) / double(1ull << 53);
    }
};

// Places balls without overlap (random sequential addition on a hash grid of
// cell 2 rMax), in [lo + r, hi - r]; gives up on a ball after 50 tries.
class Placer
{
public:
    Placer(Scalar rMax) : cell_(2 * rMax) {}
    void add(const Vec3& x, Scalar r)
    {
        grid_[key(x)].push_back(pts_.size());
        pts_.push_back({x, r});
    }
    bool free(const Vec3& x, Scalar r) const
    {
        const long i0 = idx(x[0]), j0 = idx(x[1]), k0 = idx(x[2]);
        for (long i = i0 - 1; i <= i0 + 1; ++i)
            for (long j = j0 - 1; j <= j0 + 1; ++j)
                for (long k = k0 - 1; k <= k0 + 1; ++k)
                {
                    auto it = grid_.find(pack(i, j, k));
                    if (it == grid_.end()) continue;
                    for (auto m : it->second)
                        if ((pts_[m].first - x).norm() < pts_[m].second + r) return false;
                }
        return true;
    }

private:
    long idx(Scalar c) const { return long(std::floor(c / cell_)); }
    static std::uint64_t pack(long i, long j, long k)
    {
        return (std::uint64_t(i + (1 << 20)) << 42) | (std::uint64_t(j + (1 << 20)) << 21) | std::uint64_t(k + (1 << 20));
    }
    std::uint64_t key(const Vec3& x) const { return pack(idx(x[0]), idx(x[1]), idx(x[2])); }
    Scalar cell_;
    std::vector<std::pair<Vec3, Scalar>> pts_;
    std::unordered_map<std::uint64_t, std::vector<std::size_t>> grid_;
};

Scalar logUniform(Uniform& u, Scalar a, Scalar b) { return a * std::pow(b / a, u()); }

Scalar percentile(std::vector<Scalar> v, Scalar q)
{
    if (v.empty()) return 0;
    const std::size_t k = std::min(v.size() - 1, std::size_t(q * (v.size() - 1) + 0.5));
    std::nth_element(v.begin(), v.begin() + k, v.end());
    return v[k];
}

double median(std::vector<double> v)
{
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct FrameCheck
{
    Scalar fastestHeight = 0, fastestRadius = 0; ///< of the bubble with the largest speed_ratio: centre above the surface
    int fastestClass = 0;
    Scalar speedRatioTouching = 0; ///< |v| over the largest terminal velocity of the bubble and those it touches
    Scalar speedRatio = 0, restless = 0, volP50 = 0, volP99 = 0, volMax = 0, layers = 0;
    std::size_t belowHalf = 0, hidden = 0;
};

FrameCheck check(const Foam& foam, const Scene& sc, bool volumes)
{
    FrameCheck c;
    const Bubbles& b = foam.bubbles();
    const std::size_t n = b.size();
    if (!n) return c;
    const Parameters& p = foam.parameters();
    std::size_t restless = 0;
    std::vector<Scalar> tops, diam;
    // A bubble carried by a larger one it touches rises at the pair's speed.
    std::vector<Scalar> vt(n);
    for (std::size_t i = 0; i < n; ++i) vt[i] = terminalVelocity(p, std::cbrt(3 * b.V0[i] / (4 * pi)));
    std::vector<Scalar> vtTouching(vt);
    for (const auto& [i, j] : foam.topology().contacts)
        if (std::size_t(std::max(i, j)) < n)
        {
            vtTouching[i] = std::max(vtTouching[i], vt[j]);
            vtTouching[j] = std::max(vtTouching[j], vt[i]);
        }
    for (std::size_t i = 0; i < n; ++i)
    {
        const Scalar s = b.v[i].norm(), req = std::cbrt(3 * b.V0[i] / (4 * pi));
        const Scalar q = s / vt[i];
        c.speedRatioTouching = std::max(c.speedRatioTouching, s / vtTouching[i]);
        if (q > c.speedRatio)
        {
            c.speedRatio = q;
            c.fastestHeight = b.x[i].z() - sc.level;
            c.fastestRadius = b.r[i];
            c.fastestClass = int(b.cls[i]);
        }
        restless += s > req; // 1 radius per second
        if (b.x[i].z() > sc.level - b.r[i])
        {
            tops.push_back(b.x[i].z() + b.r[i] - sc.level);
            diam.push_back(2 * std::cbrt(3 * b.V0[i] / (4 * pi)));
        }
    }
    c.restless = Scalar(restless) / n;
    if (std::getenv("FROTH_DEBUG_REST"))
    {
        int byClass[3] = {0, 0, 0}; int nc[3] = {0,0,0}; Scalar vmax[3] = {0,0,0};
        for (std::size_t i = 0; i < n; ++i) { const int k = int(b.cls[i]); ++nc[k]; const Scalar req = std::cbrt(3 * b.V0[i] / (4 * pi)); if (b.v[i].norm() > req) { ++byClass[k]; vmax[k] = std::max(vmax[k], b.v[i].norm()); } }
        std::fprintf(stderr, "restless liquid %d/%d surface %d/%d (vmax %.3g) air %d/%d (vmax %.3g)\n", byClass[0], nc[0], byClass[1], nc[1], vmax[1], byClass[2], nc[2], vmax[2]);
        Vec3 vs = Vec3::Zero(); for (std::size_t i = 0; i < n; ++i) vs += b.v[i]; vs /= n;
        std::fprintf(stderr, "mean velocity %.3g %.3g %.3g\n", vs.x(), vs.y(), vs.z());
    }
    if (!tops.empty()) c.layers = percentile(tops, 0.99) / percentile(diam, 0.5);
    if (volumes)
    {
        Topology t;
        makePowerDiagramGeometry(false)->compute(b, true, false, t);
        std::vector<Scalar> err(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            err[i] = std::abs(t.volumes[i] - b.V0[i]) / b.V0[i];
            c.belowHalf += t.volumes[i] < 0.5 * b.V0[i];
        }
        c.hidden = t.hidden.size();
        PowerDiagram pd;
        if (std::getenv("FROTH_DEBUG_FAST")) { pd.build(b.x, b.r); pd.computeVolumes(); }
        if (std::getenv("FROTH_DEBUG_FAST"))
            for (std::size_t i = 0; i < n; ++i)
                if (err[i] > 0.2)
                {
                    int nc = 0;
                    for (auto [a, d] : t.contacts) nc += a == std::int32_t(i) || d == std::int32_t(i);
                    const Topology& ft = foam.topology();
                    std::fprintf(stderr, "pdV/V0 %.3f ", pd.volumes()[i] / b.V0[i]);
                    std::fprintf(stderr, "foamV/V0 %.3f hasV %d ", ft.hasVolumes && ft.volumes.size() == n ? ft.volumes[i] / b.V0[i] : -1.0, int(ft.hasVolumes));
                    std::fprintf(stderr, "vol id %llu cls %s phi %.3g r/req %.3f V/V0 %.3f contacts %d touched %d psi? z %.4g x %.4g y %.4g\n",
                                 (unsigned long long)b.id[i], toString(b.cls[i]), b.x[i].z() - sc.level,
                                 b.r[i] / std::cbrt(3 * b.V0[i] / (4 * pi)), t.volumes[i] / b.V0[i], nc, int(b.touchedSolid[i]),
                                 b.x[i].z(), b.x[i].x(), b.x[i].y());
                }
        c.volP50 = percentile(err, 0.5);
        c.volP99 = percentile(err, 0.99);
        c.volMax = *std::max_element(err.begin(), err.end());
    }
    return c;
}

int usage(const std::string& why)
{
    std::fprintf(stderr,
                 "frothBench --scene: %s\n"
                 "usage: frothBench --scene soap4k|coke16k|coke100k [--entry SECONDS] [--rest SECONDS]\n"
                 "       [--bubbles N] [--seed S] [--volumes every|end] [--max-displacement RADII]\n",
                 why.c_str());
    return 2;
}

} // namespace

int runSceneBenchmark(int argc, char** argv)
{
    std::string name, volumes = "every";
    long seed = 1, bubbles = -1;
    double entry = -1, rest = -1, maxDisp = -1;
    for (int k = 1; k < argc; ++k)
    {
        const std::string a = argv[k];
        if (k + 1 >= argc) return usage("missing value after " + a);
        const char* v = argv[++k];
        char* end = nullptr;
        if (a == "--scene") { name = v; end = const_cast<char*>(v) + name.size(); }
        else if (a == "--volumes") { volumes = v; end = const_cast<char*>(v) + volumes.size(); }
        else if (a == "--entry") entry = std::strtod(v, &end);
        else if (a == "--rest") rest = std::strtod(v, &end);
        else if (a == "--seed") seed = std::strtol(v, &end, 10);
        else if (a == "--bubbles") bubbles = std::strtol(v, &end, 10);
        else if (a == "--max-displacement") maxDisp = std::strtod(v, &end);
        else return usage("unknown option " + a);
        if (!end || *end) return usage("bad value '" + std::string(v) + "' for " + a);
    }
    Scene sc = sceneNamed(name);
    if (sc.name.empty()) return usage("unknown scene '" + name + "' (soap4k, coke16k, coke100k)");
    if (volumes != "every" && volumes != "end") return usage("--volumes must be every or end");
    if (entry >= 0) sc.entry = entry;
    if (rest >= 0) sc.rest = rest;
    if (bubbles > 0) sc.bubbles = std::size_t(bubbles);

    Parameters p = Parameters::preset(sc.preset);
    if (maxDisp > 0) p.maxDisplacement = maxDisp;
    Foam foam(p);
    const FlatLiquid liquid = FlatLiquid::still(sc.level);
    const BoxContainer box(sc.lo, sc.hi, true);
    Uniform u{std::uint64_t(seed) * 0x2545F4914F6CDD1Dull};
    Placer placer(sc.rMax);

    // Coke: every bubble released in the liquid at t = 0.
    if (sc.feedRate == 0)
    {
        std::vector<Vec3> x;
        std::vector<Scalar> r;
        for (std::size_t k = 0; k < sc.bubbles; ++k)
        {
            const Scalar rk = logUniform(u, sc.rMin, sc.rMax);
            for (int t = 0; t < 50; ++t)
            {
                const Vec3 c(sc.lo[0] + rk + u() * (sc.hi[0] - sc.lo[0] - 2 * rk),
                             sc.lo[1] + rk + u() * (sc.hi[1] - sc.lo[1] - 2 * rk),
                             sc.lo[2] + rk + u() * (sc.level - sc.lo[2] - 2 * rk));
                if (!placer.free(c, rk)) continue;
                placer.add(c, rk);
                x.push_back(c);
                r.push_back(rk);
                break;
            }
        }
        foam.inject(x, std::vector<Vec3>(x.size(), Vec3::Zero()), r);
    }

    const Scalar frame = 1.0 / 30;
    const long entryFrames = long(std::lround(sc.entry / frame)), frames = entryFrames + long(std::lround(sc.rest / frame));
    std::vector<double> seconds, substeps, substepsLater, pcg;
    Scalar worstSpeed = 0, worstSpeedTouching = 0, worstVolume = 0;
    double keptEntry = 0, geomEntry = 0, keptRest = 0, geomRest = 0;
    FrameCheck last;
    std::size_t fed = 0;
    for (long f = 0; f < frames; ++f)
    {
        const bool resting = f >= entryFrames;
        if (f == entryFrames)
        {
            Parameters q = foam.parameters();
            q.burstRate = 0;
            foam.setParameters(q);
        }
        // Soap: fed in at the floor, spread over the container's floor.
        if (sc.feedRate > 0 && !resting)
        {
            const std::size_t due = std::min(sc.bubbles, std::size_t(std::lround(sc.feedRate * (f + 1) * frame)));
            Placer floor(sc.rMax);
            for (std::size_t i = 0; i < foam.bubbles().size(); ++i)
                if (foam.bubbles().x[i].z() < 3 * sc.rMax) floor.add(foam.bubbles().x[i], foam.bubbles().r[i]);
            std::vector<Vec3> x;
            std::vector<Scalar> r;
            for (; fed < due; ++fed)
            {
                const Scalar rk = logUniform(u, sc.rMin, sc.rMax);
                for (int t = 0; t < 50; ++t)
                {
                    const Vec3 c(sc.lo[0] + rk + u() * (sc.hi[0] - sc.lo[0] - 2 * rk),
                                 sc.lo[1] + rk + u() * (sc.hi[1] - sc.lo[1] - 2 * rk), sc.lo[2] + 1.01 * rk);
                    if (!floor.free(c, rk)) continue;
                    floor.add(c, rk);
                    x.push_back(c);
                    r.push_back(rk);
                    break;
                }
            }
            foam.inject(x, std::vector<Vec3>(x.size(), Vec3::Zero()), r);
        }
        const StepStats st = foam.advance(&liquid, &box, frame);
        const bool lastFrame = f + 1 == frames;
        if (std::getenv("FROTH_DEBUG_FAST"))
        {
            const Bubbles& b = foam.bubbles();
            const Parameters& pp = foam.parameters();
            for (std::size_t i = 0; i < b.size(); ++i)
            {
                const Scalar q = b.v[i].norm() / terminalVelocity(pp, b.r[i]);
                if (q < 1.5) continue;
                int nc = 0; Scalar vmaxN = 0, rmaxN = 0;
                for (auto [a, c] : foam.topology().contacts)
                    if (a == std::int32_t(i) || c == std::int32_t(i)) { ++nc; vmaxN = std::max(vmaxN, b.v[a == std::int32_t(i) ? c : a].norm()); rmaxN = std::max(rmaxN, b.r[a == std::int32_t(i) ? c : a]); }
                std::fprintf(stderr, "f%ld id %llu cls %s phi %.3g r %.3g v (%.3g %.3g %.3g) q %.2f contacts %d vmaxN %.3g rmaxN %.3g\n", f,
                             (unsigned long long)b.id[i], toString(b.cls[i]), b.x[i].z() - sc.level, b.r[i], b.v[i].x(), b.v[i].y(), b.v[i].z(), q, nc, vmaxN, rmaxN);
            }
        }
        const FrameCheck c = check(foam, sc, volumes == "every" || lastFrame);
        last = c;
        worstSpeed = std::max(worstSpeed, c.speedRatio);
        worstSpeedTouching = std::max(worstSpeedTouching, c.speedRatioTouching);
        worstVolume = std::max(worstVolume, c.volMax);
        seconds.push_back(st.seconds.total);
        substeps.push_back(st.substeps);
        if ((f + 1) * frame > 1.0 + 1e-9) substepsLater.push_back(st.substeps);
        pcg.push_back(st.pcgIterations);
        (resting ? keptRest : keptEntry) += st.triangulationsKept;
        (resting ? geomRest : geomEntry) += st.geometries;
        std::printf("{\"scene\": \"%s\", \"frame\": %ld, \"t\": %.4f, \"phase\": \"%s\", \"seconds\": %.4f, "
                    "\"geometry_s\": %.4f, \"solve_s\": %.4f, \"substeps\": %d, \"retries\": %d, \"pcg\": %d, \"lone\": %zu, \"lone_steps\": %zu, "
                    "\"alive\": %zu, \"liquid\": %zu, \"surface\": %zu, \"air\": %zu, \"contacts\": %zu, "
                    "\"speed_ratio\": %.3f, \"speed_ratio_touching\": %.3f, \"fastest\": [\"%s\", %.4g, %.4g], \"restless\": %.4f, \"vol_p50\": %.4g, \"vol_p99\": %.4g, \"vol_max\": %.4g, "
                    "\"below_half\": %zu, \"hidden\": %zu, \"layers\": %.2f, \"kept\": %.3f, \"repairs\": %zu, \"burst\": %llu, \"merged\": %llu}\n",
                    sc.name.c_str(), f, foam.time(), resting ? "rest" : "entry", st.seconds.total, st.seconds.geometry,
                    st.seconds.solve, st.substeps, st.retries, st.pcgIterations, st.lone, st.loneSteps, st.alive, st.liquid, st.surface, st.air,
                    st.contacts, c.speedRatio, c.speedRatioTouching, toString(BubbleClass(c.fastestClass)), c.fastestHeight, c.fastestRadius, c.restless, c.volP50, c.volP99, c.volMax, c.belowHalf, c.hidden, c.layers,
                    st.geometries ? double(st.triangulationsKept) / st.geometries : 0.0, st.triangulationRepairs,
                    (unsigned long long)st.delta.burst, (unsigned long long)st.delta.merged);
        std::fflush(stdout);
    }
    const double maxSeconds = seconds.empty() ? 0 : *std::max_element(seconds.begin(), seconds.end());
    const double maxSub = substeps.empty() ? 0 : *std::max_element(substeps.begin(), substeps.end());
    std::printf("{\"scene\": \"%s\", \"summary\": true, \"bubbles\": %zu, \"frames\": %ld, \"seconds_median\": %.4f, "
                "\"seconds_max\": %.4f, \"substeps_median\": %.1f, \"substeps_median_after_1s\": %.1f, \"substeps_max\": %.0f, "
                "\"substeps_first\": %.0f, \"pcg_median\": %.0f, \"speed_ratio_max\": %.3f, \"speed_ratio_touching_max\": %.3f, \"restless_end\": %.4f, "
                "\"vol_p50_end\": %.4g, \"vol_p99_end\": %.4g, \"vol_max_end\": %.4g, \"vol_max_run\": %.4g, "
                "\"below_half_end\": %zu, \"hidden_end\": %zu, \"layers_end\": %.2f, \"kept_entry\": %.3f, \"kept_rest\": %.3f, "
                "\"alive_end\": %zu, \"balanced\": %s}\n",
                sc.name.c_str(), sc.bubbles, frames, median(seconds), maxSeconds, median(substeps), median(substepsLater), maxSub,
                substeps.empty() ? 0.0 : substeps[0], median(pcg), worstSpeed, worstSpeedTouching, last.restless, last.volP50, last.volP99,
                last.volMax, worstVolume, last.belowHalf, last.hidden, last.layers, geomEntry ? keptEntry / geomEntry : 0.0,
                geomRest ? keptRest / geomRest : 0.0, foam.bubbles().size(), foam.balanced() ? "true" : "false");
    return foam.balanced() ? 0 : 1;
}

} // namespace froth
