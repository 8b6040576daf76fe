// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// frothBench — timings of the foam core.
//
//   frothBench --phase geometry --bubbles N [--repeat R] [--seed S] [--threads T] [--jitter J]
//   frothBench --phase step ...   (froth::runStepBenchmark, StepBenchmark.h)
//   frothBench --phase surface ...   (surface output per frame, SurfaceBenchmark.h)
//   frothBench --scene soap4k|coke16k|coke100k ...   (the paper's scenes, SceneBenchmark.h)
//   frothBench --soak [--bubbles N] [--substeps S] ... (a long run's memory and bookkeeping, SoakBenchmark.h)
//
// BubbleFoam: froth::makeRandomFoam(N, S) (RandomFoam.h: truncated log-normal radii
// over a 12x range, random sequential addition with overlapping hard cores:
// dense, ~9 contacts per bubble).  Per repetition it times
//   triangulation_s      PowerDiagram::build (CGAL regular triangulation, info = index)
//   contacts_s           computeContacts()
//   volumes_s            computeVolumes()
//   contacts_volumes_s   computeContactsAndVolumes() (one sweep; what a solver calls)
//   films_s              computeFilmAreas()
//   update_s             PowerDiagram::update after every centre moved by up
//                        to --jitter radii (default 1e-3) and every radius
//                        changed by up to jitter/10: the step-to-step cost
//                        when the triangulation is kept (certified), or a
//                        rebuild when it is not (update_kept says which)
//   floor_s              a bare CGAL Regular_triangulation_3 (EPICK, default
//                        bases, range insert) of the same weighted points
// and prints one JSON object per repetition, then a summary object of
// medians: geometry_s = triangulation + contacts_volumes (films excluded),
// ratio = geometry_s / floor_s, ratio_paired = median of the per-repetition
// ratios (robust to load changes on a shared machine), bytes_per_bubble =
// peak RSS increase (VmHWM) of the first repetition's PowerDiagram work / N
// (measured before any floor build).  --threads 2 splits the sweeps over two
// threads (default 1; the floor is always single-threaded).  The generator is
// slow at 1M bubbles (tens of seconds, not timed).
#include <froth/PowerDiagram.h>
#include <froth/RandomFoam.h>
#include "SceneBenchmark.h"
#include "SoakBenchmark.h"
#include "StepBenchmark.h"
#include "SurfaceBenchmark.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Regular_triangulation_3<K> BareRt;

double now()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Peak resident set size in bytes (VmHWM), 0 if unavailable.
double peakRss()
{
    std::ifstream f("/proc/self/status");
    std::string line;
    while (std::getline(f, line))
        if (line.compare(0, 6, "VmHWM:") == 0) return 1024.0 * std::atof(line.c_str() + 6);
    return 0.0;
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

[[noreturn]] void usage(const std::string& error)
{
    std::fprintf(stderr,
                 "frothBench: %s\n"
                 "usage: frothBench --phase geometry --bubbles N [--repeat R] [--seed S] [--threads 1|2] [--jitter RADII]\n"
                 "       frothBench --phase step --bubbles N [options of the step benchmark]\n"
                 "       frothBench --phase surface --bubbles N [--level L] [--repeat R] [--seed S] [--out FILE.ply]\n"
                 "       frothBench --scene soap4k|coke16k|coke100k [options of the scene benchmark]\n"
                 "       frothBench --soak [--bubbles N] [--substeps S] [--warmup S] [--every A] [--seed K]\n",
                 error.c_str());
    std::exit(2);
}

long parseInt(const std::string& name, const char* text, long lo, long hi)
{
    char* end = nullptr;
    const long v = std::strtol(text, &end, 10);
    if (!*text || *end || v < lo || v > hi)
        usage("invalid value '" + std::string(text) + "' for " + name + " (an integer in [" + std::to_string(lo) +
              ", " + std::to_string(hi) + "])");
    return v;
}

} // namespace

int main(int argc, char** argv)
{
    // --phase step: whole time steps of the dynamics, with its own options.
    for (int k = 1; k + 1 < argc; ++k)
        if (std::string(argv[k]) == "--phase" && std::string(argv[k + 1]) == "step")
        {
            return froth::runStepBenchmark(argc, argv);
        }
    // --phase surface: one frame of foam surface output (SurfaceBenchmark.h).
    for (int k = 1; k + 1 < argc; ++k)
        if (std::string(argv[k]) == "--phase" && std::string(argv[k + 1]) == "surface")
        {
            return froth::runSurfaceBenchmark(argc, argv);
        }
    // --soak: a long run's memory and bookkeeping (SoakBenchmark.h).
    for (int k = 1; k < argc; ++k)
        if (std::string(argv[k]) == "--soak") return froth::runSoakBenchmark(argc, argv);
    // --scene: the paper's timing scenes (SceneBenchmark.h).
    for (int k = 1; k < argc; ++k)
        if (std::string(argv[k]) == "--scene")
        {
            return froth::runSceneBenchmark(argc, argv);
        }
    std::string phase;
    long bubbles = -1, repeat = 3, seed = 1, threads = 1;
    double jitter = 1e-3;
    for (int k = 1; k < argc; ++k)
    {
        const std::string a = argv[k];
        if (a == "--help" || a == "-h") usage("help");
        if (k + 1 >= argc) usage("missing value for " + a);
        const char* v = argv[++k];
        if (a == "--phase")
            phase = v;
        else if (a == "--bubbles")
            bubbles = parseInt(a, v, 1, 100000000);
        else if (a == "--repeat")
            repeat = parseInt(a, v, 1, 1000);
        else if (a == "--threads")
            threads = parseInt(a, v, 1, 2);
        else if (a == "--seed")
            seed = parseInt(a, v, 0, 2147483647);
        else if (a == "--jitter")
        {
            char* end = nullptr;
            jitter = std::strtod(v, &end);
            if (!end || *end || !(jitter >= 0 && jitter <= 1)) usage("--jitter must be a number in [0, 1] (radii)");
        }
        else
            usage("unknown argument '" + a + "'");
    }
    if (phase.empty()) usage("--phase is required");
    if (phase != "geometry")
        usage("phase '" + phase + "' is not implemented yet (available: geometry, step)");
    if (bubbles < 0) usage("--bubbles is required");

    const std::size_t n = std::size_t(bubbles);
    const froth::RandomFoam foam = froth::makeRandomFoam(n, std::uint64_t(seed));
    std::vector<K::Weighted_point_3> points;
    points.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
        points.emplace_back(K::Point_3(foam.x[i], foam.y[i], foam.z[i]), foam.r[i] * foam.r[i]);

    const double rssBase = peakRss();
    double bytesPerBubble = 0.0;
    std::vector<double> tTri, tCon, tVol, tConVol, tFilm, tFloor, tGeom, tUpd;
    int kept = 0;
    std::size_t repairs = 0;
    // The same foam a small step later (deterministic, seed-dependent).
    froth::RandomFoam moved = foam;
    {
        std::uint64_t state = std::uint64_t(seed) * 0x9E3779B97F4A7C15ull + 1;
        auto u = [&state] {
            state = state * 6364136223846793005ull + 1442695040888963407ull;
            return double(state >> 11) / double(1ull << 53) * 2.0 - 1.0;
        };
        for (std::size_t i = 0; i < n; ++i)
        {
            moved.x[i] += jitter * foam.r[i] * u();
            moved.y[i] += jitter * foam.r[i] * u();
            moved.z[i] += jitter * foam.r[i] * u();
            moved.r[i] *= 1.0 + 0.1 * jitter * u();
        }
    }
    double contactsPerBubble = 0.0;
    std::size_t hidden = 0, weak = 0;
    for (long rep = 0; rep < repeat; ++rep)
    {
        double t0, t1;
        // Alternate which build goes first (allocator and page-cache state
        // favour the second); repetition 0 runs ours first so that the peak
        // RSS it leaves is ours alone.
        auto ours = [&] {
            froth::PowerDiagram pd;
            pd.setThreads(int(threads));
            t0 = now();
            pd.build(n, foam.x.data(), foam.y.data(), foam.z.data(), foam.r.data());
            t1 = now();
            tTri.push_back(t1 - t0);
            t0 = now();
            pd.computeContactsAndVolumes();
            t1 = now();
            tConVol.push_back(t1 - t0);
            t0 = now();
            pd.computeContacts();
            t1 = now();
            tCon.push_back(t1 - t0);
            t0 = now();
            pd.computeVolumes();
            t1 = now();
            tVol.push_back(t1 - t0);
            t0 = now();
            pd.computeFilmAreas();
            t1 = now();
            tFilm.push_back(t1 - t0);
            tGeom.push_back(tTri.back() + tConVol.back());
            contactsPerBubble = 2.0 * double(pd.contacts().size()) / double(n);
            hidden = pd.hidden().size();
            weak = pd.weakNeighbours().size();
            if (rep == 0) bytesPerBubble = (peakRss() - rssBase) / double(n);
            t0 = now();
            kept += pd.update(n, moved.x.data(), moved.y.data(), moved.z.data(), moved.r.data());
            t1 = now();
            tUpd.push_back(t1 - t0);
            repairs = pd.lastRepairs();
        };
        auto bare = [&] {
            t0 = now();
            BareRt rt(points.begin(), points.end());
            t1 = now();
            tFloor.push_back(t1 - t0);
            if (rt.number_of_vertices() + hidden != n)
                std::fprintf(stderr, "frothBench: floor and PowerDiagram disagree on the vertex count\n");
        };
        if (rep % 2 == 0)
        {
            ours();
            bare();
        }
        else
        {
            bare();
            ours();
        }
        std::printf("{\"rep\": %ld, \"triangulation_s\": %.4f, \"contacts_s\": %.4f, \"volumes_s\": %.4f, "
                    "\"contacts_volumes_s\": %.4f, \"films_s\": %.4f, \"geometry_s\": %.4f, \"update_s\": %.4f, \"floor_s\": %.4f}\n",
                    rep, tTri.back(), tCon.back(), tVol.back(), tConVol.back(), tFilm.back(), tGeom.back(),
                    tUpd.back(), tFloor.back());
        std::fflush(stdout);
    }
    const double floorS = median(tFloor), geomS = median(tGeom);
    // Per-repetition ratios: the floor and ours run back to back, so load
    // changes on a shared machine mostly cancel in them.
    std::vector<double> paired;
    for (std::size_t k = 0; k < tGeom.size(); ++k) paired.push_back(tGeom[k] / tFloor[k]);
    std::printf("{\"phase\": \"geometry\", \"bubbles\": %zu, \"repeat\": %ld, \"seed\": %ld, \"threads\": %ld, \"floor_s\": %.4f, "
                "\"geometry_s\": %.4f, \"ratio\": %.3f, \"ratio_paired\": %.3f, \"triangulation_s\": %.4f, \"contacts_s\": %.4f, "
                "\"volumes_s\": %.4f, \"contacts_volumes_s\": %.4f, \"films_s\": %.4f, "
                "\"bytes_per_bubble\": %.0f, \"contacts_per_bubble\": %.3f, \"weak_neighbours\": %zu, "
                "\"hidden\": %zu, \"jitter\": %g, \"update_s\": %.4f, \"update_kept\": %.2f, \"update_repairs\": %zu, \"update_ratio\": %.3f}\n",
                n, repeat, seed, threads, floorS, geomS, geomS / floorS, median(paired), median(tTri), median(tCon), median(tVol),
                median(tConVol), median(tFilm), bytesPerBubble, contactsPerBubble, weak, hidden, jitter, median(tUpd),
                double(kept) / double(repeat), repairs, (median(tUpd) + median(tConVol)) / floorS);
    return 0;
}
