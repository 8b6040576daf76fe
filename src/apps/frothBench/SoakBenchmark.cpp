// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// frothBench --soak — a long run of the foam: memory, NaN and bookkeeping.
//
// The coke16k scene's bubbles and preset (apps/common/PaperScenes.h) in 3 cm
// of liquid, the floor sized for 20 % gas, the coke preset's bursting, the
// bubbles released at random in the liquid.  Every advance of one maximal step
// (0.02 s, cut into sub-steps as the foam needs) first tops the foam up to
// --bubbles at random free places in the bottom half of the liquid, and
// every tenth advance kills 0.1 % of the bubbles at random
// (BubbleFoam::remove): injection, bursting, coalescence and removal all
// run.  After each advance it checks
//   bookkeeping  injected == alive + burst + merged + left + killed, and the
//                advance's own deltas: alive before + injected - removed ==
//                alive after, the foam's injected == what was injected, ids
//                unique;
//   finite       every centre, velocity and radius, and the volume error;
// and reads the resident memory (/proc/self/statm) after the warm-up
// (--warmup sub-steps, default 30 %: the foam forms at the surface over the
// first few hundred, and its arrays grow with it) and at the end: it must
// grow by less than 1 %.  One JSON line every --every advances, a summary line at the
// end ("summary": true); the exit status is 1 if a check failed.
#include "SoakBenchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unordered_map>
#include <vector>

#include <unistd.h>

#include "PaperScenes.h"

namespace froth {

namespace {

int usage(const std::string& why)
{
    std::fprintf(stderr,
                 "frothBench --soak: %s\n"
                 "usage: frothBench --soak [--bubbles N] [--substeps S] [--warmup S] [--every A] [--seed K]\n",
                 why.c_str());
    return 2;
}

double residentBytes()
{
    FILE* f = std::fopen("/proc/self/statm", "r");
    if (!f) return 0;
    long size = 0, resident = 0;
    const int got = std::fscanf(f, "%ld %ld", &size, &resident);
    std::fclose(f);
    return got == 2 ? double(resident) * double(sysconf(_SC_PAGESIZE)) : 0.0;
}

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

} // namespace

int runSoakBenchmark(int argc, char** argv)
{
    long bubbles = 100000, substeps = 1000, warmup = -1, every = 10, seed = 1;
    for (int k = 1; k < argc; ++k)
    {
        const std::string a = argv[k];
        if (a == "--soak") continue;
        if (k + 1 >= argc) return usage("missing value after " + a);
        const char* v = argv[++k];
        char* end = nullptr;
        long x = std::strtol(v, &end, 10);
        if (!end || *end || x < 0) return usage("bad value '" + std::string(v) + "' for " + a);
        if (a == "--bubbles") bubbles = std::max(1L, x);
        else if (a == "--substeps") substeps = std::max(1L, x);
        else if (a == "--warmup") warmup = x;
        else if (a == "--every") every = std::max(1L, x);
        else if (a == "--seed") seed = x;
        else return usage("unknown option " + a);
    }
    if (warmup < 0) warmup = 3 * substeps / 10;

    // The coke16k scene's bubbles and preset in 3 cm of liquid, the floor
    // sized for a gas fraction of 20 %: bubbles reach the surface within a
    // few hundred sub-steps and burst there while new ones rise.
    PaperScene sc = paperScene("coke16k");
    sc.level = 0.03;
    const Scalar meanVolume = 4 * pi / 3 * (std::pow(sc.rMax, 3) - std::pow(sc.rMin, 3)) /
                              (3 * std::log(sc.rMax / sc.rMin));
    const Scalar side = std::sqrt(Scalar(bubbles) * meanVolume / (0.2 * sc.level));
    sc.hi = Vec3(side, side, 2 * sc.level);
    const Parameters p = Parameters::preset(sc.preset);
    BubbleFoam foam(p);
    const FlatLiquid liquid = FlatLiquid::still(sc.level);
    const BoxContainer box(sc.lo, sc.hi, true);

    std::uint64_t rng = std::uint64_t(seed) * 0x2545F4914F6CDD1Dull;
    auto uniform = [&rng] {
        std::uint64_t z = (rng += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return double((z ^ (z >> 31)) >> 11) / double(1ull << 53);
    };
    std::uint64_t injected = 0;
    // Tops the foam up to `bubbles` at free places below zTop (50 tries each).
    auto topUp = [&](Scalar zTop) {
        const std::size_t alive = foam.bubbles().size();
        if (alive >= std::size_t(bubbles)) return std::size_t(0);
        FreePlaces places(foam.bubbles(), sc.rMax);
        std::vector<Vec3> x;
        std::vector<Scalar> r;
        for (std::size_t k = alive; k < std::size_t(bubbles); ++k)
        {
            const Scalar rk = sc.rMin * std::pow(sc.rMax / sc.rMin, uniform());
            for (int t = 0; t < 50; ++t)
            {
                const Vec3 c(sc.lo[0] + rk + uniform() * (side - 2 * rk), sc.lo[1] + rk + uniform() * (side - 2 * rk),
                             sc.lo[2] + rk + uniform() * (zTop - sc.lo[2] - 2 * rk));
                if (!places.free(c, rk)) continue;
                places.add(c, rk);
                x.push_back(c);
                r.push_back(rk);
                break;
            }
        }
        foam.inject(x, std::vector<Vec3>(x.size(), Vec3::Zero()), r);
        injected += x.size();
        return x.size();
    };
    topUp(sc.level);

    long done = 0, advances = 0, bookkeepingErrors = 0, nonFinite = 0;
    double rssWarm = 0, rssEnd = 0, rssMin = 1e300, rssMax = 0, seconds = 0;
    std::uint64_t killed = 0;
    std::string firstError;
    auto error = [&](long& count, const std::string& what) {
        if (count++ == 0 && firstError.empty()) firstError = what + " at sub-step " + std::to_string(done);
    };
    while (done < substeps)
    {
        const std::size_t before = foam.bubbles().size();
        const std::size_t in = topUp(sc.lo[2] + 0.5 * (sc.level - sc.lo[2]));
        std::size_t out = 0;
        if (advances % 10 == 9)
        {
            std::vector<BubbleId> ids;
            for (BubbleId id : foam.bubbles().id)
                if (uniform() < 1e-3) ids.push_back(id);
            out = foam.remove(ids, Removal::killed);
            killed += out;
        }
        const double t0 = now();
        const StepStats st = foam.advance(&liquid, &box, p.maxStep);
        seconds += now() - t0;
        ++advances;
        done += st.substeps;

        const Bubbles& b = foam.bubbles();
        const Counters& c = foam.counters();
        if (!foam.balanced()) error(bookkeepingErrors, "injected != alive + removed");
        if (c.injected != injected) error(bookkeepingErrors, "the foam's injected count differs from the injections");
        if (c.killed != killed) error(bookkeepingErrors, "the foam's killed count differs from the removals");
        if (before + in - out - st.delta.removed() != b.size())
            error(bookkeepingErrors, "alive before + injected - removed != alive after");
        {
            std::vector<BubbleId> ids = b.id;
            std::sort(ids.begin(), ids.end());
            if (std::adjacent_find(ids.begin(), ids.end()) != ids.end()) error(bookkeepingErrors, "duplicate ids");
        }
        bool finite = std::isfinite(st.maxVolumeError);
        for (std::size_t i = 0; i < b.size() && finite; ++i)
            finite = b.x[i].allFinite() && b.v[i].allFinite() && std::isfinite(b.r[i]) && b.r[i] > 0;
        if (!finite) error(nonFinite, "a non-finite centre, velocity, radius or volume error");

        const double rss = residentBytes();
        if (done >= warmup)
        {
            if (rssWarm == 0) rssWarm = rss;
            rssMin = std::min(rssMin, rss);
            rssMax = std::max(rssMax, rss);
        }
        rssEnd = rss;
        if (advances % every == 0 || done >= substeps)
            std::printf("{\"soak\": true, \"advance\": %ld, \"substeps\": %ld, \"t\": %.4f, \"alive\": %zu, "
                        "\"injected\": %llu, \"burst\": %llu, \"merged\": %llu, \"killed\": %llu, \"left\": %llu, "
                        "\"rss_mb\": %.2f, \"seconds\": %.1f, \"vol_max\": %.3g, \"balanced\": %s}\n",
                        advances, done, foam.time(), b.size(), (unsigned long long)c.injected,
                        (unsigned long long)c.burst, (unsigned long long)c.merged, (unsigned long long)c.killed,
                        (unsigned long long)c.left, rss / 1048576.0, seconds, st.maxVolumeError,
                        foam.balanced() ? "true" : "false");
        std::fflush(stdout);
    }
    const Counters& c = foam.counters();
    const double growth = rssWarm > 0 ? (rssEnd - rssWarm) / rssWarm : 0;
    const bool pass = bookkeepingErrors == 0 && nonFinite == 0 && growth < 0.01 && c.burst > 0;
    std::printf("{\"soak\": true, \"summary\": true, \"bubbles\": %ld, \"substeps\": %ld, \"advances\": %ld, "
                "\"warmup_substeps\": %ld, \"t\": %.4f, \"alive\": %zu, \"injected\": %llu, \"burst\": %llu, "
                "\"merged\": %llu, \"killed\": %llu, \"left\": %llu, \"rss_warm_mb\": %.2f, \"rss_end_mb\": %.2f, "
                "\"rss_min_mb\": %.2f, \"rss_max_mb\": %.2f, \"rss_growth\": %.5f, \"bookkeeping_errors\": %ld, "
                "\"non_finite\": %ld, \"seconds\": %.1f, \"seconds_per_substep\": %.4f, \"first_error\": \"%s\", "
                "\"pass\": %s}\n",
                bubbles, done, advances, warmup, foam.time(), foam.bubbles().size(),
                (unsigned long long)c.injected, (unsigned long long)c.burst, (unsigned long long)c.merged,
                (unsigned long long)c.killed, (unsigned long long)c.left, rssWarm / 1048576.0, rssEnd / 1048576.0,
                rssMin / 1048576.0, rssMax / 1048576.0, growth, bookkeepingErrors, nonFinite, seconds,
                done ? seconds / done : 0.0, firstError.c_str(), pass ? "true" : "false");
    return pass ? 0 : 1;
}

} // namespace froth
