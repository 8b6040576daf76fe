// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// frothBench --scene soap4k|coke16k|coke100k — the paper's timing scenes.
//
// Rebuilt from the paper's text (§7): the container, the liquid depth, the
// bubble sizes and counts, and how the bubbles enter.  BubbleFoam only, in a
// still liquid with a flat surface (FlatLiquid, BoxContainer open at the
// top), one BubbleFoam::advance(1/30 s) per frame, one core.  Each scene has an
// entry phase (soap: fed in at the floor at 2,000 bubbles/s; coke: released
// at random in the liquid at t = 0) with the preset's bursting, then a rest
// phase with no feeding and no bursting.
//
// The scenes are froth::paperScene (apps/common/PaperScenes.h).
// Per frame one JSON line; at the end a summary line ("summary": true).
// What they measure (doc/speed-vs-error.md, "The paper's scenes"):
//   seconds             the advance (the foam's own timers, not the checks)
//   cpu_s               the process's CPU time over the advance (one
//                       thread: on a loaded machine, the time the frame
//                       costs, where seconds counts the waits too)
//   substeps, pcg       sub-steps and PCG iterations of the frame
//   geometry_s .. topology_s, lone_s  the advance's time by phase
//                       (froth::PhaseTimes); fast_s the fast regions' own
//                       steps, whose phases the others count too
//   retries, geometries the steps retried shorter, and the geometries
//                       computed (the fast regions' and clusters' own too)
//   speed_ratio         the largest |v| / v_t(r) over the bubbles, v_t the
//                       terminal rise velocity of that size under the drag
//                       law in use (froth::terminalVelocity)
//   speed_ratio_cluster the same over the largest v_t in the bubble's
//                       cluster (contacts): a small bubble carried by a
//                       large one rises at the pair's speed, and with a drag
//                       on every bubble no cluster outruns its fastest member
//   slip_ratio          the largest |v - u| / v_t(r), u the liquid's velocity
//                       at the centre: the flow the others induce
//                       (froth/InducedFlow.h), which carries small bubbles
//   lone, lone_steps    lone bubbles (froth/LoneBubbles.h) and their steps
//   fast_regions, fast_bubbles, fast_neighbours, fast_steps  sub-steps with
//                       a fast region (froth/BubbleFoam.h, multirate), its
//                       bubbles and the neighbours moved with them, summed
//                       over those sub-steps, and the region's own steps
//   clusters, cluster_bubbles, cluster_steps  clusters apart that took their
//                       own steps over the frame, their bubbles and sub-steps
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
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "PaperScenes.h"

namespace froth {

namespace {

double cpuSeconds()
{
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

double median(std::vector<double> v)
{
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int usage(const std::string& why)
{
    std::fprintf(stderr,
                 "frothBench --scene: %s\n"
                 "usage: frothBench --scene soap4k|coke16k|coke100k [--entry SECONDS] [--rest SECONDS]\n"
                 "       [--bubbles N] [--seed S] [--volumes every|end] [--max-displacement RADII]\n"
                 "       [--volume-passes N] [--induced-flow SHARE] [--multirate 0|1]\n"
                 "       [--max-step SECONDS] [--pass-share SHARE] [--volume-damping MU] [--pcg-tolerance TOL]\n",
                 why.c_str());
    return 2;
}

} // namespace

int runSceneBenchmark(int argc, char** argv)
{
    std::string name, volumes = "every";
    long seed = 1, bubbles = -1;
    double entry = -1, rest = -1, maxDisp = -1, flow = -1;
    long multirate = -1;
    double maxStep = -1, passShare = -1, pcgTolerance = -1, damping = -1;
    long passes = -1;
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
        else if (a == "--volume-passes") passes = std::strtol(v, &end, 10);
        else if (a == "--induced-flow") flow = std::strtod(v, &end);
        else if (a == "--multirate") multirate = std::strtol(v, &end, 10);
        else if (a == "--max-step") maxStep = std::strtod(v, &end);
        else if (a == "--pass-share") passShare = std::strtod(v, &end);
        else if (a == "--volume-damping") damping = std::strtod(v, &end);
        else if (a == "--pcg-tolerance") pcgTolerance = std::strtod(v, &end);
        else return usage("unknown option " + a);
        if (!end || *end) return usage("bad value '" + std::string(v) + "' for " + a);
    }
    PaperScene sc = paperScene(name);
    if (sc.name.empty()) return usage("unknown scene '" + name + "' (soap4k, coke16k, coke100k)");
    if (volumes != "every" && volumes != "end") return usage("--volumes must be every or end");
    if (entry >= 0) sc.entry = entry;
    if (rest >= 0) sc.rest = rest;
    if (bubbles > 0) sc.bubbles = std::size_t(bubbles);
    Parameters p = Parameters::preset(sc.preset);
    if (maxDisp > 0) p.maxDisplacement = maxDisp;
    if (passes >= 0) p.volumePasses = int(passes);
    if (flow >= 0) p.inducedFlow = flow;
    if (multirate >= 0) p.multirate = multirate != 0;
    if (maxStep > 0) p.maxStep = maxStep;
    if (passShare > 0) p.volumePassShare = passShare;
    if (damping >= 0) p.volumeDamping = damping;
    if (pcgTolerance > 0) p.pcgTolerance = pcgTolerance;
    PaperSceneRun run(sc, p, std::uint64_t(seed));

    const long frames = run.entryFrames() + long(std::lround(sc.rest * 30));
    std::vector<double> seconds, cpuTimes, substeps, substepsLater, pcg;
    Scalar worstSpeed = 0, worstSpeedCluster = 0, worstSlip = 0, worstVolume = 0;
    double keptEntry = 0, geomEntry = 0, keptRest = 0, geomRest = 0;
    FrameCheck last;
    for (long f = 0; f < frames; ++f)
    {
        const bool resting = run.resting();
        const double cpu0 = cpuSeconds();
        const StepStats st = run.frame();
        const double cpu = cpuSeconds() - cpu0;
        const FrameCheck c = run.check(volumes == "every" || f + 1 == frames);
        last = c;
        worstSpeed = std::max(worstSpeed, c.speedRatio);
        worstSpeedCluster = std::max(worstSpeedCluster, c.speedRatioCluster);
        worstSlip = std::max(worstSlip, c.slipRatio);
        worstVolume = std::max(worstVolume, c.volMax);
        seconds.push_back(st.seconds.total);
        cpuTimes.push_back(cpu);
        substeps.push_back(st.substeps);
        if ((f + 1) / 30.0 > 1.0 + 1e-9) substepsLater.push_back(st.substeps);
        pcg.push_back(st.pcgIterations);
        (resting ? keptRest : keptEntry) += st.triangulationsKept;
        (resting ? geomRest : geomEntry) += st.geometries;
        std::printf("{\"scene\": \"%s\", \"frame\": %ld, \"t\": %.4f, \"phase\": \"%s\", \"seconds\": %.4f, "
                    "\"cpu_s\": %.4f, \"geometry_s\": %.4f, \"solve_s\": %.4f, \"lone_s\": %.4f, \"fast_s\": %.4f, \"sampling_s\": %.4f, \"classification_s\": %.4f, \"forces_s\": %.4f, \"assembly_s\": %.4f, \"volume_s\": %.4f, \"topology_s\": %.4f, \"substeps\": %d, \"retries\": %d, \"geometries\": %d, \"pcg\": %d, "
                    "\"lone\": %zu, \"lone_steps\": %zu, \"clusters\": %zu, \"cluster_bubbles\": %zu, \"cluster_steps\": %zu, "
                    "\"fast_regions\": %zu, \"fast_bubbles\": %zu, \"fast_neighbours\": %zu, \"fast_steps\": %zu, \"alive\": %zu, \"liquid\": %zu, \"surface\": %zu, \"air\": %zu, "
                    "\"contacts\": %zu, \"speed_ratio\": %.3f, \"speed_ratio_cluster\": %.3f, \"slip_ratio\": %.3f, \"fastest\": [\"%s\", %.4g, %.4g], "
                    "\"restless\": %.4f, \"vol_p50\": %.4g, \"vol_p99\": %.4g, \"vol_max\": %.4g, \"below_half\": %zu, "
                    "\"hidden\": %zu, \"layers\": %.2f, \"kept\": %.3f, \"repairs\": %zu, \"burst\": %llu, \"merged\": %llu}\n",
                    sc.name.c_str(), f, run.foam().time(), resting ? "rest" : "entry", st.seconds.total, cpu, st.seconds.geometry,
                    st.seconds.solve, st.seconds.lone, st.seconds.fast, st.seconds.sampling, st.seconds.classification, st.seconds.forces, st.seconds.assembly, st.seconds.volume, st.seconds.topology, st.substeps, st.retries, st.geometries, st.pcgIterations, st.lone, st.loneSteps, st.clusters, st.clusterBubbles, st.clusterSteps,
                    st.fastRegions, st.fastBubbles, st.fastNeighbours, st.fastSteps, st.alive, st.liquid, st.surface, st.air, st.contacts, c.speedRatio, c.speedRatioCluster, c.slipRatio,
                    toString(c.fastestClass), c.fastestHeight, c.fastestRadius, c.restless, c.volP50, c.volP99, c.volMax,
                    c.belowHalf, c.hidden, c.layers, st.geometries ? double(st.triangulationsKept) / st.geometries : 0.0,
                    st.triangulationRepairs, (unsigned long long)st.delta.burst, (unsigned long long)st.delta.merged);
        std::fflush(stdout);
    }
    const double maxSeconds = seconds.empty() ? 0 : *std::max_element(seconds.begin(), seconds.end());
    const double maxSub = substeps.empty() ? 0 : *std::max_element(substeps.begin(), substeps.end());
    const BubbleFoam& foam = run.foam();
    std::printf("{\"scene\": \"%s\", \"summary\": true, \"bubbles\": %zu, \"frames\": %ld, \"seconds_median\": %.4f, "
                "\"seconds_max\": %.4f, \"cpu_median\": %.4f, \"cpu_max\": %.4f, \"substeps_median\": %.1f, \"substeps_median_after_1s\": %.1f, \"substeps_max\": %.0f, "
                "\"substeps_first\": %.0f, \"pcg_median\": %.0f, \"speed_ratio_max\": %.3f, \"speed_ratio_cluster_max\": %.3f, \"slip_ratio_max\": %.3f, "
                "\"restless_end\": %.4f, \"vol_p50_end\": %.4g, \"vol_p99_end\": %.4g, \"vol_max_end\": %.4g, \"vol_max_run\": %.4g, "
                "\"below_half_end\": %zu, \"hidden_end\": %zu, \"layers_end\": %.2f, \"kept_entry\": %.3f, \"kept_rest\": %.3f, "
                "\"alive_end\": %zu, \"balanced\": %s}\n",
                sc.name.c_str(), sc.bubbles, frames, median(seconds), maxSeconds, median(cpuTimes),
                cpuTimes.empty() ? 0.0 : *std::max_element(cpuTimes.begin(), cpuTimes.end()), median(substeps), median(substepsLater), maxSub,
                substeps.empty() ? 0.0 : substeps[0], median(pcg), worstSpeed, worstSpeedCluster, worstSlip, last.restless, last.volP50,
                last.volP99, last.volMax, worstVolume, last.belowHalf, last.hidden, last.layers,
                geomEntry ? keptEntry / geomEntry : 0.0, geomRest ? keptRest / geomRest : 0.0, foam.bubbles().size(),
                foam.balanced() ? "true" : "false");
    return foam.balanced() ? 0 : 1;
}

} // namespace froth
