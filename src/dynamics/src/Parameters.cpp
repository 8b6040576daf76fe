// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Defaults from physical properties; the derivation is doc/parameters.md.
#include "froth/Parameters.h"

#include "froth/ForceTable.h"

#include <cmath>
#include <sstream>

namespace froth {

namespace {

void positive(const char* name, Scalar v)
{
    if (!(v > 0) || !std::isfinite(v))
    {
        std::ostringstream s;
        s << "parameter " << name << " = " << v << ": must be positive and finite";
        throw InvalidInput(name, s.str());
    }
}
void nonNegative(const char* name, Scalar v)
{
    if (!(v >= 0) || !std::isfinite(v))
    {
        std::ostringstream s;
        s << "parameter " << name << " = " << v << ": must be >= 0 and finite";
        throw InvalidInput(name, s.str());
    }
}
} // namespace

Scalar Parameters::dragFactor() const { return 0.5 * pi * dragCoefficient * rhoLiquid; }

Scalar Parameters::wetnessAt(Scalar phi) const
{
    if (!drainage()) return wetness;
    if (!(phi > 0)) return wetness;                 // in the liquid (NaN: wet, the default side)
    if (!(phi < drainageHeight)) return dryWetness; // also phi = +inf
    return wetness + (dryWetness - wetness) * (phi / drainageHeight);
}

Parameters Parameters::fromPhysics(const PhysicalProperties& q)
{
    positive("sigma", q.sigma);
    positive("rhoLiquid", q.rhoLiquid);
    nonNegative("rhoGas", q.rhoGas);
    nonNegative("muGas", q.muGas);
    nonNegative("muLiquid", q.muLiquid);
    positive("filmThickness", q.filmThickness);
    positive("bubbleRadius", q.bubbleRadius);
    nonNegative("liquidFraction", q.liquidFraction);
    positive("referenceStep", q.referenceStep);
    if (!q.g.allFinite()) throw InvalidInput("g", "parameter g: must be finite");

    Parameters p;
    const Scalar r = q.bubbleRadius, V = 4.0 / 3.0 * pi * r * r * r, g = q.g.norm();
    p.rhoLiquid = q.rhoLiquid;
    p.rhoGas = q.rhoGas;
    p.g = q.g;
    p.muLiquid = q.muLiquid;
    p.surfaceTension = q.sigma;
    // A film of area pi r delta under the Laplace pressure 2 sigma / r.
    p.stiffness = 2 * pi * q.sigma;
    // Meniscus restoring force of the same scale for a floating bubble.
    p.liquidAdhesion = 2 * pi * q.sigma;
    p.solidAdhesion = 0; // hydrophilic walls are a scene choice (presets)
    // Lateral capillary (flotation) attraction of two floating bubbles: each
    // presses on the surface with the buoyancy of its submerged half,
    // W = rho_l g V / 2, and two such menisci attract with
    // F(d) = W_i W_j K1(d / l_c) / (2 pi sigma l_c), l_c the capillary length
    // (Kralchevsky & Nagayama; doc/parameters.md).  The paper's law
    // alpha r_j / d matches it at the contact of two reference bubbles, d = 2 r.
    p.weakAttraction = 0;
    p.referenceRadius = r;
    p.capillaryLength = 1; // no gravity: no menisci (and no attraction)
    if (g > 0)
    {
        const Scalar lc = std::sqrt(q.sigma / (q.rhoLiquid * g)), W = 0.5 * q.rhoLiquid * g * V;
        p.capillaryLength = lc;
        p.weakAttraction = W * W * std::cyl_bessel_k(1.0, 2 * r / lc) / (2 * pi * q.sigma * lc);
    }
    p.solidAttraction = p.weakAttraction * r;
    p.solidAttractionRange = 5 * r;
    p.dragCoefficient = 0.5;
    p.addedMass = 0.5;
    p.filmMassFraction = q.liquidFraction;
    p.viscousDamping = 6 * pi * q.muGas * r;
    const Scalar m = (q.rhoGas + p.addedMass * q.rhoLiquid) * V;
    p.laplacianDamping = 2 * 0.5 * std::sqrt(p.stiffness * m);
    // Two bubbles in contact squeeze or shear the liquid of their film:
    // Reynolds lubrication between spheres, 6 pi mu R*^2 / h (doc/parameters.md).
    p.filmDamping = 6 * pi * q.muLiquid / q.filmThickness;
    p.filmThickness = q.filmThickness;
    p.maxStep = 2 * q.referenceStep;
    p.volumeCorrection = 1.0 / q.referenceStep; // gamma h = 1 at the reference step
    p.burstRate = 0.1;
    p.burstReferenceStep = q.referenceStep;
    return p;
}

const char* toString(Preconditioner p)
{
    switch (p)
    {
        case Preconditioner::jacobi: return "jacobi";
        case Preconditioner::blockJacobi: return "blockJacobi";
        case Preconditioner::incompleteCholesky: return "incompleteCholesky";
    }
    return "?";
}

bool preconditionerNamed(const std::string& name, Preconditioner& p)
{
    for (const Preconditioner q : allPreconditioners)
        if (name == toString(q))
        {
            p = q;
            return true;
        }
    return false;
}

std::vector<std::string> Parameters::presetNames() { return {"coke", "beer", "soap", "pouringWater"}; }

Parameters Parameters::preset(const std::string& name)
{
    PhysicalProperties q;
    Parameters p;
    if (name == "coke")
    {
        // Sugared carbonated water, 0.4-1.25 mm bubbles that cluster on the
        // surface and pop within seconds.
        q.sigma = 0.07; q.rhoLiquid = 1040; q.bubbleRadius = 0.4e-3; q.liquidFraction = 0.1;
        p = fromPhysics(q);
        // Small bubbles whose surface the liquid's impurities immobilise.
        p.dragLaw = DragLaw::tomiyamaContaminated;
        p.wetness = 0.4;        // one lambda for all: coke bubbles do not pile up (paper)
        // Bubbles nucleate on the glass and stay where the wall holds them
        // against buoyancy (the bottom): the same meniscus scale as the
        // liquid adhesion, 2 pi sigma.
        p.solidAdhesion = 2 * pi * q.sigma;
        // Born on the glass, with a contact line there: contact-angle
        // hysteresis of water on a drinking glass, theta_r ~ 15 deg,
        // theta_a ~ 30 deg, holds bubbles up to r ~ 0.50 mm on the side
        // walls, nine in ten of those that nucleate (doc/parameters.md).
        p.pinningHysteresis = 0.1;
        p.burstRate = 2.0;      // median lifetime ~4 s at 0.5 mm
        p.hangingTime = 0.1;    // a weak film with nothing to feed it
        // Steps of a radius of relative motion, with a second volume pass on
        // the moved foam: the coke 16K scene takes a third of the sub-steps
        // of half a radius and one pass, less time, and a tenth of the
        // volume error (doc/speed-vs-error.md, the paper's scenes).
        p.maxDisplacement = 1.0;
        p.volumePasses = 2;
        // A calm 30 Hz frame in one sub-step: the limits on relative motion,
        // crossings and contact changes still cut the steps that need it.
        p.maxStep = 1.0 / 30;
        // Each pass takes at most half of a bubble's own volume error, and
        // much less of the raft's nearly singular modes: undamped, at steps
        // of a frame, squeezed bubbles of the coke 16K scene's surface raft
        // swing between the per-pass bounds (froth/VolumeCorrection.h,
        // doc/speed-vs-error.md).
        p.volumePassShare = 0.5;
        p.volumeDamping = 0.3;
    }
    else if (name == "beer")
    {
        // Proteins stabilise a wet, long-lived foam head of small bubbles.
        q.sigma = 0.045; q.rhoLiquid = 1010; q.bubbleRadius = 0.3e-3; q.liquidFraction = 0.15;
        p = fromPhysics(q);
        p.dragLaw = DragLaw::tomiyamaContaminated; // the proteins coat the bubbles
        p.wetness = 0.7;
        p.burstRate = 0.02;     // median lifetime ~50 s
        p.hangingTime = 1;      // protein films, cut off from the head
    }
    else if (name == "soap")
    {
        // Dish-soap foam: large, dry bubbles that pile up and stick to walls.
        q.sigma = 0.03; q.rhoLiquid = 1000; q.bubbleRadius = 3e-3; q.liquidFraction = 0.01;
        p = fromPhysics(q);
        p.dragLaw = DragLaw::tomiyamaContaminated; // surfactant-laden
        // Wet at the liquid surface, drained higher up (doc/parameters.md):
        // lambda 0.5 -> 0.2 over five bubble diameters.  Not drier: below
        // ~0.2 the pull of a new contact, k (r_i + r_j - l), squeezes a tall
        // pile faster than the volume correction restores it, radii inflate
        // and the pile collapses (a constant 0.1 does it within a second).
        p.wetness = 0.5;
        p.dryWetness = 0.2;
        p.drainageHeight = 10 * q.bubbleRadius;
        p.solidAdhesion = 2 * pi * q.sigma;
        p.solidAttraction = p.weakAttraction * q.bubbleRadius;
        p.burstRate = 0.01;     // median lifetime ~20 s
        p.hangingTime = 2;      // soap films drain for seconds before they break
        // The wetting film on the wall feeds the films that touch it: a
        // third of the rate within one radius of the wall (paper: "reduced
        // tau, especially close to solid walls").
        p.wallBurstFactor = 1.0 / 3.0;
        p.wallBurstDistance = q.bubbleRadius;
        // A dry foam holds a shear stress before its films slide: Princen
        // and Kiss's tau_y = sigma / R32 phi^(1/3) Y(phi), Y = -0.080 -
        // 0.114 log10(1 - phi), at the gas fraction phi = 1 - liquidFraction
        // (doc/parameters.md, Film yield).  Without it the pile slumps.
        {
            const Scalar phi = 1 - q.liquidFraction;
            p.filmYield = std::cbrt(phi) * std::max<Scalar>(0, -0.080 - 0.114 * std::log10(1 - phi));
        }
    }
    else if (name == "pouringWater")
    {
        // Clean water: bubbles rise, reach the surface and burst at once.
        q.sigma = 0.072; q.rhoLiquid = 998; q.bubbleRadius = 1.5e-3; q.liquidFraction = 0.05;
        p = fromPhysics(q);
        // No surfactant to hold a film is none to immobilise a surface either.
        p.dragLaw = DragLaw::tomiyamaPure;
        p.wetness = 0.8;
        p.burstRate = 50;       // median lifetime ~0.4 s
        // A water film without surfactant breaks within milliseconds once
        // nothing feeds it: within a reference step.
        p.hangingTime = q.referenceStep;
    }
    else
    {
        std::string names;
        for (const auto& n : presetNames()) names += " " + n;
        throw InvalidInput("preset '" + name + "': unknown (known:" + names + ")");
    }
    p.validate();
    return p;
}

void Parameters::validate() const
{
    positive("rhoLiquid", rhoLiquid);
    nonNegative("rhoGas", rhoGas);
    if (!g.allFinite()) throw InvalidInput("g", "parameter g: must be finite");
    if (dragLaw == DragLaw::constant) nonNegative("muLiquid", muLiquid);
    else positive("muLiquid", muLiquid); // the Reynolds number
    positive("surfaceTension", surfaceTension);
    // The force models' own coefficients (froth/ForceTable.h).
    for (const ForceModel& m : forceModels()) m.check(*this);
    positive("referenceRadius", referenceRadius);
    positive("capillaryLength", capillaryLength);
    positive("filmThickness", filmThickness);
    nonNegative("addedMass", addedMass);
    nonNegative("filmMassFraction", filmMassFraction);
    if (!(rhoGas > 0 || addedMass > 0 || filmMassFraction > 0))
        throw InvalidInput("rhoGas", "parameters rhoGas, addedMass, filmMassFraction: all zero gives massless bubbles");
    positive("maxStep", maxStep);
    positive("minStep", minStep);
    if (minStep > maxStep) throw InvalidInput("minStep", "parameter minStep: must not exceed maxStep");
    if (!(maxDisplacement > 0))
        throw InvalidInput("maxDisplacement", "parameter maxDisplacement: must be positive (inf allowed)");
    if (!(explicitSafety > 0 && explicitSafety <= 1))
    {
        std::ostringstream s;
        s << "parameter explicitSafety = " << explicitSafety << ": must lie in (0, 1]";
        throw InvalidInput("explicitSafety", s.str());
    }
    positive("pcgTolerance", pcgTolerance);
    if (pcgMaxIterations < 1) throw InvalidInput("pcgMaxIterations", "parameter pcgMaxIterations: must be >= 1");
    nonNegative("volumeCorrection", volumeCorrection);
    if (volumePasses < 0 || volumePasses > 100)
        throw InvalidInput("volumePasses", "parameter volumePasses: must lie in [0, 100]");
    nonNegative("volumeDamping", volumeDamping);
    if (!(volumePassShare > 0 && volumePassShare <= 1))
        throw InvalidInput("volumePassShare", "parameter volumePassShare: must lie in (0, 1]");
    positive("solidVolumeFactor", solidVolumeFactor);
    nonNegative("burstRate", burstRate);
    positive("burstReferenceStep", burstReferenceStep);
    nonNegative("wallBurstFactor", wallBurstFactor);
    nonNegative("wallBurstDistance", wallBurstDistance);
    nonNegative("hangingTime", hangingTime);
    if (sphereSamples < 4 || sphereSamples > 4096)
        throw InvalidInput("sphereSamples", "parameter sphereSamples: must lie in [4, 4096]");
}

} // namespace froth
