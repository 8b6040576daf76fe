// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
#include "StepBenchmark.h"

#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <malloc.h>
#include <string>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>

#include "froth/AnalyticFields.h"
#include "froth/BubbleFoam.h"
#include "froth/RandomFoam.h"

namespace froth {

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Regular_triangulation_3<K> BareRt;

double median(std::vector<double> v)
{
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// A field of /proc/self/status in bytes ("VmHWM:" peak, "VmRSS:" current), 0 if unavailable.
double statusBytes(const char* field)
{
    std::ifstream f("/proc/self/status");
    const std::string key(field);
    std::string line;
    while (std::getline(f, line))
        if (line.compare(0, key.size(), key) == 0) return 1024.0 * std::atof(line.c_str() + key.size());
    return 0.0;
}

// Starts a fresh peak: freed heap goes back to the system first, then the
// kernel resets VmHWM to the current RSS (Linux >= 4.0; else the peak keeps
// the generator's and the result is an upper bound).
double resetPeak()
{
    malloc_trim(0);
    std::ofstream("/proc/self/clear_refs") << "5";
    return statusBytes("VmRSS:");
}

int usage(const std::string& why)
{
    std::fprintf(stderr, "frothBench --phase step: %s\n"
                         "usage: frothBench --phase step --bubbles N [--repeat R] [--seed S] [--warmup W]\n"
                         "       [--preconditioner jacobi|blockJacobi|incompleteCholesky] [--passes P] [--measure 0|1] [--keep 0|1] [--h S]\n"
                         "       [--tolerance PCG_RELATIVE_RESIDUAL] [--max-displacement RADII] [--level FRACTION] [--frame]\n"
                         "       [--multirate 0|1]\n",
                 why.c_str());
    return 2;
}

} // namespace

int runStepBenchmark(int argc, char** argv)
{
    // The core's defaults, except where an option says otherwise.
    const Parameters defaults = Parameters::fromPhysics();
    long n = 0, repeat = 5, seed = 1, warmup = 2, passes = defaults.volumePasses, measure = defaults.measureVolumes,
         keep = 1, settle = 0, multirate = defaults.multirate;
    double h = 0.01, tol = defaults.pcgTolerance, maxDisp = defaults.maxDisplacement, level = 0.5;
    std::string pc = "blockJacobi";
    bool frame = false;
    for (int k = 1; k < argc; ++k)
    {
        const std::string a = argv[k];
        if (a == "--phase") { ++k; continue; }
        if (a == "--frame") { frame = true; continue; }
        if (k + 1 >= argc) return usage("missing value after " + a);
        const char* v = argv[++k];
        char* end = nullptr;
        if (a == "--bubbles") n = std::strtol(v, &end, 10);
        else if (a == "--repeat") repeat = std::strtol(v, &end, 10);
        else if (a == "--seed") seed = std::strtol(v, &end, 10);
        else if (a == "--warmup") warmup = std::strtol(v, &end, 10);
        else if (a == "--passes") passes = std::strtol(v, &end, 10);
        else if (a == "--measure") measure = std::strtol(v, &end, 10);
        else if (a == "--keep") keep = std::strtol(v, &end, 10);
        else if (a == "--settle") settle = std::strtol(v, &end, 10);
        else if (a == "--h") h = std::strtod(v, &end);
        else if (a == "--level") level = std::strtod(v, &end);
        else if (a == "--tolerance") tol = std::strtod(v, &end);
        else if (a == "--max-displacement") maxDisp = std::strtod(v, &end);
        else if (a == "--multirate") multirate = std::strtol(v, &end, 10);
        else if (a == "--preconditioner") { pc = v; end = const_cast<char*>(v) + pc.size(); }
        else return usage("unknown option " + a);
        if (!end || *end) return usage("bad value '" + std::string(v) + "' for " + a);
    }
    if (n < 1) return usage("--bubbles must be >= 1");
    if (repeat < 1 || warmup < 0) return usage("--repeat must be >= 1 and --warmup >= 0");
    if (!(h > 0)) return usage("--h must be positive");
    // One 30 Hz frame per advance: the sub-steps (maxStep) it takes are the
    // cost of a frame, as the paper reports it.
    if (frame) h = 1.0 / 30;

    Parameters p = Parameters::fromPhysics();
    p.burstRate = 0.1;
    p.volumePasses = int(passes);
    p.measureVolumes = measure != 0;
    p.pcgTolerance = tol;
    p.maxDisplacement = maxDisp;
    p.multirate = multirate != 0;
    if (!preconditionerNamed(pc, p.preconditioner)) return usage("unknown preconditioner " + pc);
    p.validate();

    const RandomFoam rf = makeRandomFoam(std::size_t(n), std::uint64_t(seed), 12.0, 0.58, 0.3, 1e-4);
    std::vector<Vec3> x(n);
    std::vector<Scalar> r(rf.r);
    for (long i = 0; i < n; ++i) x[i] = Vec3(rf.x[i], rf.y[i], rf.z[i]);
    // Memory: the peak from here on (the foam, its geometry, system and
    // solver, through the timed steps) over the generated input.
    const double rssBase = resetPeak();
    BubbleFoam foam(p, makePowerDiagramGeometry(keep != 0));
    foam.inject(x, std::vector<Vec3>(n, Vec3::Zero()), r);
    // At rest in volume: the generated packing is the foam's volume state
    // (V0 = its measured volume, at least 5 % of the ball's, so that nearly
    // hidden bubbles keep a mass).
    {
        Topology t;
        makePowerDiagramGeometry()->compute(foam.bubbles(), true, false, t);
        BubbleFoam::State s = foam.state();
        for (long i = 0; i < n; ++i)
            s.bubbles.V0[i] = std::max(t.volumes[i], 0.05 * s.bubbles.V0[i]);
        foam.restore(s);
    }
    const Scalar side = rf.side;
    const BoxContainer box(Vec3(-0.01 * side, -0.01 * side, -0.01 * side), Vec3(1.01 * side, 1.01 * side, 1.01 * side), true);
    const FlatLiquid liquid = FlatLiquid::still(level * side);

    // Settling: implicit steps of 1 s, unlimited displacement and sub-step,
    // no bursting.  With h that large the Baraff-Witkin step is a damped
    // Newton step on the foam's potential, so a few reach its rest state.
    if (settle > 0)
    {
        Parameters q = p;
        q.maxStep = 1.0;
        q.maxDisplacement = std::numeric_limits<Scalar>::infinity();
        q.burstRate = 0;
        q.pcgMaxIterations = 5000;
        foam.setParameters(q);
        for (long k = 0; k < settle; ++k)
        {
            const StepStats st = foam.advance(&liquid, &box, 1.0);
            std::fprintf(stderr, "settle %ld: %.3f s, %d sub-steps, %d retries, %d PCG iterations, max speed %.3g\n", k,
                         st.seconds.total, st.substeps, st.retries, st.pcgIterations, st.maxSpeed);
        }
        foam.setParameters(p);
    }
    for (long k = 0; k < warmup; ++k)
    {
        const StepStats st = foam.advance(&liquid, &box, h);
        std::fprintf(stderr, "warm-up %ld: %.3f s, %d sub-steps, %d retries, %d PCG iterations, max speed %.3g\n", k,
                     st.seconds.total, st.substeps, st.retries, st.pcgIterations, st.maxSpeed);
    }
    std::vector<double> adv, total, geo, samp, cls, frc, asmb, solve, walls, vol, topo, pcg, subs, floor;
    for (long k = 0; k < repeat; ++k)
    {
        const StepStats st = foam.advance(&liquid, &box, h);
        const PhaseTimes& T = st.seconds;
        // Per step of the algorithm: an advance(h) that sub-stepped counts
        // as that many steps (retries included in its time).
        const double per = 1.0 / std::max(1, st.substeps);
        adv.push_back(T.total);
        total.push_back(T.total * per); geo.push_back(T.geometry * per); samp.push_back(T.sampling * per);
        cls.push_back(T.classification * per); frc.push_back(T.forces * per); asmb.push_back(T.assembly * per);
        solve.push_back(T.solve * per); walls.push_back(T.walls * per); vol.push_back(T.volume * per);
        topo.push_back(T.topology * per); pcg.push_back(st.pcgIterations * per); subs.push_back(st.substeps);
        std::printf("{\"phase\": \"step\", \"step\": %ld, \"bubbles\": %zu, \"step_s\": %.4f, \"geometry_s\": %.4f, "
                    "\"sampling_s\": %.4f, \"classification_s\": %.4f, \"forces_s\": %.4f, \"assembly_s\": %.4f, "
                    "\"solve_s\": %.4f, \"walls_s\": %.4f, \"volume_s\": %.4f, \"topology_s\": %.4f, "
                    "\"substeps\": %d, \"retries\": %d, \"pcg_iterations\": %d, \"contacts\": %zu, \"max_volume_error\": %.4g, "
                    "\"burst\": %llu, \"merged\": %llu, \"max_speed\": %.4g, \"geometries\": %d, \"kept\": %d, \"repairs\": %zu}\n",
                    k, st.alive, T.total, T.geometry, T.sampling, T.classification, T.forces, T.assembly, T.solve,
                    T.walls, T.volume, T.topology, st.substeps, st.retries, st.pcgIterations, st.contacts, st.maxVolumeError,
                    (unsigned long long)st.delta.burst, (unsigned long long)st.delta.merged, st.maxSpeed,
                    st.geometries, st.triangulationsKept, st.triangulationRepairs);
        std::fflush(stdout);
    }
    const double bytesPerBubble = (statusBytes("VmHWM:") - rssBase) / double(n);
    // Floor: a bare CGAL build of the same weighted points, same run.
    {
        const Bubbles& b = foam.bubbles();
        std::vector<K::Weighted_point_3> pts(b.size());
        for (std::size_t i = 0; i < b.size(); ++i)
            pts[i] = K::Weighted_point_3(K::Point_3(b.x[i].x(), b.x[i].y(), b.x[i].z()), b.r[i] * b.r[i]);
        for (long k = 0; k < repeat; ++k)
        {
            const double t0 = now();
            BareRt rt(pts.begin(), pts.end());
            floor.push_back(now() - t0);
            if (rt.number_of_vertices() == 0 && !pts.empty()) return 1;
        }
    }
    const double f = median(floor), s = median(total);
    // JSON has no inf: an unlimited displacement is written as a string.
    const std::string maxDispText = std::isfinite(maxDisp) ? std::to_string(maxDisp) : "\"inf\"";
    std::printf("{\"phase\": \"step\", \"bubbles\": %ld, \"alive\": %zu, \"repeat\": %ld, \"h\": %g, \"preconditioner\": \"%s\", "
                "\"passes\": %ld, \"measure\": %ld, \"tolerance\": %g, \"max_displacement\": %s, \"floor_s\": %.4f, \"step_s\": %.4f, \"ratio\": %.3f, "
                "\"geometry_s\": %.4f, \"sampling_s\": %.4f, \"classification_s\": %.4f, \"forces_s\": %.4f, "
                "\"assembly_s\": %.4f, \"solve_s\": %.4f, \"walls_s\": %.4f, \"volume_s\": %.4f, \"topology_s\": %.4f, "
                "\"keep\": %ld, \"pcg_iterations\": %.0f, \"substeps\": %.0f, \"advance_s\": %.4f, \"frame\": %s, \"peak_bytes_per_bubble\": %.0f}\n",
                n, foam.bubbles().size(), repeat, h, pc.c_str(), passes, measure, tol, maxDispText.c_str(), f, s, f > 0 ? s / f : 0.0,
                median(geo), median(samp), median(cls), median(frc), median(asmb), median(solve), median(walls),
                median(vol), median(topo), keep, median(pcg), median(subs), median(adv), frame ? "true" : "false", bytesPerBubble);
    return 0;
}

} // namespace froth
