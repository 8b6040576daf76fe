// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth dynamics — the forces of method.md §4, one model per source file
// (src/forces/).  Each adds its force and, when treated implicitly, its
// Jacobian blocks; a model is called only when the scene configures it.
#pragma once

#include <cmath>
#include <vector>

#include "froth/Bubbles.h"
#include "froth/Parameters.h"
#include "froth/Topology.h"

namespace froth {

/// Fields sampled at the bubble centres and the per-bubble quantities that
/// several forces share.  Without a liquid phi = +inf (all air), without a
/// solid psi = +inf.
struct BubbleSamples
{
    std::vector<Scalar> phi, psi;
    std::vector<Vec3> gradPhi, gradPsi, u;
    /// Distance to the container (walls; SolidField::sampleContainer) and
    /// its gradient: psi itself unless the container has non-solid parts.
    std::vector<Scalar> wall;
    std::vector<Vec3> gradWall;
    /// Submerged fraction of the ball (cap below phi = 0), in [0, 1]: fades
    /// buoyancy, drag and added mass continuously across the surface.
    std::vector<Scalar> submerged;
    /// Surface weight in [0, 1]: W(phi/r) times the exposed part of the wet
    /// sphere samples; > 0 exactly for surface bubbles.  Fades the surface
    /// forces continuously across class changes.
    std::vector<Scalar> surfaceWeight;
    bool hasLiquid = false, hasVelocity = false, hasSolid = false;
};

/// Force and Jacobian accumulators.  Diagonal blocks per bubble; the
/// off-diagonal blocks live on the contacts (same order as Topology::contacts):
/// dfdxEdge[e] = ∂f_i/∂x_j (= ∂f_j/∂x_i); ∂f_i/∂v_j = dfdvEdge[e] I +
/// dfdvEdgeNormal[e] n nᵀ, n along x_i - x_j; dfdvApproach[e] n nᵀ for
/// Topology::approaching[e].
struct ForceAccumulator
{
    std::vector<Vec3> f;
    std::vector<Mat3> dfdx, dfdv;
    std::vector<Mat3> dfdxEdge;
    std::vector<Scalar> dfdvEdge, dfdvEdgeNormal, dfdvApproach;
    void reset(std::size_t n, std::size_t contacts, std::size_t approaching = 0);
};

struct ForceInput
{
    const Bubbles& b;
    const Topology& topo;
    const BubbleSamples& s;
    const Parameters& p;
    const std::vector<Scalar>& volume; ///< gas volume used by body forces (V0)
    /// The step the forces are integrated over (0: none known).  The film
    /// friction against the free surface acts on a bubble whose path over
    /// it enters the surface band, with the window where the path gets
    /// closest to the surface: an implicit step then cannot carry a bubble
    /// through the band before its film starts to drain.
    Scalar lookahead = 0;
    /// Per bubble, instead of lookahead (may be null).
    const std::vector<Scalar>* lookaheads = nullptr;
};

/// Reynolds lubrication of a film drained to a gap g: h_film / max(g, h_film),
/// 1 once the two touch (g <= h_film).
inline Scalar lubrication(Scalar gap, Scalar hFilm) { return gap <= hFilm ? 1 : hFilm / gap; }

/// Rest length l_ij (method.md §4.1).
inline Scalar restLength(Scalar ri, Scalar rj, Scalar wetness)
{
    return std::sqrt(ri * ri + rj * rj + (3.0 * wetness - 1.0) * ri * rj);
}

/// The share of the spring force that a film of this area carries: its area
/// over that of the lens of an isolated pair (radii ri, rj) at the rest
/// length l, in [0, 1].
Scalar filmShare(Scalar area, Scalar ri, Scalar rj, Scalar l);

/// Wetness of a contact from its bubbles' (drainage): the mean, so that
/// l_ij is symmetric and lies between the rest lengths of either wetness.
inline Scalar pairWetness(Scalar lambdaI, Scalar lambdaJ) { return 0.5 * (lambdaI + lambdaJ); }

/// Submerged volume fraction of a ball of radius r whose centre is at signed
/// distance phi from a plane surface (negative: below).
Scalar submergedFraction(Scalar phi, Scalar r);
/// Window that fades surface forces to zero at |phi| = r: (1 - (phi/r)^2)^2.
Scalar surfaceWindow(Scalar phi, Scalar r);
/// Window of a bubble's contact with a solid at distance psi: 1 with the
/// centre on the wall (psi <= 0), fading as (1 - (psi/r)^2)^2 to 0 where the
/// ball leaves it (psi = r).
Scalar solidWindow(Scalar psi, Scalar r);

// §4.1 strong interaction (implicit in x), §4.2 weak interaction (explicit).
void addStrongInteraction(const ForceInput& in, ForceAccumulator& out);
void addWeakInteraction(const ForceInput& in, ForceAccumulator& out);
// §4.3 drag (implicit in v), §4.4 buoyancy, §4.5 liquid adhesion (implicit in x).
void addDrag(const ForceInput& in, ForceAccumulator& out);
void addBuoyancy(const ForceInput& in, ForceAccumulator& out);
void addLiquidAdhesion(const ForceInput& in, ForceAccumulator& out);
// §4.6 solid adhesion (implicit in x), §4.7 solid attraction (explicit).
void addSolidAdhesion(const ForceInput& in, ForceAccumulator& out);
void addSolidAttraction(const ForceInput& in, ForceAccumulator& out);
// §4.8 gravity, damping (implicit in v).
void addGravity(const ForceInput& in, ForceAccumulator& out);
void addDamping(const ForceInput& in, ForceAccumulator& out);
// Contact-line pinning on solids (implicit in v): after all the others,
// whose sum it holds a bubble against.
void addPinning(const ForceInput& in, ForceAccumulator& out);
/// The pinning force F_pin [N] of a bubble of radius r whose centre is at
/// distance psi from a solid (0 where its ball does not meet it).
Scalar pinningForce(const Parameters& p, Scalar r, Scalar psi);

/// Gravitational and inertial mass (method.md §4 "Mass"): the weight is
/// that of the gas plus, out of the liquid, the film liquid; the inertia adds
/// C_m rho_l V for the submerged part.
Scalar gravitationalMass(const Parameters& p, Scalar V, Scalar submerged);
Scalar inertialMass(const Parameters& p, Scalar V, Scalar submerged);

/// Terminal rise velocity [m/s] of a submerged bubble of radius r in a still
/// liquid: the speed at which drag (under the configured law) and viscous
/// damping balance buoyancy minus the gas weight (inf if nothing resists;
/// 0 if nothing lifts).
Scalar terminalVelocity(const Parameters& p, Scalar r);
/// The force they balance there: buoyancy minus weight [N] (may be <= 0).
Scalar terminalDrag(const Parameters& p, Scalar r);

/// Calls every configured force, in the order of froth/ForceTable.h.
void computeForces(const ForceInput& in, ForceAccumulator& out);

} // namespace froth
