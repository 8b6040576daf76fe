// frothVerify — the foam dynamics against the reference solutions of
// method.md §9.  One JSON object per line per case (case, metric, value,
// target, pass, and details); exits non-zero if any case fails.
//
//   frothVerify [--case NAME] [--full]
#include <froth/AnalyticFields.h>
#include <froth/Bursting.h>
#include <froth/Foam.h>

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

constexpr Scalar pi = 3.14159265358979323846;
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
void terminalVelocity()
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
        Foam foam(p);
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
        Foam foam(p);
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
    Foam foam(p);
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
    Foam foam(p);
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
struct SqueezeResult { double maxErr = 0, meanErr = 0, before = 0, maxOverlap = 0; int pcgMax = 0; };

SqueezeResult squeeze(bool correct, int passes, int side)
{
    Parameters p = Parameters::fromPhysics();
    p.wetness = 1.0;
    p.weakAttraction = 0; p.liquidAdhesion = 0; p.solidAttraction = 0; p.solidAdhesion = 0;
    p.burstRate = 0;
    p.volumeCorrection = correct ? 1e3 : 0; // gamma h clamped to 1
    p.volumePasses = passes;
    p.measureVolumes = true;
    const Scalar r = 1e-3, a = 2 * r, L = side * a;
    const BoxContainer box(Vec3(0, 0, 0), Vec3(L + r, L + r, L));
    const FlatLiquid liquid = FlatLiquid::still(1.0); // level far above the lid
    Foam foam(p);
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
    for (int frame = 0; frame < 100; ++frame)
    {
        const StepStats st = foam.advance(&liquid, &box, 1.0 / 30);
        res.maxErr = std::max(res.maxErr, st.maxVolumeError);
        res.meanErr = std::max(res.meanErr, st.meanVolumeError);
        res.before = std::max(res.before, st.maxVolumeErrorBeforeCorrection);
        res.pcgMax = std::max(res.pcgMax, st.pcgMaxIterations);
    }
    const auto& b = foam.bubbles();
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
    Foam foam(p);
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

} // namespace

int main(int argc, char** argv)
{
    std::string only;
    for (int k = 1; k < argc; ++k)
    {
        if (!std::strcmp(argv[k], "--full")) full = true;
        else if (!std::strcmp(argv[k], "--case") && k + 1 < argc) only = argv[++k];
        else
        {
            std::fprintf(stderr, "usage: frothVerify [--case NAME] [--full]\n");
            return 2;
        }
    }
    const std::vector<std::pair<std::string, std::function<void()>>> cases = {
        {"terminal_velocity", terminalVelocity},
        {"two_bubble_plateau", twoBubblePlateau},
        {"surface_equilibrium", surfaceEquilibrium},
        {"volume_squeezed_cluster", volumeSqueezedCluster},
        {"burst_lifetime_dt", burstLifetimeDt},
    };
    try
    {
        for (const auto& [name, fn] : cases)
            if (only.empty() || only == name) fn();
    }
    catch (const std::exception& e)
    {
        std::printf("{\"case\": \"error\", \"metric\": \"exception\", \"value\": 0, \"target\": \"none\", \"pass\": false, \"what\": \"%s\"}\n", e.what());
        return 1;
    }
    return allPass ? 0 : 1;
}
