// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth dynamics — the foam: state, injection, removal, and the step of
// method.md §5–§7 (geometry, classification, forces, implicit solve, walls,
// volume correction, bursting and coalescing) with adaptive sub-stepping.
//
// Typical driver (the function object):
//     froth::BubbleFoam foam(froth::Parameters::preset("beer"));
//     auto ids = foam.inject(x, v, r, &cells);
//     FieldNeeds need = foam.needs();   // which fields to build and sample
//     StepStats s = foam.advance(&liquid, &solid, deltaT);  // sub-cycles
#pragma once

#include <array>
#include <memory>
#include <unordered_map>
#include <vector>

#include "froth/Bubbles.h"
#include "froth/Forces.h"
#include "froth/LinearSystem.h"
#include "froth/LoneBubbles.h"
#include "froth/Parameters.h"
#include "froth/Sampling.h"
#include "froth/StepLimits.h"
#include "froth/Topology.h"

namespace froth {

struct VolumeJacobian; // froth/VolumeCorrection.h

/// Cumulative bookkeeping: injected == alive + burst + merged + left + killed.
struct Counters
{
    std::uint64_t injected = 0, burst = 0, merged = 0, left = 0, killed = 0;
    std::uint64_t removed() const { return burst + merged + left + killed; }
};

/// Seconds per phase (summed over sub-steps).
struct PhaseTimes
{
    double geometry = 0, sampling = 0, classification = 0, forces = 0, assembly = 0, solve = 0,
           walls = 0, volume = 0, topology = 0, lone = 0, total = 0;
    /// The fast regions' own steps, whose phases the others count too.
    double fast = 0;
    void add(const PhaseTimes& o);
};

struct StepStats
{
    Scalar time = 0;          ///< foam time after the call
    Scalar dt = 0;            ///< time advanced
    int substeps = 0, retries = 0;
    /// Lone bubbles (froth/LoneBubbles.h): the most in a sub-step, and their
    /// own steps summed.
    std::size_t lone = 0, loneSteps = 0;
    /// Clusters that took their own steps over the advance (apart from
    /// everything else, as the lone bubbles), their bubbles and sub-steps.
    std::size_t clusters = 0, clusterBubbles = 0, clusterSteps = 0;
    /// Fast regions (Parameters::multirate): the sub-steps that had one, their
    /// fast bubbles and neighbours moved with them summed, and their own steps.
    std::size_t fastRegions = 0, fastBubbles = 0, fastNeighbours = 0, fastSteps = 0;
    std::size_t alive = 0, liquid = 0, surface = 0, air = 0;
    std::size_t contacts = 0, weakNeighbours = 0, hidden = 0;
    Counters total;           ///< cumulative
    Counters delta;           ///< during this call
    /// Worst over sub-steps of the relative volume error |V_i - V0_i| / V0_i
    /// of the states the sub-steps start from (before their measured volume
    /// passes); with measureVolumes, of the states after every sub-step's
    /// last pass.
    Scalar maxVolumeError = 0, meanVolumeError = 0;
    Scalar maxVolumeErrorBeforeCorrection = 0; ///< after the move, before the first pass
    int pcgIterations = 0, pcgMaxIterations = 0;
    bool pcgConverged = true; ///< every accepted sub-step converged
    Scalar maxSpeed = 0, kineticEnergy = 0;
    /// Geometry computations, how many moved the last triangulation instead
    /// of rebuilding it, and the vertices those reinserted.
    int geometries = 0, triangulationsKept = 0;
    std::size_t triangulationRepairs = 0;
    PhaseTimes seconds;
};

/// Orthonormal normals of the walls a bubble rests against (<= 3: a corner).
struct WallNormals
{
    Vec3 n[3];
    int count = 0;
    void add(const Vec3& normal);
    void clear() { count = 0; }
};

class BubbleFoam
{
public:
    explicit BubbleFoam(const Parameters& p, std::unique_ptr<Geometry> geometry = makePowerDiagramGeometry());

    const Parameters& parameters() const { return p_; }
    /// Changes parameters between steps (validated).
    void setParameters(const Parameters& p);
    /// Which fields advance() will sample (FieldNeeds).
    FieldNeeds needs() const;

    /// Adds bubbles (radius > 0, finite centre and velocity; checked, nothing
    /// added on error); V0 = 4/3 pi r^3.  hints may be null.  Returns the ids.
    std::vector<BubbleId> inject(const std::vector<Vec3>& x, const std::vector<Vec3>& v,
                                 const std::vector<Scalar>& r, const std::vector<Hint>* hints = nullptr);
    BubbleId inject(const Vec3& x, const Vec3& v, Scalar r, Hint hint = -1);
    /// Removes bubbles by id (why: left or killed), counted; unknown ids are
    /// ignored.  Returns how many were removed.
    std::size_t remove(const std::vector<BubbleId>& ids, Removal why);

    /// Advances by dt in sub-steps of at most maxStep, adapted (halved on a
    /// failed solve or too large a displacement, grown again after).
    StepStats advance(const LiquidField* liquid, const SolidField* solid, Scalar dt);
    /// Advances the foam time to t (no-op if t <= time()).
    StepStats advanceTo(const LiquidField* liquid, const SolidField* solid, Scalar t);

    const Bubbles& bubbles() const { return b_; }
    const Counters& counters() const { return counters_; }
    const Topology& topology() const { return topo_; }
    /// Surface weights and samples of the last sub-step (diagnostics).
    const BubbleSamples& samples() const { return s_; }
    Scalar time() const { return time_; }
    std::uint64_t stepCount() const { return step_; }
    /// Index of a bubble id, or -1 (a linear search: indices are not in id order;
    /// they change when bubbles are removed or the foam is re-sorted in space).
    std::ptrdiff_t indexOf(BubbleId id) const;
    /// True if injected == alive + removed.
    bool balanced() const { return counters_.injected == b_.size() + counters_.removed(); }

    /// Everything a restart needs: bubbles (ids, ages, V0, velocities, radii,
    /// classes, touchedSolid, hints, last Δv), counters, the step counter that
    /// keys the random numbers, the next id, the time, the step suggestion,
    /// the last step's length and the walls each bubble rests against (a
    /// bubble in a corner keeps its constraints across a restore: the
    /// parallel broadcast restores every advance).
    struct State
    {
        Bubbles bubbles;
        Counters counters;
        std::uint64_t step = 0;
        BubbleId nextId = 0;
        Scalar time = 0;
        Scalar nextStep = 0; ///< adaptive step suggestion (0: maxStep)
        Scalar lastStep = 0; ///< the last sub-step's length, which dv belongs to (0: none)
        /// One per bubble, or empty (none remembered).
        std::vector<WallNormals> wallNormals;
        /// The radii at which the last volume pass measured the foam, one
        /// per bubble, or empty (none carried): the next step's geometry is
        /// that one, its volumes carried to the radii (correctMeasuredVolumes).
        std::vector<Scalar> measuredRadii;
    };
    State state() const;
    void restore(const State& s);

private:
    /// One sub-step of at most h (Substep.cpp); returns the step it took.
    Scalar substep(const LiquidField* liquid, const SolidField* solid, Scalar h, StepStats& st);
    // Its phases, in order.
    void measureGeometry(bool withVolumes, StepStats& st);
    /// measureVolumes: a geometry of the corrected state, its volume error.
    void measureState(StepStats& st);
    void classifyBubbles(const LiquidField* liquid, StepStats& st);
    void accumulateForces(Scalar h, StepStats& st);
    void constrainWalls();
    Scalar solveVelocities(Scalar h, Vector& dv, int& retries, StepStats& st);
    /// Moves by h with v + dv; returns the factor of the next step.
    Scalar moveBubbles(Scalar h, Vector& dv, int retries);
    /// Advances the clock by h; next: the next step's suggestion.
    void finishSubstep(Scalar h, Scalar next, StepStats& st);
    /// Moves the lone bubbles of dt out of b_ into lone; foamPlace and
    /// lonePlace: the places in the foam's order of those left and taken;
    /// loneFlow: the flow the others induced at the lone ones, which they
    /// keep over dt (froth/InducedFlow.h).
    /// maxGroup > 1: also clusters of up to that many that nothing else can
    /// reach (froth/LoneBubbles.h, findApartGroups), their group in groups.
    void splitLone(const LiquidField* liquid, const SolidField* solid, Scalar dt, Bubbles& lone,
                   std::vector<std::int32_t>& foamPlace, std::vector<std::int32_t>& lonePlace,
                   std::vector<Vec3>& loneFlow, StepStats& st, std::size_t maxGroup = 1, std::vector<std::int32_t>* groups = nullptr);
    /// Whether the bubbles whose limits a step of h at v + dv breaks (marked
    /// in fast_) can take shorter steps of their own over it (multirate).
    bool fastRegion(Scalar h, const Vector& dv);
    /// The most bubbles a fast region may have (0: no multirate here).
    std::size_t maxFastBubbles() const;
    /// Advances the fast bubbles of the step just taken again, from x0 and
    /// v0, in steps of their own over h, their neighbours moving as the step
    /// moved them (BubbleFoamMultirate.cpp).
    void advanceFast(const LiquidField* liquid, const SolidField* solid, Scalar h, const std::vector<Vec3>& x0,
                     const std::vector<Vec3>& v0, StepStats& st);
    /// Advances the members of one cluster by dt as a foam of their own.
    void advanceCluster(const LiquidField* liquid, const SolidField* solid, Scalar dt, Bubbles& cluster,
                        std::vector<std::uint8_t>& keep, StepStats& st);
    /// Which lone bubbles survive an advance of dt (burst and hanging, on
    /// draws of their own; counted).
    std::vector<std::uint8_t> burstLone(const Bubbles& lone, Scalar dt);
    /// The bubbles lone over a whole advance, apart from its sub-steps.
    struct IntervalLone
    {
        Bubbles bubbles;
        std::vector<std::int32_t> place;                    ///< of each, in the foam's order
        std::vector<std::int32_t> group;                    ///< of each (findApartGroups)
        std::vector<Vec3> flow;                             ///< induced at each at the split
        Scalar lastStep = 0;                                ///< the foam's, which their dv belongs to
        std::unordered_map<BubbleId, std::int32_t> foamPlace; ///< of the others, by id
        std::size_t size = 0;                               ///< the foam's before the split
    };
    void splitLoneInterval(const LiquidField* liquid, const SolidField* solid, Scalar dt, IntervalLone& apart,
                           StepStats& st);
    /// Advances them by dt on their own and puts them back at their places.
    void mergeLoneInterval(const LiquidField* liquid, const SolidField* solid, Scalar dt, IntervalLone& apart,
                           StepStats& st);
    /// Advances them by dt on their own, bursts them, and appends them to b_.
    void advanceLone(const LiquidField* liquid, const SolidField* solid, Scalar dt, Bubbles& lone, StepStats& st);
    void sampleCentres(const LiquidField* liquid, const SolidField* solid, StepStats& st);
    void enforceWalls(const SolidField& solid, const std::vector<Vec3>& x0, StepStats& st);
    void topologyChanges(Scalar h, StepStats& st);
    void computeGeometry(bool withVolumes, StepStats& st);
    /// restore(): the carried geometry of a state, from its measured radii.
    void remeasure(const std::vector<Scalar>& measuredRadii);
    /// The geometry measured at rMeasured serves the current radii.
    void carryGeometry(std::vector<Scalar> rMeasured, const VolumeJacobian& measured);
    /// The volume correction (method.md §6): the pass on the moved foam with
    /// the geometry measured before the move (xMeasured), and passes that
    /// measure the foam.
    void correctMovedVolumes(const std::vector<Vec3>& xMeasured, Scalar h, StepStats& st);
    void correctMeasuredVolumes(Scalar h, int passes, bool carry, StepStats& st);
    /// At the interval's end: the last sub-step's measured passes (carry:
    /// their geometry serves the next interval).
    void finishVolumes(const SolidField* solid, bool carry, StepStats& st);
    /// Per-bubble solid volume factor (Parameters::solidVolumeFactor near a solid).
    std::vector<Scalar> solidFactors() const;
    void removeIndices(const std::vector<std::uint8_t>& keep);
    void reorder();

    Parameters p_;
    std::unique_ptr<Geometry> geometry_;
    Bubbles b_;
    Topology topo_;
    bool topoValid_ = false;
    /// Lone bubbles kept in the foam proper while a carried geometry serves
    /// it (splitLone), and bubbles apart that the interval's last volume
    /// passes measure with it (finishVolumes): at most this share of it.
    static constexpr Scalar maxKeptLoneShare = 0.1;
    /// topo_ measured at these radii before the last measured volume pass,
    /// its volumes carried to the current ones; empty: topo_ measured the
    /// state as it is (or is not valid).
    std::vector<Scalar> measuredRadii_;
    /// The last sub-step's measured volume passes wait for this one's
    /// geometry (correctMeasuredVolumes), or for the interval's end
    /// (finishVolumes).
    bool measuredPassesDue_ = false;
    Adjacency adj_;
    BubbleSamples s_;
    std::vector<std::uint8_t> exposed_;
    ForceAccumulator forces_;
    LinearSystem system_;
    Counters counters_;
    std::uint64_t step_ = 0;
    BubbleId nextId_ = 0;
    Scalar time_ = 0;
    Scalar hNext_ = 0;
    Scalar lastStep_ = 0; // the last accepted sub-step (its dv is the warm start)
    std::vector<Vec3> directions_;
    std::vector<WallNormals> wallNormals_;
    std::vector<Mat3> wallP_; // a sub-step's wall projectors (kept: 72 bytes a bubble)
    std::vector<Scalar> mass_; // a sub-step's inertial masses
    std::vector<Vec3> xMoved_; // the centres before the move (for the walls)
    StepLimits limits_;
    // The fields at the centres x, as the last split sampled them (phi,
    // grad phi and u with a liquid, the container's distance with a solid);
    // a sub-step at the same centres takes them from here.
    struct CentreSamples
    {
        std::vector<Vec3> x, gradPhi, u, gradWall;
        std::vector<Vec3> flow; ///< the others' induced flow (InducedFlow.h), empty without u
        std::vector<Scalar> phi, wall;
        bool liquid = false, solid = false;
    };
    CentreSamples centres_;
    // Whether an advance splits off clusters apart (not in a cluster's own foam).
    bool splitClusters_ = true;
    // Multirate: the bubbles of the sub-step's fast region (1), or empty; in
    // a fast region's own foam, the neighbours that move as the foam's step
    // moved them (1) and their velocities.
    std::vector<std::uint8_t> fast_, pinned_;
    std::vector<Vec3> pinnedVelocity_;
    Scalar fastFirst_ = 0; // the fast region's first step: one that fits all its limits
    // The induced flow at each bubble in the sub-step's samples (empty:
    // none), and, in a fast region's own foam, the one the whole foam gave.
    std::vector<Vec3> flow_, givenFlow_;
    // While a sub-step is split: the places in the foam's order of the foam
    // proper's bubbles and of the lone ones (LoneBubbles.h).
    std::vector<std::int32_t> foamPlace_, lonePlace_;
    std::vector<Vec3> loneFlow_;
};

} // namespace froth
