// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth dynamics — SI parameters (method.md §4–§7), defaults derived from
// physical properties (doc/parameters.md), scene presets.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "froth/Types.h"

namespace froth {

/// The physical properties the defaults are derived from.
struct PhysicalProperties
{
    Scalar sigma = 0.072;           ///< surface tension [N/m]
    Scalar rhoLiquid = 998.0;       ///< [kg/m^3]
    Scalar rhoGas = 1.2;            ///< [kg/m^3]
    Scalar muGas = 1.8e-5;          ///< gas dynamic viscosity [Pa s]
    Scalar muLiquid = 1e-3;         ///< liquid dynamic viscosity [Pa s]
    Scalar filmThickness = 1e-6;    ///< thickness of a draining film [m]
    Vec3 g = Vec3(0, 0, -9.81);     ///< gravity [m/s^2]
    Scalar bubbleRadius = 1e-3;     ///< reference bubble radius [m]
    Scalar liquidFraction = 0.05;   ///< liquid volume fraction of the foam
    Scalar referenceStep = 0.01;    ///< step the paper's laws were tuned at [s]
};

enum class Preconditioner { jacobi, blockJacobi, incompleteCholesky };
/// Every preconditioner, in the enumeration's order.
constexpr Preconditioner allPreconditioners[] = {Preconditioner::jacobi, Preconditioner::blockJacobi,
                                                 Preconditioner::incompleteCholesky};
/// The name of a preconditioner in the dictionary and on the command line.
const char* toString(Preconditioner p);
/// The preconditioner of that name; false if there is none.
bool preconditionerNamed(const std::string& name, Preconditioner& p);
/// Time integrator (method.md §5): backward Euler linearised once per step
/// (Baraff–Witkin, the default), or symplectic (semi-implicit) Euler as an
/// explicit baseline: no linear solve, sub-stepped to its stability limit.
enum class Integrator { implicitEuler, symplecticEuler };
/// Volume correction (method.md §6): a Newton step on all the power weights
/// at once (the default), or the paper's per-bubble relaxation of the radii.
enum class VolumeMethod { newton, relaxation };
/// Bursting law (method.md §7).
enum class BurstLaw { hazard, paper };
/// Where classification gets phi on a bubble's sphere: from the liquid field
/// at every sample, or from the tangent plane at the centre,
/// phi(x + r d) = phi(x) + r grad phi(x).d, which is exact for a flat surface
/// (error r^2 kappa / 2 for surface curvature kappa) and needs no query.
enum class SphereSampling { field, tangentPlane };
/// Drag law (froth/DragLaws.h): a constant C_D, or C_D of the bubble's
/// Reynolds (and Eötvös) number, clean or contaminated.
enum class DragLaw { constant, schillerNaumann, meiKlausnerLawrence, tomiyamaPure, tomiyamaContaminated };

struct Parameters
{
    // Physical constants used by the forces.
    Scalar rhoLiquid = 998.0, rhoGas = 1.2;
    Vec3 g = Vec3(0, 0, -9.81);
    Scalar muLiquid = 1e-3;         ///< [Pa s]: the drag laws' Reynolds number
    Scalar surfaceTension = 0.072;  ///< sigma [N/m]: Eötvös number, pinning

    // §4 forces; a force with a zero coefficient is not evaluated.
    Scalar wetness = 0.4;           ///< lambda, [0, 1]; at the liquid surface if drainageHeight > 0
    /// Wetness varying with height (drainage): a bubble's lambda goes
    /// linearly in phi from `wetness` at the liquid surface (phi <= 0) to
    /// `dryWetness` at phi >= drainageHeight; a contact uses the mean of its
    /// two bubbles'.  drainageHeight = 0: lambda = wetness everywhere.
    Scalar dryWetness = 0.0;        ///< lambda high in the foam, [0, 1]
    Scalar drainageHeight = 0;      ///< [m]; 0: constant wetness
    Scalar stiffness = 0.45;        ///< k [N/m]
    /// alpha [N]: the capillary attraction of two floating reference bubbles
    /// at contact.  Between surface bubbles i, j at distance d it is
    /// alpha (s_i V_i)(s_j V_j) / (V_ref / 2)^2 K1(d / l_c) / K1(2 r_ref / l_c)
    /// (s the submerged fraction): the flotation force of two menisci,
    /// equal and opposite.
    Scalar weakAttraction = 0;
    Scalar referenceRadius = 1e-3;  ///< r_ref of weakAttraction [m]
    Scalar capillaryLength = 2.7e-3; ///< l_c = sqrt(sigma / (rho_l g)) [m]
    /// C_D [-] of the constant law, c_drag = pi/2 C_D rho_l; 0: no drag
    /// (whatever the law).
    Scalar dragCoefficient = 0.5;
    /// Share of a sphere's potential flow that a bubble moving through the
    /// liquid induces at the others (froth/InducedFlow.h); 0: none.
    Scalar inducedFlow = 1;
    DragLaw dragLaw = DragLaw::constant;
    bool buoyancy = true;
    bool gravity = true;
    Scalar liquidAdhesion = 0.45;   ///< sigma_lad [N/m]
    Scalar solidAdhesion = 0;       ///< sigma_sad [N/m]
    Scalar solidAttraction = 0;     ///< beta [N m]
    Scalar solidAttractionRange = 5e-3; ///< beta acts where psi < range [m]
    /// Pinning on solids (contact-line hysteresis, doc/parameters.md): a
    /// bubble whose ball meets a solid resists sliding along it with up to
    /// F_pin = k sigma w (cos theta_r - cos theta_a), w = 2 sqrt(r^2 - psi^2)
    /// the width of its contact; below F_pin it creeps at most at v_s.
    Scalar pinningHysteresis = 0;   ///< cos theta_r - cos theta_a [-], [0, 2]; 0: no pinning
    Scalar pinningFactor = 24 / 31.00627668029982; ///< k [-]: 24/pi^3, a circular contact (Extrand & Gent)
    Scalar pinningCreep = 1e-5;     ///< v_s [m/s]
    Scalar viscousDamping = 0;      ///< c_vis [kg/s]
    Scalar laplacianDamping = 0;    ///< c_lap [kg/s]
    /// Film friction of a contact (Durian's bubble model): f_i = -b_ij (v_i - v_j)
    /// with b_ij = filmDamping R*^2, R* = r_i r_j / (r_i + r_j); from
    /// Reynolds lubrication of the film, filmDamping = 6 pi mu_l / h_film.
    Scalar filmDamping = 0;         ///< [kg/(m^2 s)]
    /// h_film [m]: the lubrication of a gap g between a bubble and what it
    /// approaches (a bubble, the free surface, a wall) is filmDamping R*^2
    /// h_film / max(g, h_film) (Reynolds), the film's once they touch.
    Scalar filmThickness = 1e-6;
    /// Yield of the film network (Princen & Kiss): sliding a film of area A
    /// between bubbles of mean radius R costs up to filmYield sigma / R A,
    /// a regularised Coulomb friction (addDamping); the soap preset's from
    /// its gas fraction phi = 1 - liquidFraction,
    /// filmYield = phi^(1/3) (-0.080 - 0.114 log10(1 - phi)).
    Scalar filmYield = 0;           ///< [-]

    // Mass.
    Scalar addedMass = 0.5;         ///< C_m for submerged volume
    Scalar filmMassFraction = 0.05; ///< film liquid per gas volume out of the liquid

    // Walls: no centre crosses psi = 0 (needs a SolidField).
    bool walls = true;

    // §5 integration.
    Integrator integrator = Integrator::implicitEuler;
    /// symplecticEuler: fraction (0, 1] of the estimated stability limit a
    /// sub-step may use.
    Scalar explicitSafety = 0.9;
    Scalar maxStep = 0.02;          ///< [s]
    Scalar minStep = 1e-6;          ///< retries stop here [s]
    Scalar maxDisplacement = 0.5;   ///< per step, in radii
    /// Bubbles with nothing within reach over an advance take their own
    /// steps outside the power diagram and the coupled solve
    /// (froth/LoneBubbles.h).
    bool loneBubbles = true;
    /// Where the limits of a few bubbles (the fast region) would cut the
    /// step of all, those bubbles take their own shorter steps over
    /// the foam's step, their neighbours moving as that step moved them
    /// (method.md §5, BubbleFoamMultirate.cpp).
    bool multirate = true;
    Preconditioner preconditioner = Preconditioner::blockJacobi;
    /// Relative residual.  The squeezed cluster's volume error is the same
    /// from 1e-10 to 1e-3, and its centres already part from a 1e-11 solve
    /// at 1e-6 (the cluster's discrete events amplify any difference); 1e-6
    /// costs 55 % more iterations than 1e-4 there, and the 16K step
    /// benchmark's sub-step 15 % more time (doc/speed-vs-error.md, PCG
    /// tolerance).
    Scalar pcgTolerance = 1e-4;
    int pcgMaxIterations = 1000;
    bool warmStart = true;

    // §6 volume correction.
    Scalar volumeCorrection = 20.0; ///< gamma [1/s]; gamma h is clamped to 1
    VolumeMethod volumeMethod = VolumeMethod::newton;
    int volumePasses = 1;
    /// The most of the volume error one pass may take away: gamma h is
    /// clamped to it (1: a full Newton step at the reference step).
    Scalar volumePassShare = 1.0;
    /// Marquardt damping of the Newton pass: J's diagonal and the right-hand
    /// side times 1 + volumeDamping (froth/VolumeCorrection.h); 0: the plain
    /// Newton step.
    Scalar volumeDamping = 0;
    Scalar solidVolumeFactor = 1.0; ///< paper: 2 (see doc/parameters.md)
    /// Measure volumes after the move, for the statistics: one more geometry
    /// per step, which the next step reuses.  Off, the error reported is the
    /// one before the last pass.
    bool measureVolumes = false;

    // §7 bursting and coalescing.
    BurstLaw burstLaw = BurstLaw::hazard;
    Scalar burstRate = 0;           ///< tau [1/(m s)]; 0: no bursting
    Scalar burstReferenceStep = 0.01; ///< h at which hazard == paper [s]
    /// Bubbles near a solid (psi < r + wallBurstDistance) burst at
    /// wallBurstFactor times the rate (a wetted wall feeds their films).
    Scalar wallBurstFactor = 1;     ///< [-], >= 0; 1: no wall effect
    Scalar wallBurstDistance = 0;   ///< [m] beyond touching
    /// Hanging bubbles: an air bubble whose cluster of contacts reaches
    /// neither the liquid nor a solid it touches bursts at the rate
    /// 1 / hangingTime (the films of a cluster cut off from the liquid
    /// drain with nothing to feed them; doc/parameters.md).  0: never.
    Scalar hangingTime = 0;         ///< [s]
    bool coalesce = true;
    std::uint64_t seed = 1;

    int sphereSamples = 32;         ///< classification samples per sphere
    SphereSampling sphereSampling = SphereSampling::field;

    /// Defaults from physics (doc/parameters.md).
    static Parameters fromPhysics(const PhysicalProperties& p = PhysicalProperties());
    /// "coke", "beer", "soap", "pouringWater".
    static Parameters preset(const std::string& name);
    static std::vector<std::string> presetNames();

    /// Throws InvalidInput naming the first bad parameter.
    void validate() const;

    Scalar dragFactor() const; ///< c_drag = pi/2 C_D rho_l [kg/m^3]
    /// Wetness of a bubble whose centre is at signed distance phi from the
    /// liquid surface (phi = +inf without a liquid: dry).
    Scalar wetnessAt(Scalar phi) const;
    /// Does the wetness vary with height?
    bool drainage() const { return drainageHeight > 0 && dryWetness != wetness; }
};

} // namespace froth
