// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
#include "SurfaceBenchmark.h"

#include <froth/FoamSurface.h>
#include <froth/PowerDiagram.h>
#include <froth/RandomFoam.h>

#include <algorithm>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace froth {

namespace {

// CPU seconds of this (single-threaded) process: on a shared, loaded
// machine wall-clock times mostly measure the other processes.
double now() { return double(std::clock()) / CLOCKS_PER_SEC; }

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

int usage(const std::string& error)
{
    std::fprintf(stderr,
                 "frothBench --phase surface: %s\n"
                 "usage: frothBench --phase surface --bubbles N [--level L] [--repeat R] [--seed S] [--out FILE.ply]\n",
                 error.c_str());
    return 2;
}

} // namespace

int runSurfaceBenchmark(int argc, char** argv)
{
    long n = -1, level = 2, repeat = 3, seed = 1;
    std::string out = "frothBench-surface.ply";
    bool keep = false;
    for (int k = 1; k < argc; ++k)
    {
        const std::string a = argv[k];
        if (a == "--help" || a == "-h") return usage("help");
        if (k + 1 >= argc) return usage("missing value for " + a);
        const char* v = argv[++k];
        char* end = nullptr;
        if (a == "--phase") continue;
        if (a == "--out")
        {
            out = v;
            keep = true;
            continue;
        }
        const long x = std::strtol(v, &end, 10);
        if (!*v || *end) return usage("invalid value '" + std::string(v) + "' for " + a);
        if (a == "--bubbles") n = x;
        else if (a == "--level") level = x;
        else if (a == "--repeat") repeat = x;
        else if (a == "--seed") seed = x;
        else return usage("unknown argument '" + a + "'");
    }
    if (n < 1) return usage("--bubbles must be >= 1");
    if (level < 0 || level > 6) return usage("--level must be in 0 .. 6");
    if (repeat < 1) return usage("--repeat must be >= 1");

    const RandomFoam f = makeRandomFoam(std::size_t(n), std::uint64_t(seed));
    std::vector<Eigen::Vector3d> x(f.r.size());
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = {f.x[i], f.y[i], f.z[i]};
    std::vector<double> tDiagram, tSurface, tPly;
    std::size_t faces = 0, points = 0, bytes = 0;
    for (long rep = 0; rep < repeat; ++rep)
    {
        const double t0 = now();
        PowerDiagram pd;
        pd.build(x, f.r);
        pd.computeContacts();
        const double t1 = now();
        SurfaceOptions opt;
        opt.level = int(level);
        const FoamSurface s = foamSurface(pd, x, f.r, opt);
        const double t2 = now();
        {
            std::ofstream os(out, std::ios::binary);
            writePly(os, s);
            os.flush();
            bytes = std::size_t(os.tellp());
        }
        const double t3 = now();
        faces = s.numFaces();
        points = s.numPoints();
        tDiagram.push_back(t1 - t0);
        tSurface.push_back(t2 - t1);
        tPly.push_back(t3 - t2);
        std::printf("{\"rep\": %ld, \"diagram_s\": %.4f, \"surface_s\": %.4f, \"ply_s\": %.4f}\n", rep, t1 - t0,
                    t2 - t1, t3 - t2);
    }
    if (!keep) std::remove(out.c_str());
    const double d = median(tDiagram), s = median(tSurface), p = median(tPly);
    std::printf("{\"phase\": \"surface\", \"bubbles\": %ld, \"level\": %ld, \"repeat\": %ld, \"seed\": %ld, "
                "\"diagram_s\": %.4f, \"surface_s\": %.4f, \"ply_s\": %.4f, \"total_s\": %.4f, \"faces\": %zu, "
                "\"points\": %zu, \"ply_bytes\": %zu}\n",
                n, level, repeat, seed, d, s, p, d + s + p, faces, points, bytes);
    return 0;
}

} // namespace froth
