/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
    froth: bubbles from a point at a steady rate.
\*---------------------------------------------------------------------------*/

#include "pointSource.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace bubbleInjectors
{
    defineTypeNameAndDebug(pointSource, 0);
    addToRunTimeSelectionTable(bubbleInjector, pointSource, dictionary);
}
}


Foam::bubbleInjectors::pointSource::pointSource
(
    const word& name,
    const fvMesh& mesh,
    const dictionary& dict,
    const label seed
)
:
    bubbleInjector(name, mesh, dict, seed),
    position_(dict.get<point>("position")),
    rate_(dict.get<scalar>("rate")),
    velocity_(dict.getOrDefault<vector>("velocity", Zero)),
    spread_(dict.getOrDefault<scalar>("spread", 0))
{
    if (rate_ < 0)
    {
        badEntry("rate", "must be >= 0 bubbles per second, not "
          + Foam::name(rate_));
    }
    if (spread_ < 0)
    {
        badEntry("spread", "must be >= 0, not " + Foam::name(spread_));
    }
    if (!mesh.bounds().contains(position_))
    {
        badEntry
        (
            "position",
            "the point (" + Foam::name(position_.x()) + " "
          + Foam::name(position_.y()) + " " + Foam::name(position_.z())
          + ") is outside the mesh bounds"
        );
    }
}


void Foam::bubbleInjectors::pointSource::inject
(
    const scalar t0In,
    const scalar t1In,
    const volScalarField*,
    const volVectorField*,
    DynamicList<newBubble>& bubbles
)
{
    scalar t0 = t0In, t1 = t1In;
    if (!activeInterval(t0, t1))
    {
        return;
    }
    // Bubble n is born when rate*(t - start) passes n.
    const label n0 = label(std::floor(rate_*(t0 - start_)));
    const label n1 = label(std::floor(rate_*(t1 - start_)));
    for (label n = n0; n < n1; ++n)
    {
        reseed(n);
        newBubble b;
        b.d = sampleDiameter();
        b.x = position_;
        if (spread_ > 0)
        {
            // Uniform in the ball: rejection from the cube.
            vector dx;
            do
            {
                dx = 2*rnd_.sample01<vector>() - vector::one;
            } while (magSqr(dx) > 1);
            b.x += spread_*dx;
        }
        b.U = velocity_;
        bubbles.append(b);
    }
}


// ************************************************************************* //
