// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// frothVerify — the foam dynamics against the reference solutions of
// method.md §9.  One JSON object per line per case (case, metric, value,
// target, pass, and details); exits non-zero if any case fails.
//
//   frothVerify [--case NAME] [--full]
//
// --sweep: the same cases over step size, integrator, preconditioner and
// volume-correction passes, and the squeezed cluster over the PCG tolerance
// (case pcg_tolerance; the data of doc/speed-vs-error.md).  One JSON
// object per configuration: sweep (case), metric, integrator,
// preconditioner, tolerance, h (requested step), h_mean (mean sub-step taken), passes,
// error, wall_s, substeps, pcg_iterations (and failed: why, if it could
// not run).  Nothing is asserted.
//
//   frothVerify --sweep [--case NAME] [--quick] [--dt H[,H...]]
//               [--integrator implicitEuler|symplecticEuler|all]
//               [--preconditioner jacobi|blockJacobi|incompleteCholesky|all]
//               [--passes P[,P...]]
#include <froth/AnalyticFields.h>
#include <froth/Bursting.h>
#include <froth/DragLaws.h>
#include <froth/BubbleFoam.h>

#include "PaperScenes.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

using namespace froth;

namespace {

bool allPass = true;
bool full = false;

void report(const char* name, const char* metric, double value, const char* target, bool pass,
            const std::string& extra = "")
{
    std::printf("{\"case\": \"%s\", \"metric\": \"%s\", \"value\": %.6g, \"target\": \"%s\", \"pass\": %s%s%s}\n",
                name, metric, value, target, pass ? "true" : "false", extra.empty() ? "" : ", ", extra.c_str());
    std::fflush(stdout);
    allPass &= pass;
}

std::string kv(const char* k, double v)
{
    char b[128];
    std::snprintf(b, sizeof b, "\"%s\": %.6g", k, v);
    return b;
}

/// Parameters with every force off; each case switches on what it needs.
Parameters bare()
{
    Parameters p;
    p.stiffness = 0; p.weakAttraction = 0; p.dragCoefficient = 0; p.buoyancy = false; p.gravity = false;
    p.liquidAdhesion = 0; p.solidAdhesion = 0; p.solidAttraction = 0; p.viscousDamping = 0;
    p.laplacianDamping = 0; p.volumeCorrection = 0; p.burstRate = 0; p.measureVolumes = false;
    return p;
}

// --- terminal_velocity ------------------------------------------------------
// One bubble in still liquid under buoyancy, gravity, quadratic drag and
// viscous damping: steady state c r^2 v^2 + c_vis v = (rho_l - rho_g) V g.
// With quadratic drag alone v(t) = v_t tanh(t / tau), tau = m / (c r^2 v_t);
// backward Euler's error at a fixed time is O(h).
void terminalRise()
{
    const Scalar r = 1e-3, V = 4.0 / 3.0 * pi * r * r * r;
    Parameters p = bare();
    p.dragCoefficient = 0.5; p.buoyancy = true; p.gravity = true;
    p.viscousDamping = 6 * pi * 1.8e-5 * r;
    p.maxDisplacement = INFINITY;
    const Scalar c = p.dragFactor() * r * r, F = (p.rhoLiquid - p.rhoGas) * V * 9.81;
    const Scalar vt = (-p.viscousDamping + std::sqrt(p.viscousDamping * p.viscousDamping + 4 * c * F)) / (2 * c);
    const FlatLiquid liquid = FlatLiquid::still(10.0);
    {
        p.maxStep = 0.01;
        BubbleFoam foam(p);
        foam.inject(Vec3(0, 0, 0), Vec3::Zero(), r);
        foam.advance(&liquid, nullptr, 1.0); // ~100 tau
        const Scalar v = foam.bubbles().v[0].z();
        const Scalar rel = std::abs(v - vt) / vt;
        // Tolerance: the steady state is a fixed point of the scheme, so only
        // PCG round-off remains; 1e-6 as the issue sets.
        report("terminal_velocity", "steady_relative_error", rel, "<= 1e-6", rel <= 1e-6,
               kv("v", v) + ", " + kv("v_t", vt));
    }
    // Transient, quadratic drag only.
    p.viscousDamping = 0;
    const Scalar vq = std::sqrt(F / c);
    const Scalar m = inertialMass(p, V, 1.0), tau = m / (c * vq), T = 2 * tau;
    std::vector<double> lh, le;
    std::string pts;
    for (int N : {10, 20, 40, 80, 160})
    {
        const Scalar h = T / N;
        p.maxStep = h;
        BubbleFoam foam(p);
        foam.inject(Vec3(0, 0, 0), Vec3::Zero(), r);
        for (int k = 0; k < N; ++k) foam.advance(&liquid, nullptr, h);
        const Scalar e = std::abs(foam.bubbles().v[0].z() - vq * std::tanh(T / tau));
        lh.push_back(std::log(h));
        le.push_back(std::log(e));
        pts += (pts.empty() ? "" : ", ") + std::string("[") + std::to_string(h) + ", " + std::to_string(e) + "]";
    }
    // Least-squares slope of log e against log h.
    const double n = lh.size();
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t k = 0; k < lh.size(); ++k) { sx += lh[k]; sy += le[k]; sxx += lh[k] * lh[k]; sxy += lh[k] * le[k]; }
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    report("terminal_velocity", "transient_order", slope, "1 +- 0.1", std::abs(slope - 1) <= 0.1,
           kv("tau", tau) + ", \"h_error\": [" + pts + "]");
}

// --- two_bubble_plateau -----------------------------------------------------
// Two bubbles with springs and damping only converge to |d| = l_12.
void twoBubblePlateau()
{
    Parameters p = bare();
    p.stiffness = 4; p.wetness = 0.4;
    const Scalar r1 = 1e-3, r2 = 0.6e-3;
    const Scalar m = inertialMass(p, 4.0 / 3.0 * pi * r2 * r2 * r2, 0);
    p.laplacianDamping = 2 * std::sqrt(p.stiffness * m); // about critical
    p.viscousDamping = 0.1 * p.laplacianDamping;
    p.maxStep = 0.005;
    BubbleFoam foam(p);
    foam.inject(Vec3(0, 0, 0), Vec3(0.01, 0, 0), r1);
    foam.inject(Vec3(1.5e-3, 0.1e-3, 0), Vec3(-0.02, 0.01, 0), r2);
    for (int k = 0; k < 400; ++k) foam.advance(nullptr, nullptr, 0.005);
    const Scalar d = (foam.bubbles().x[0] - foam.bubbles().x[1]).norm();
    const Scalar l = restLength(r1, r2, p.wetness);
    const Scalar rel = std::abs(d - l) / l;
    // The rest length is the exact fixed point; 1e-8 leaves room for PCG
    // tolerance (1e-8 relative on each step's Δv) and round-off.
    report("two_bubble_plateau", "separation_relative_error", rel, "<= 1e-8", rel <= 1e-8,
           kv("d", d) + ", " + kv("l12", l));
}

// --- surface_equilibrium ----------------------------------------------------
// A floating bubble settles where buoyancy of the submerged cap, weight and
// liquid adhesion balance:  rho_l V s(phi) g - m_g(s) g - sigma_lad W(phi/r) phi = 0.
void surfaceEquilibrium()
{
    const Scalar r = 1e-3, V = 4.0 / 3.0 * pi * r * r * r, g = 9.81;
    Parameters p = Parameters::fromPhysics();
    p.stiffness = 0; p.weakAttraction = 0; p.solidAdhesion = 0; p.solidAttraction = 0;
    p.volumeCorrection = 0; p.burstRate = 0; p.measureVolumes = false;
    p.viscousDamping = 1e-3; // about critical for the meniscus spring (doc)
    auto F = [&](Scalar phi) {
        const Scalar s = submergedFraction(phi, r);
        return p.rhoLiquid * V * s * g - gravitationalMass(p, V, s) * g - p.liquidAdhesion * surfaceWindow(phi, r) * phi;
    };
    Scalar a = -r * (1 - 1e-12), b = r * (1 - 1e-12);
    for (int k = 0; k < 200; ++k)
    {
        const Scalar c = 0.5 * (a + b);
        (F(c) > 0 ? a : b) = c;
    }
    const Scalar root = 0.5 * (a + b);
    const FlatLiquid liquid = FlatLiquid::still(0.0);
    BubbleFoam foam(p);
    foam.inject(Vec3(0, 0, -0.5 * r), Vec3::Zero(), r);
    for (int k = 0; k < 300; ++k) foam.advance(&liquid, nullptr, 0.01);
    const Scalar phi = foam.bubbles().x[0].z();
    const Scalar err = std::abs(phi - root) / r;
    report("surface_equilibrium", "offset_from_root_in_r", err, "<= 1e-6", err <= 1e-6,
           kv("phi", phi) + ", " + kv("root", root) + ", \"class\": \"" + toString(foam.bubbles().cls[0]) + "\"");
}

// --- volume_squeezed_cluster ------------------------------------------------
// 512 bubbles (8 layers of 8x8, face-centred cubic, touching) in a closed
// box full of liquid, the top layer on the lid; buoyancy presses them into
// the lid (contacts compress by ~0.25 r at the top).  Wetness 1 (rest
// length r_i + r_j) makes the start exact (V = V0), so every error is made by
// the squeeze.  Maximum over 100 frames at 30 Hz (every sub-step) of the
// relative volume error of the state the step hands out, with correction
// (gamma h = 1, two passes) and without; the error after the move and
// before correction is reported beside it.
struct SqueezeResult
{
    double maxErr = 0, meanErr = 0, before = 0, maxOverlap = 0;
    int pcgMax = 0;
    long substeps = 0, pcg = 0;
    std::vector<Vec3> x; ///< centres after the last frame
};

/// What the sweep varies; the defaults are those of the verification.
struct Config
{
    Integrator integrator = Integrator::implicitEuler;
    Preconditioner preconditioner = Preconditioner::blockJacobi;
    Scalar tolerance = Parameters().pcgTolerance; ///< PCG relative residual
    bool fixedSteps = false; ///< no displacement limit: every run takes the same sub-steps
    void apply(Parameters& p) const
    {
        p.integrator = integrator;
        p.preconditioner = preconditioner;
        p.pcgTolerance = tolerance;
        if (fixedSteps) p.maxDisplacement = INFINITY;
    }
};

SqueezeResult squeeze(bool correct, int passes, int side, const Config& cfg = Config(), Scalar maxStep = 0,
                      int frames = 100)
{
    Parameters p = Parameters::fromPhysics();
    cfg.apply(p);
    if (maxStep > 0) p.maxStep = maxStep;
    p.wetness = 1.0;
    p.weakAttraction = 0; p.liquidAdhesion = 0; p.solidAttraction = 0; p.solidAdhesion = 0;
    p.burstRate = 0;
    p.volumeCorrection = correct ? 1e3 : 0; // gamma h clamped to 1
    p.volumePasses = passes;
    p.measureVolumes = true;
    const Scalar r = 1e-3, a = 2 * r, L = side * a;
    const BoxContainer box(Vec3(0, 0, 0), Vec3(L + r, L + r, L));
    const FlatLiquid liquid = FlatLiquid::still(1.0); // level far above the lid
    BubbleFoam foam(p);
    std::vector<Vec3> x, v;
    std::vector<Scalar> rad;
    for (int i = 0; i < side; ++i)
        for (int j = 0; j < side; ++j)
            for (int k = 0; k < side; ++k)
            {
                x.emplace_back((i + 0.5) * a + (k % 2) * r, (j + 0.5) * a + (k % 2) * r, L - k * std::sqrt(2.0) * r);
                v.emplace_back(0, 0, 0);
                rad.push_back(r * 0.999); // just apart: V = V0 at the start
            }
    foam.inject(x, v, rad);
    SqueezeResult res;
    for (int frame = 0; frame < frames; ++frame)
    {
        const StepStats st = foam.advance(&liquid, &box, 1.0 / 30);
        res.substeps += st.substeps;
        res.pcg += st.pcgIterations;
        res.maxErr = std::max(res.maxErr, st.maxVolumeError);
        res.meanErr = std::max(res.meanErr, st.meanVolumeError);
        res.before = std::max(res.before, st.maxVolumeErrorBeforeCorrection);
        res.pcgMax = std::max(res.pcgMax, st.pcgMaxIterations);
    }
    const auto& b = foam.bubbles();
    res.x = b.x;
    for (const auto& [i, j] : foam.topology().contacts)
        res.maxOverlap = std::max(res.maxOverlap, (b.r[i] + b.r[j] - (b.x[i] - b.x[j]).norm()) / std::min(b.r[i], b.r[j]));
    return res;
}

void volumeSqueezedCluster()
{
    const int side = 8;
    const SqueezeResult off = squeeze(false, 0, side);
    const SqueezeResult on = squeeze(true, 2, side);
    report("volume_squeezed_cluster", "max_relative_volume_error_corrected", on.maxErr, "<= 0.02", on.maxErr <= 0.02,
           kv("bubbles", side * side * side) + ", " + kv("mean", on.meanErr) + ", " + kv("max_overlap_in_r", on.maxOverlap) +
               ", " + kv("before_correction", on.before) + ", " + kv("pcg_max", on.pcgMax) + ", \"paper\": 0.25");
    report("volume_squeezed_cluster", "max_relative_volume_error_uncorrected", off.maxErr, "reported", true,
           kv("mean", off.meanErr) + ", " + kv("max_overlap_in_r", off.maxOverlap) + ", \"paper\": 0.75");
}

// --- foam_head --------------------------------------------------------------
// The soap scene of the paper (apps/common/PaperScenes.h) at 2,000 bubbles
// of 2.5-10 mm (a 4x size range): fed in at the floor for 1 s, 2 s for the
// head to gather, then left alone for 2 s (no feeding, no bursting).
//   - Speed: no bubble slips through the liquid round it (still but for
//     the flow the bubbles induce, froth/InducedFlow.h) faster than 1.5
//     times the terminal velocity of its own size: asserted.  In that flow
//     a bubble drafting behind or ahead of another moves faster than any
//     terminal velocity there is, so its speed over the largest one's
//     (sqrt(rMax / rMin) = 2 times the smallest's under quadratic drag), over
//     that of its own size and over that of the fastest member of its
//     cluster (contacts and closing films) are reported
//     (doc/speed-vs-error.md, the scenes).
//   - Rest: the share of bubbles faster than 1 radius per second after 2 s
//     alone, asserted below 2 % and reported against 0.5 %.
//   - Volumes of the head at rest: 99 % within 2 % of their target, none
//     below half, none hidden (a fresh exact geometry).
//   - The share of the window's sub-steps that kept the triangulation is
//     reported.
void foamHead()
{
    PaperScene sc = paperScene("soap4k");
    sc.bubbles = 2000;
    sc.entry = 1.0;
    PaperSceneRun run(sc, Parameters::preset(sc.preset), 1);
    const long gather = 60, window = 60;
    Scalar speed = 0, speedCluster = 0, slip = 0;
    double kept = 0, geometries = 0;
    std::size_t substeps = 0;
    for (long f = 0; f < run.entryFrames() + gather + window; ++f)
    {
        const StepStats st = run.frame();
        const FrameCheck c = run.check(false);
        speed = std::max(speed, c.speedRatio);
        speedCluster = std::max(speedCluster, c.speedRatioCluster);
        slip = std::max(slip, c.slipRatio);
        if (f >= run.entryFrames() + gather)
        {
            kept += st.triangulationsKept;
            geometries += st.geometries;
            substeps += st.substeps;
        }
    }
    const FrameCheck end = run.check(true);
    const std::string size = kv("bubbles", double(run.foam().bubbles().size())) + ", " + kv("layers", end.layers);
    // The fastest terminal velocity over the slowest under the preset's
    // drag law (sqrt(rMax / rMin) for quadratic drag).
    Scalar vtMin = INFINITY, vtMax = 0;
    for (int k = 0; k <= 100; ++k)
    {
        const Scalar vt = terminalVelocity(run.foam().parameters(), sc.rMin * std::pow(sc.rMax / sc.rMin, k / 100.0));
        vtMin = std::min(vtMin, vt);
        vtMax = std::max(vtMax, vt);
    }
    const Scalar bound = vtMax / vtMin;
    report("foam_head", "slip_over_terminal_of_own_size", slip, "<= 1.5", slip <= 1.5,
           kv("over_largest", speed / bound) + ", " + kv("own_size", speed) + ", " + kv("cluster", speedCluster) +
           ", \"issue_target\": \"<= 1.5 own size\", " + size);
    report("foam_head", "restless_share_after_2s_alone", end.restless, "<= 0.02", end.restless <= 0.02,
           kv("substeps_per_frame", double(substeps) / window) + ", \"issue_target\": \"<= 0.005\"");
    report("foam_head", "volume_error_p99", end.volP99, "<= 0.02", end.volP99 <= 0.02,
           kv("p50", end.volP50) + ", " + kv("max", end.volMax));
    report("foam_head", "below_half_or_hidden", double(end.belowHalf + end.hidden), "0", end.belowHalf + end.hidden == 0,
           kv("below_half", double(end.belowHalf)) + ", " + kv("hidden", double(end.hidden)));
    report("foam_head", "kept_triangulation_share", geometries ? kept / geometries : 0.0, "reported", true);
    report("foam_head", "bookkeeping_balanced", run.foam().balanced(), "1", run.foam().balanced());
}

// --- coke_raft --------------------------------------------------------------
// The coke 16K scene of the paper (apps/common/PaperScenes.h) at the coke
// preset, whole: 16,000 bubbles of 0.375-1.25 mm released in the liquid,
// 2 s of entry, then 2 s alone (no bursting).  Its surface raft, one closed
// cluster of thousands at steps of a frame, is where volume passes that
// ask too much swing (doc/speed-vs-error.md, Steps of a frame); smaller
// scenes of the same kind do not show it.
//   - No bubble below half its volume or hidden at any frame of the rest
//     (a fresh exact geometry each frame): asserted.
//   - Volumes at the end: 99 % within 2 % of their target: asserted.
//   - Sub-steps per frame over the rest: median at most 4, asserted.
void cokeRaft()
{
    const PaperScene sc = paperScene("coke16k");
    PaperSceneRun run(sc, Parameters::preset(sc.preset), 1);
    const long frames = run.entryFrames() + std::lround(sc.rest * 30);
    std::size_t worst = 0, worstBelowHalf = 0, worstHidden = 0;
    Scalar worstP99 = 0;
    std::vector<Scalar> substeps;
    FrameCheck c;
    for (long f = 0; f < frames; ++f)
    {
        const StepStats st = run.frame();
        if (run.frames() <= run.entryFrames()) continue;
        c = run.check(true);
        substeps.push_back(st.substeps);
        if (c.belowHalf + c.hidden > worst)
        {
            worst = c.belowHalf + c.hidden;
            worstBelowHalf = c.belowHalf;
            worstHidden = c.hidden;
        }
        worstP99 = std::max(worstP99, c.volP99);
    }
    std::sort(substeps.begin(), substeps.end());
    const Scalar medianSubsteps = substeps.empty() ? 0 : substeps[substeps.size() / 2];
    report("coke_raft", "below_half_or_hidden_at_rest", double(worst), "0", worst == 0,
           kv("below_half", double(worstBelowHalf)) + ", " + kv("hidden", double(worstHidden)) + ", " +
               kv("rest_frames", double(substeps.size())) + ", " + kv("bubbles", double(run.foam().bubbles().size())));
    report("coke_raft", "volume_error_p99", c.volP99, "<= 0.02", c.volP99 <= 0.02,
           kv("p50", c.volP50) + ", " + kv("max", c.volMax) + ", " + kv("p99_worst_at_rest", worstP99));
    report("coke_raft", "substeps_per_frame_at_rest", medianSubsteps, "<= 4", medianSubsteps <= 4,
           kv("max", substeps.empty() ? 0.0 : substeps.back()) + ", " + kv("restless", c.restless));
    report("coke_raft", "bookkeeping_balanced", run.foam().balanced(), "1", run.foam().balanced());
}

// --- burst_lifetime_dt ------------------------------------------------------
// 4000 floating bubbles, apart from each other, at rest on a flat surface:
// every one is exposed, so every removal is a burst.  Lifetime = age at
// burst.  The default (hazard) law's median must not depend on h; the
// paper's per-step law is reported beside it.  Sampling error of a median of
// n = 4000 is about 1.3 % (sd), so 5 % between any two h is > 3.5 sd apart
// for independent draws; the quantisation of lifetimes to h (<= 0.02 s) is
// < 1 % of the ~2 s median.
double medianLifetime(BurstLaw law, Scalar h, int n, double& analytic)
{
    const Scalar r = 1e-3;
    Parameters p = Parameters::fromPhysics();
    p.stiffness = 0; p.weakAttraction = 0; p.solidAdhesion = 0; p.solidAttraction = 0;
    p.volumeCorrection = 0; p.measureVolumes = false;
    p.viscousDamping = 1e-3;
    p.burstLaw = law;
    p.burstReferenceStep = 0.01;
    const Scalar tm = 2.0; // median lifetime of the hazard law [s]
    p.burstRate = 2 * std::log(2.0) * p.burstReferenceStep / (r * (tm * tm + tm * p.burstReferenceStep));
    p.maxStep = h;
    analytic = tm;
    const FlatLiquid liquid = FlatLiquid::still(0.0);
    BubbleFoam foam(p);
    const int side = int(std::ceil(std::sqrt(double(n))));
    std::vector<Vec3> x, v;
    std::vector<Scalar> rad;
    for (int k = 0; k < n; ++k)
    {
        x.emplace_back((k % side) * 5 * r, (k / side) * 5 * r, 4.02e-5); // at the float root
        v.emplace_back(0, 0, 0);
        rad.push_back(r);
    }
    foam.inject(x, v, rad);
    std::vector<double> life;
    std::vector<BubbleId> alive(foam.bubbles().id);
    while (int(life.size()) <= n / 2)
    {
        const StepStats st = foam.advance(&liquid, nullptr, h);
        if (!foam.balanced()) throw std::runtime_error("burst_lifetime_dt: bookkeeping broken");
        if (st.delta.merged) throw std::runtime_error("burst_lifetime_dt: isolated bubbles merged");
        const auto& ids = foam.bubbles().id;
        std::vector<BubbleId> still;
        std::size_t k = 0;
        for (BubbleId id : alive)
        {
            while (k < ids.size() && ids[k] < id) ++k;
            if (k < ids.size() && ids[k] == id) still.push_back(id);
            else life.push_back(foam.time());
        }
        alive.swap(still);
        if (foam.time() > 100) throw std::runtime_error("burst_lifetime_dt: no bursts");
    }
    std::sort(life.begin(), life.end());
    return life[n / 2];
}

void burstLifetimeDt()
{
    const int n = full ? 8000 : 4000;
    std::string hz, pp;
    double lo = INFINITY, hi = 0, plo = INFINITY, phi = 0, analytic = 0;
    for (Scalar h : {0.005, 0.01, 0.02})
    {
        const double m = medianLifetime(BurstLaw::hazard, h, n, analytic);
        const double q = medianLifetime(BurstLaw::paper, h, n, analytic);
        lo = std::min(lo, m); hi = std::max(hi, m);
        plo = std::min(plo, q); phi = std::max(phi, q);
        hz += (hz.empty() ? "" : ", ") + std::to_string(m);
        pp += (pp.empty() ? "" : ", ") + std::to_string(q);
    }
    const double spread = hi / lo - 1;
    report("burst_lifetime_dt", "median_spread_default_law", spread, "<= 0.05", spread <= 0.05,
           kv("bubbles", n) + ", \"h\": [0.005, 0.01, 0.02], \"median_s\": [" + hz + "], " + kv("analytic_median_s", analytic));
    report("burst_lifetime_dt", "median_spread_paper_law", phi / plo - 1, "reported", true,
           "\"h\": [0.005, 0.01, 0.02], \"median_s\": [" + pp + "]");
}


// --- drag_laws ----------------------------------------------------------------
// One air bubble released at rest in still water (20 C: sigma 0.072 N/m,
// rho 998 kg/m^3, mu 1e-3 Pa s) under each drag law, 0.1 to 25 mm across:
// its speed once settled against the law's terminal velocity
// (froth::terminalVelocity), and the curves for doc/speed-vs-error.md,
// which plots them against measured rise velocities.
void dragLaws()
{
    Parameters p = bare();
    p.buoyancy = true; p.gravity = true; p.dragCoefficient = 0.5;
    p.rhoLiquid = 998; p.rhoGas = 1.2; p.muLiquid = 1e-3; p.surfaceTension = 0.072;
    p.maxStep = 0.01;
    p.maxDisplacement = INFINITY;
    const FlatLiquid liquid = FlatLiquid::still(1e6);
    double worst = 0;
    std::string curves;
    for (const std::string& name : dragLawNames())
    {
        p.dragLaw = dragLawFromName(name);
        std::string pts;
        for (double d = 0.1e-3; d < 26e-3; d *= std::pow(10.0, 0.1))
        {
            BubbleFoam foam(p);
            foam.inject(Vec3(0, 0, 0), Vec3::Zero(), 0.5 * d);
            // 25 times the time the lift takes to bring it to v_t: settled
            // (a clean sphere of 20 mm, which no real bubble is, would rise
            // at hundreds of m/s).
            const double vt = terminalVelocity(p, 0.5 * d), V = pi * d * d * d / 6;
            const double lift = (p.rhoLiquid * V - gravitationalMass(p, V, 1)) * p.g.norm();
            foam.advance(&liquid, nullptr, std::min(600.0, std::max(1.0, 25 * inertialMass(p, V, 1) * vt / lift)));
            const double v = foam.bubbles().v[0].z();
            worst = std::max(worst, std::abs(v - vt) / vt);
            char b[96];
            std::snprintf(b, sizeof b, "%s[%.6g, %.6g, %.6g]", pts.empty() ? "" : ", ", d, v, vt);
            pts += b;
        }
        curves += (curves.empty() ? "" : ", ") + std::string("\"") + name + "\": [" + pts + "]";
    }
    // The steady state is a fixed point of the implicit step: round-off only.
    report("drag_laws", "steady_relative_error", worst, "<= 1e-6", worst <= 1e-6,
           "\"curves\": {" + curves + "}");
}

// --- sweeps (--sweep) ---------------------------------------------------------
// Each case run over a grid of configurations: its error (against the
// analytic solution where there is one, else against a run at a 16x finer
// step than the finest of the grid, same integrator) and the wall time of
// the run.  Unstable explicit steps are not an error: the integrator
// sub-steps to its limit (substeps and h_mean say by how much).

typedef std::chrono::steady_clock Clock;

struct SweepOptions
{
    bool quick = false;
    std::vector<Integrator> integrators{Integrator::implicitEuler, Integrator::symplecticEuler};
    std::vector<Preconditioner> preconditioners{std::begin(allPreconditioners), std::end(allPreconditioners)};
    std::vector<double> dt;    ///< overrides each case's step grid
    std::vector<int> passes;   ///< overrides the squeeze's pass grid (0: no correction)
};

const char* name(Integrator i) { return i == Integrator::implicitEuler ? "implicitEuler" : "symplecticEuler"; }
const char* name(Preconditioner p) { return toString(p); }

struct Run
{
    double value = 0, wall = 0;
    long substeps = 0, pcg = 0;
    std::string failed;
};

std::string jsonEscape(const std::string& t)
{
    std::string o;
    for (char c : t) o += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    return o;
}

void sweepRow(const char* kase, const char* metric, const Config& c, double h, double duration, int passes,
              double error, const Run& r, const std::string& extra = "")
{
    std::printf("{\"sweep\": \"%s\", \"metric\": \"%s\", \"integrator\": \"%s\", \"preconditioner\": \"%s\", "
                "\"tolerance\": %.3g, \"h\": %.6g, \"h_mean\": %.6g, \"passes\": %d, ",
                kase, metric, name(c.integrator), name(c.preconditioner), c.tolerance, h,
                r.substeps > 0 ? duration / double(r.substeps) : h, passes);
    if (r.failed.empty()) std::printf("\"error\": %.6g, ", error);
    else std::printf("\"error\": null, \"failed\": \"%s\", ", jsonEscape(r.failed).c_str());
    std::printf("\"wall_s\": %.6g, \"substeps\": %ld, \"pcg_iterations\": %ld%s%s}\n", r.wall, r.substeps, r.pcg,
                extra.empty() ? "" : ", ", extra.c_str());
    std::fflush(stdout);
}

/// N steps of T/N on a fresh foam made by make(foam); observe(foam) is the
/// result.  Short runs are repeated until 20 ms have passed: wall is the
/// mean time of one run.
template <class Make, class Observe>
Run runSteps(Parameters p, const Config& c, Make make, Observe observe, const LiquidField* liquid,
             const SolidField* solid, Scalar T, int N)
{
    Run r;
    const Scalar h = T / N;
    c.apply(p);
    p.maxStep = h;
    p.minStep = std::min(p.minStep, h);
    int reps = 0;
    const auto t0 = Clock::now();
    try
    {
        do
        {
            BubbleFoam foam(p);
            make(foam);
            r.substeps = r.pcg = 0;
            for (int k = 0; k < N; ++k)
            {
                const StepStats st = foam.advance(liquid, solid, h);
                r.substeps += st.substeps;
                r.pcg += st.pcgIterations;
            }
            r.value = observe(foam);
            ++reps;
        } while (std::chrono::duration<double>(Clock::now() - t0).count() < 0.02);
    }
    catch (const std::exception& e)
    {
        r.failed = e.what();
        reps = std::max(reps, 1);
    }
    r.wall = std::chrono::duration<double>(Clock::now() - t0).count() / reps;
    return r;
}

std::vector<int> stepCounts(const SweepOptions& o, Scalar T, std::vector<int> grid)
{
    if (o.dt.empty()) return grid;
    std::vector<int> N;
    for (double h : o.dt) N.push_back(std::max(1, int(std::lround(T / h))));
    return N;
}

/// The preconditioners to run: one for the explicit step (it solves nothing).
std::vector<Config> configs(const SweepOptions& o, bool preconditioners = true)
{
    std::vector<Config> out;
    for (Integrator i : o.integrators)
    {
        if (i == Integrator::symplecticEuler || !preconditioners)
        {
            Config c;
            c.integrator = i;
            if (!preconditioners && o.preconditioners.size() == 1) c.preconditioner = o.preconditioners[0];
            out.push_back(c);
            continue;
        }
        for (Preconditioner pc : o.preconditioners) out.push_back(Config{i, pc});
    }
    return out;
}

// Quadratic drag from rest: v(T) against v_t tanh(T/tau), T = 2 tau.
void sweepTerminalVelocity(const SweepOptions& o)
{
    const Scalar r = 1e-3, V = 4.0 / 3.0 * pi * r * r * r;
    Parameters p = bare();
    p.dragCoefficient = 0.5; p.buoyancy = true; p.gravity = true;
    p.maxDisplacement = INFINITY;
    const Scalar c = p.dragFactor() * r * r, F = (p.rhoLiquid - p.rhoGas) * V * 9.81;
    const Scalar vq = std::sqrt(F / c), tau = inertialMass(p, V, 1.0) / (c * vq), T = 2 * tau;
    const Scalar exact = vq * std::tanh(T / tau);
    const FlatLiquid liquid = FlatLiquid::still(10.0);
    auto make = [&](BubbleFoam& f) { f.inject(Vec3(0, 0, 0), Vec3::Zero(), r); };
    auto observe = [&](const BubbleFoam& f) { return std::abs(f.bubbles().v[0].z() - exact) / exact; };
    const auto N = stepCounts(o, T, o.quick ? std::vector<int>{2, 5, 20, 80} : std::vector<int>{2, 5, 10, 20, 40, 80, 160, 320, 640});
    // One bubble: the preconditioner is exact (block-Jacobi) or nearly so.
    for (const Config& cfg : configs(o, false))
        for (int n : N)
        {
            const Run run = runSteps(p, cfg, make, observe, &liquid, nullptr, T, n);
            sweepRow("terminal_velocity", "relative_velocity_error_at_2tau", cfg, T / n, T, 0, run.value, run, kv("tau", tau));
        }
}

// A generic case without a closed form: observable at time T against the
// same integrator at a 16x finer step than the finest of the grid.
template <class Make, class Observe>
void sweepAgainstFine(const SweepOptions& o, const char* kase, const char* metric, const Parameters& p, Make make,
                      Observe observe, const LiquidField* liquid, Scalar T, const std::vector<int>& grid)
{
    const auto N = stepCounts(o, T, grid);
    const int fine = 16 * *std::max_element(N.begin(), N.end());
    for (const Config& cfg : configs(o))
    {
        const Run ref = runSteps(p, cfg, make, observe, liquid, nullptr, T, fine);
        for (int n : N)
        {
            const Run run = runSteps(p, cfg, make, observe, liquid, nullptr, T, n);
            Run shown = run;
            if (!ref.failed.empty() && run.failed.empty()) shown.failed = "reference: " + ref.failed;
            sweepRow(kase, metric, cfg, T / n, T, 0, std::abs(run.value - ref.value), shown,
                     kv("reference_h", T / fine) + ", " + kv("value", run.value));
        }
    }
}

// Two bubbles, spring and damping, released apart and moving: separation at
// T = 2 ms (about three periods of the pair), relative to l_12.
void sweepTwoBubble(const SweepOptions& o)
{
    Parameters p = bare();
    p.stiffness = 4; p.wetness = 0.4;
    const Scalar r1 = 1e-3, r2 = 0.6e-3;
    const Scalar m = inertialMass(p, 4.0 / 3.0 * pi * r2 * r2 * r2, 0);
    p.laplacianDamping = 2 * std::sqrt(p.stiffness * m);
    p.viscousDamping = 0.1 * p.laplacianDamping;
    const Scalar l = restLength(r1, r2, p.wetness);
    auto make = [&](BubbleFoam& f) {
        f.inject(Vec3(0, 0, 0), Vec3(0.01, 0, 0), r1);
        f.inject(Vec3(1.5e-3, 0.1e-3, 0), Vec3(-0.02, 0.01, 0), r2);
    };
    auto observe = [&](const BubbleFoam& f) { return (f.bubbles().x[0] - f.bubbles().x[1]).norm() / l; };
    sweepAgainstFine(o, "two_bubble_plateau", "separation_error_at_2ms_in_l12", p, make, observe, nullptr, 2e-3,
                     o.quick ? std::vector<int>{4, 16, 64} : std::vector<int>{2, 4, 8, 16, 32, 64, 128, 256});
}

// A bubble released at phi = -r/2 rises to the float position: phi at
// T = 20 ms (about 1.5 periods of the meniscus spring), in radii.
void sweepSurface(const SweepOptions& o)
{
    const Scalar r = 1e-3;
    Parameters p = Parameters::fromPhysics();
    p.stiffness = 0; p.weakAttraction = 0; p.solidAdhesion = 0; p.solidAttraction = 0;
    p.volumeCorrection = 0; p.burstRate = 0; p.measureVolumes = false;
    p.viscousDamping = 1e-3;
    const FlatLiquid liquid = FlatLiquid::still(0.0);
    auto make = [&](BubbleFoam& f) { f.inject(Vec3(0, 0, -0.5 * r), Vec3::Zero(), r); };
    auto observe = [&](const BubbleFoam& f) { return f.bubbles().x[0].z() / r; };
    sweepAgainstFine(o, "surface_equilibrium", "phi_error_at_20ms_in_r", p, make, observe, &liquid, 0.02,
                     o.quick ? std::vector<int>{2, 8, 32} : std::vector<int>{1, 2, 4, 8, 16, 32, 64, 128});
}

// The squeezed cluster: maximum volume error over the frames against the
// correction passes (0: none), the sub-step and the preconditioner.
void sweepSqueeze(const SweepOptions& o)
{
    const int side = o.quick ? 4 : 8, frames = o.quick ? 20 : 100;
    const std::vector<int> passes = !o.passes.empty() ? o.passes : std::vector<int>{0, 1, 2, 3, 4};
    const std::vector<double> steps = !o.dt.empty() ? o.dt : std::vector<double>{1.0 / 30, 1.0 / 60, 1.0 / 120};
    auto one = [&](const Config& cfg, int np, double h, int nframes) {
        Run run;
        SqueezeResult s;
        const auto t0 = Clock::now();
        try
        {
            s = squeeze(np > 0, np, side, cfg, h, nframes);
        }
        catch (const std::exception& e)
        {
            run.failed = e.what();
        }
        run.wall = std::chrono::duration<double>(Clock::now() - t0).count();
        run.substeps = s.substeps;
        run.pcg = s.pcg;
        sweepRow("volume_squeezed_cluster", "max_relative_volume_error", cfg, h, nframes / 30.0, np, s.maxErr, run,
                 kv("bubbles", side * side * side) + ", " + kv("frames", nframes) + ", " + kv("mean", s.meanErr) + ", " +
                     kv("before_correction", s.before) + ", " + kv("max_overlap_in_r", s.maxOverlap));
    };
    const double h0 = steps.size() > 1 ? steps[1] : steps[0];
    auto has = [&](int np) { return std::find(passes.begin(), passes.end(), np) != passes.end(); };
    // The explicit step needs many times the sub-steps here (its cost is in
    // doc/speed-vs-error.md): it runs the first tenth of the frames, and the
    // default implicit solver runs them too to compare.
    const int shortFrames = std::max(1, frames / 10);
    bool explicitToo = false;
    for (const Config& cfg : configs(o))
    {
        if (cfg.integrator == Integrator::implicitEuler && cfg.preconditioner == Preconditioner::blockJacobi)
        {
            // The default solver: every pass count at the middle step, and
            // the other steps at two passes (the verification's).
            for (int np : passes) one(cfg, np, h0, frames);
            for (double h : steps)
                if (h != h0) one(cfg, 2, h, frames);
        }
        else if (cfg.integrator == Integrator::implicitEuler)
        {
            // The other preconditioners: what they cost without and with correction.
            for (int np : {0, 2})
                if (has(np)) one(cfg, np, h0, frames);
        }
        else
        {
            explicitToo = true;
            for (int np : {0, 2})
                if (has(np)) one(cfg, np, h0, shortFrames);
        }
    }
    if (explicitToo && shortFrames < frames)
        for (int np : {0, 2})
            if (has(np)) one(Config(), np, h0, shortFrames);
}

// The PCG tolerance on the squeezed cluster (two passes), against runs
// solved to 1e-11.  Fixed sub-steps (no displacement limit): else a
// retry taken in one run and not in the other changes the step sequence,
// and the runs differ by the integrator's own error (0.1 r after one frame
// between 1e-10 and 1e-11).  The errors: the centres after the first frame
// and the mean height after all of them (in radii), and the worst volume
// error.
void sweepTolerance(const SweepOptions& o)
{
    const int side = o.quick ? 4 : 8, frames = o.quick ? 20 : 100;
    const double h = !o.dt.empty() ? o.dt[0] : 1.0 / 240;
    const Scalar r = 1e-3;
    Config cfg;
    cfg.fixedSteps = true;
    if (o.preconditioners.size() == 1) cfg.preconditioner = o.preconditioners[0];
    auto meanHeight = [](const SqueezeResult& s) {
        double z = 0;
        for (const Vec3& x : s.x) z += x.z();
        return s.x.empty() ? 0.0 : z / double(s.x.size());
    };
    cfg.tolerance = 1e-11;
    const SqueezeResult ref1 = squeeze(true, 2, side, cfg, h, 1), ref = squeeze(true, 2, side, cfg, h, frames);
    for (Scalar tol : {1e-10, 1e-8, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2})
    {
        cfg.tolerance = tol;
        Run run, run1;
        SqueezeResult s, s1;
        try
        {
            auto t0 = Clock::now();
            s = squeeze(true, 2, side, cfg, h, frames);
            run.wall = std::chrono::duration<double>(Clock::now() - t0).count();
            t0 = Clock::now();
            s1 = squeeze(true, 2, side, cfg, h, 1);
            run1.wall = std::chrono::duration<double>(Clock::now() - t0).count();
        }
        catch (const std::exception& e)
        {
            run.failed = run1.failed = e.what();
        }
        run.substeps = s.substeps;
        run.pcg = s.pcg;
        run1.substeps = s1.substeps;
        run1.pcg = s1.pcg;
        double dev1 = 0;
        if (s1.x.size() == ref1.x.size())
            for (std::size_t i = 0; i < s1.x.size(); ++i) dev1 = std::max(dev1, (s1.x[i] - ref1.x[i]).norm() / r);
        const std::string extra = kv("bubbles", side * side * side) + ", " + kv("frames", frames) + ", " +
                                  kv("max_relative_volume_error", s.maxErr) + ", " +
                                  kv("reference_max_relative_volume_error", ref.maxErr) + ", " +
                                  kv("reference_tolerance", 1e-11);
        sweepRow("pcg_tolerance", "first_frame_centre_error_in_r", cfg, h, 1.0 / 30, 2, dev1, run1,
                 kv("bubbles", side * side * side) + ", " + kv("frames", 1));
        sweepRow("pcg_tolerance", "mean_height_error_in_r", cfg, h, frames / 30.0, 2,
                 std::abs(meanHeight(s) - meanHeight(ref)) / r, run, extra);
    }
}

// Burst lifetimes: median against the analytic median of the hazard law,
// over h, for both laws (the integrator does not matter: bubbles at rest).
void sweepBurst(const SweepOptions& o)
{
    // 2000 bubbles: the median's sampling error is about 2 % (sd), and the
    // sweep stays within a minute; the verification uses 4000.
    const int n = o.quick ? 1000 : 2000;
    const std::vector<double> steps = !o.dt.empty() ? o.dt : o.quick ? std::vector<double>{0.01, 0.04}
                                                                      : std::vector<double>{0.005, 0.01, 0.02, 0.04};
    Config cfg;
    if (!o.preconditioners.empty()) cfg.preconditioner = o.preconditioners[0];
    for (BurstLaw law : {BurstLaw::hazard, BurstLaw::paper})
        for (double h : steps)
        {
            Run run;
            double analytic = 0, m = 0;
            const auto t0 = Clock::now();
            try
            {
                m = medianLifetime(law, h, n, analytic);
            }
            catch (const std::exception& e)
            {
                run.failed = e.what();
            }
            run.wall = std::chrono::duration<double>(Clock::now() - t0).count();
            sweepRow("burst_lifetime_dt", law == BurstLaw::hazard ? "median_lifetime_error_hazard_law" : "median_lifetime_error_paper_law",
                     cfg, h, h, 0, std::abs(m - analytic) / analytic, run,
                     kv("bubbles", n) + ", " + kv("median_s", m) + ", " + kv("analytic_median_s", analytic));
        }
}

template <class T> std::vector<T> parseList(const std::string& text, T (*one)(const std::string&))
{
    std::vector<T> out;
    std::size_t a = 0;
    while (a <= text.size())
    {
        const std::size_t b = std::min(text.find(',', a), text.size());
        out.push_back(one(text.substr(a, b - a)));
        a = b + 1;
    }
    return out;
}

double positiveNumber(const std::string& t)
{
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty() || *end || !(v > 0) || !std::isfinite(v)) throw InvalidInput("--dt: '" + t + "' is not a positive step");
    return v;
}

int passCount(const std::string& t)
{
    char* end = nullptr;
    const long v = std::strtol(t.c_str(), &end, 10);
    if (t.empty() || *end || v < 0 || v > 100) throw InvalidInput("--passes: '" + t + "' is not an integer in [0, 100]");
    return int(v);
}

} // namespace

int main(int argc, char** argv)
{
    std::string only;
    bool sweep = false;
    SweepOptions so;
    const char* usage = "usage: frothVerify [--case NAME] [--full]\n"
                        "       frothVerify --sweep [--case NAME] [--quick] [--dt H[,H...]]\n"
                        "                   [--integrator implicitEuler|symplecticEuler|all]\n"
                        "                   [--preconditioner jacobi|blockJacobi|incompleteCholesky|all]\n"
                        "                   [--passes P[,P...]]\n";
    try
    {
        for (int k = 1; k < argc; ++k)
        {
            const std::string a = argv[k];
            if (a == "--full") full = true;
            else if (a == "--sweep") sweep = true;
            else if (a == "--quick") so.quick = true;
            else if (a == "-h" || a == "--help") { std::printf("%s", usage); return 0; }
            else if (a != "--case" && a != "--dt" && a != "--passes" && a != "--integrator" && a != "--preconditioner")
                throw InvalidInput("unknown option '" + a + "'");
            else if (k + 1 >= argc) throw InvalidInput("missing value after " + a);
            else if (a == "--case") only = argv[++k];
            else if (a == "--dt") so.dt = parseList<double>(argv[++k], positiveNumber);
            else if (a == "--passes") so.passes = parseList<int>(argv[++k], passCount);
            else if (a == "--integrator")
            {
                const std::string v = argv[++k];
                if (v == "all") so.integrators = {Integrator::implicitEuler, Integrator::symplecticEuler};
                else if (v == "implicitEuler") so.integrators = {Integrator::implicitEuler};
                else if (v == "symplecticEuler") so.integrators = {Integrator::symplecticEuler};
                else throw InvalidInput("--integrator: unknown '" + v + "' (implicitEuler, symplecticEuler, all)");
            }
            else if (a == "--preconditioner")
            {
                const std::string v = argv[++k];
                Preconditioner one;
                if (v == "all") so.preconditioners.assign(std::begin(allPreconditioners), std::end(allPreconditioners));
                else if (preconditionerNamed(v, one)) so.preconditioners = {one};
                else throw InvalidInput("--preconditioner: unknown '" + v + "' (jacobi, blockJacobi, incompleteCholesky, all)");
            }
        }
        if (!sweep && (so.quick || !so.dt.empty() || !so.passes.empty() || so.integrators.size() != 2 || so.preconditioners.size() != 3))
            throw InvalidInput("--quick, --dt, --integrator, --preconditioner and --passes need --sweep");
        if (sweep && full) throw InvalidInput("--full is for the verification, not --sweep");
    }
    catch (const InvalidInput& e)
    {
        std::fprintf(stderr, "frothVerify: %s\n%s", e.what(), usage);
        return 2;
    }
    const std::vector<std::pair<std::string, std::function<void()>>> cases = {
        {"terminal_velocity", terminalRise},
        {"two_bubble_plateau", twoBubblePlateau},
        {"surface_equilibrium", surfaceEquilibrium},
        {"volume_squeezed_cluster", volumeSqueezedCluster},
        {"burst_lifetime_dt", burstLifetimeDt},
        {"foam_head", foamHead},
        {"coke_raft", cokeRaft},
        {"drag_laws", dragLaws},
    };
    const std::vector<std::pair<std::string, std::function<void()>>> sweeps = {
        {"terminal_velocity", [&] { sweepTerminalVelocity(so); }},
        {"two_bubble_plateau", [&] { sweepTwoBubble(so); }},
        {"surface_equilibrium", [&] { sweepSurface(so); }},
        {"volume_squeezed_cluster", [&] { sweepSqueeze(so); }},
        {"pcg_tolerance", [&] { sweepTolerance(so); }},
        {"burst_lifetime_dt", [&] { sweepBurst(so); }},
    };
    const auto& run = sweep ? sweeps : cases;
    if (!only.empty() && std::none_of(run.begin(), run.end(), [&](const auto& c) { return c.first == only; }))
    {
        std::string known;
        for (const auto& c : run) known += " " + c.first;
        std::fprintf(stderr, "frothVerify: unknown case '%s' (known:%s)\n", only.c_str(), known.c_str());
        return 2;
    }
    try
    {
        for (const auto& [name, fn] : run)
            if (only.empty() || only == name) fn();
    }
    catch (const std::exception& e)
    {
        std::printf("{\"case\": \"error\", \"metric\": \"exception\", \"value\": 0, \"target\": \"none\", \"pass\": false, \"what\": \"%s\"}\n", e.what());
        return 1;
    }
    return allPass ? 0 : 1;
}
