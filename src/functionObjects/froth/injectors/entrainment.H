/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
Class
    Foam::bubbleInjectors::entrainment

Description
    Bubbles entrained by the flow where the VOF interface is broken or
    strained: the trapped-air and wave-crest potentials of Ihmsen et al.
    2012 ("Unified spray, foam and bubbles for particle-based fluids"),
    which whitewater tools use, evaluated on the mesh in the interface cells
    (alpha within alphaRange: by default the liquid side of the interface,
    so that entrained bubbles start in the liquid) over face neighbours j of
    cell i:

        trapped air  v_diff = sum_j alpha_j |u_ij| (1 - u_ij/|u_ij| . x_ij/|x_ij|)
        wave crest   kappa  = sum_j (1 - n_i . n_j)  for j with a normal
                              (grad(alpha_j) != 0) behind i
                              (x_ji . n_i < 0), only where u_i/|u_i| . n_i
                              >= 0.6 (moving along the normal)
        energy       E_k    = |u_i|^2/2

    with n = -grad(alpha)/|grad(alpha)| (towards the gas). Ihmsen's
    neighbours are liquid particles only; the mesh also has gas cells, so
    trapped air weighs a neighbour by its liquid fraction (gas shearing past
    a jet traps nothing) and the wave crest skips neighbours without a
    normal (1 - n_i . 0 = 1 would make a crest of them). Cells whose face
    neighbours hold less than half liquid on average emit nothing: as
    Ihmsen's particles with few liquid neighbours are spray, they are
    detached sheets and droplets. Each potential is clamped, Phi(I) = (min(I, max) - min(I, min))/(max - min), and cell i emits
    Phi(E_k) (trappedAirRate Phi(v_diff) + waveCrestRate Phi(kappa)) V_i
    bubbles per second, at random points of the cell on its liquid side
    (a point beyond the cell's planar interface, (alpha - 1/2) Delta along
    n from the centre, is mirrored across it), with the cell's velocity.

Usage
    \table
        Property       | Description                           | Required | Default
        type           | entrainment                           | yes      |
        trappedAir     | (min max) of v_diff [m/s]             | yes      |
        waveCrest      | (min max) of kappa [-]                | yes      |
        kineticEnergy  | (min max) of E_k [m^2/s^2]            | yes      |
        trappedAirRate | Bubbles per volume and time [1/(m^3 s)] | yes    |
        waveCrestRate  | Bubbles per volume and time [1/(m^3 s)] | yes    |
        alphaRange     | (min max) alpha of emitting cells     | no       | (0.5 0.95)
        maxPerStep     | Cap on bubbles per step (an evenly spread subset) | no | 100000
        sizeDistribution | Diameters (distributionModel)       | yes      |
        start, end     | Active interval [s]                   | no       | 0, GREAT
    \endtable

\*---------------------------------------------------------------------------*/

#ifndef bubbleInjectors_entrainment_H
#define bubbleInjectors_entrainment_H

#include "bubbleInjector.H"
#include "Tuple2.H"

namespace Foam
{
namespace bubbleInjectors
{

class entrainment
:
    public bubbleInjector
{
    Tuple2<scalar, scalar> trappedAir_;
    Tuple2<scalar, scalar> waveCrest_;
    Tuple2<scalar, scalar> kineticEnergy_;
    scalar trappedAirRate_;
    scalar waveCrestRate_;
    Tuple2<scalar, scalar> alphaRange_;
    label maxPerStep_;

    //- Number of bubbles emitted so far (keys the random numbers)
    label nSteps_;

    Tuple2<scalar, scalar> readRange(const word& keyword) const;

    static scalar clampPotential(const scalar I, const Tuple2<scalar, scalar>& r);

public:

    TypeName("entrainment");

    entrainment
    (
        const word& name,
        const fvMesh& mesh,
        const dictionary& dict,
        const label seed
    );

    //- The emission rate per cell [1/s] for these fields (also for tests)
    tmp<scalarField> emissionRate
    (
        const volScalarField& alpha,
        const volVectorField& U
    ) const;

    virtual void inject
    (
        const scalar t0,
        const scalar t1,
        const volScalarField* alpha,
        const volVectorField* U,
        DynamicList<newBubble>& bubbles
    );

    virtual void writeState(dictionary& state) const;

    virtual void readState(const dictionary& state);
};

} // End namespace bubbleInjectors
} // End namespace Foam

#endif
