/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
    froth: fill a box or a cellZone with bubbles once.
\*---------------------------------------------------------------------------*/

#include "boxFill.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace bubbleInjectors
{
    defineTypeNameAndDebug(boxFill, 0);
    addToRunTimeSelectionTable(bubbleInjector, boxFill, dictionary);
}
}


Foam::bubbleInjectors::boxFill::boxFill
(
    const word& name,
    const fvMesh& mesh,
    const dictionary& dict,
    const label seed
)
:
    bubbleInjector(name, mesh, dict, seed),
    box_(),
    zoneName_(),
    zoneID_(-1),
    number_(-1),
    volumeFraction_(-1),
    velocity_(dict.getOrDefault<vector>("velocity", Zero)),
    time_(dict.getOrDefault<scalar>("time", -GREAT)),
    done_(false)
{
    const bool hasBox = dict.found("box");
    const bool hasZone = dict.found("cellZone");
    if (hasBox == hasZone)
    {
        badEntry("box", "give exactly one of 'box (min max)' and 'cellZone'");
    }
    if (hasBox)
    {
        box_ = dict.get<boundBox>("box");
        if (!box_.valid() || box_.volume() <= 0)
        {
            badEntry("box", "the box must have min < max in every direction");
        }
    }
    else
    {
        zoneName_ = dict.get<word>("cellZone");
        zoneID_ = mesh.cellZones().findZoneID(zoneName_);
        if (zoneID_ < 0)
        {
            badEntry
            (
                "cellZone",
                "no cellZone '" + zoneName_ + "'; the mesh has "
              + Foam::name(mesh.cellZones().size()) + " cellZones"
            );
        }
        // The zone's bounding box over all processors.
        for (const label celli : mesh.cellZones()[zoneID_])
        {
            box_.add(mesh.points(), mesh.cellPoints()[celli]);
        }
        box_.reduce();
    }

    const bool hasNumber = dict.found("number");
    const bool hasFraction = dict.found("volumeFraction");
    if (hasNumber == hasFraction)
    {
        badEntry("number", "give exactly one of 'number' and 'volumeFraction'");
    }
    if (hasNumber)
    {
        number_ = dict.get<label>("number");
        if (number_ < 0)
        {
            badEntry("number", "must be >= 0, not " + Foam::name(number_));
        }
    }
    else
    {
        volumeFraction_ = dict.get<scalar>("volumeFraction");
        if (volumeFraction_ <= 0 || volumeFraction_ > 1)
        {
            badEntry
            (
                "volumeFraction",
                "must be in (0, 1], not " + Foam::name(volumeFraction_)
            );
        }
    }
}


Foam::boolList Foam::bubbleInjectors::boxFill::inRegion
(
    const pointField& p
) const
{
    boolList in(p.size(), false);
    forAll(p, i)
    {
        if (zoneID_ < 0)
        {
            in[i] = box_.contains(p[i]);
        }
        else
        {
            const label celli = mesh_.findCell(p[i]);
            in[i] =
                celli >= 0 && mesh_.cellZones().whichZone(celli) == zoneID_;
        }
    }
    if (zoneID_ >= 0)
    {
        // Each point is in at most one processor's cells.
        Pstream::listCombineGather(in, orEqOp<bool>());
        Pstream::listCombineScatter(in);
    }
    return in;
}


void Foam::bubbleInjectors::boxFill::inject
(
    const scalar t0In,
    const scalar t1In,
    const volScalarField*,
    const volVectorField*,
    DynamicList<newBubble>& bubbles
)
{
    scalar t0 = t0In, t1 = t1In;
    if (done_ || !activeInterval(t0, t1) || t1 < time_)
    {
        return;
    }
    done_ = true;

    // Region volume: the box, or the zone's cells (all processors).
    scalar regionVolume = box_.volume();
    if (zoneID_ >= 0)
    {
        regionVolume = 0;
        for (const label celli : mesh_.cellZones()[zoneID_])
        {
            regionVolume += mesh_.V()[celli];
        }
        reduce(regionVolume, sumOp<scalar>());
    }

    // Candidates in batches; keep those in the region until the target.
    // The list holds the other injectors' bubbles of this step too.
    const label first = bubbles.size();
    const scalar targetGas =
        (volumeFraction_ > 0) ? volumeFraction_*regionVolume : 0;
    scalar gas = 0;
    label key = 0;
    label tries = 0;
    const label maxTries = 100000000;
    const label batch = 1024;
    while (true)
    {
        const bool full =
            (number_ >= 0) ? (bubbles.size() - first >= number_) : (gas >= targetGas);
        if (full)
        {
            break;
        }
        if (tries > maxTries)
        {
            badEntry
            (
                (zoneID_ >= 0) ? "cellZone" : "box",
                "could not place the bubbles: the region is too small "
                "or outside the mesh"
            );
        }
        pointField p(batch);
        scalarField d(batch);
        forAll(p, i)
        {
            reseed(key++);
            d[i] = sampleDiameter();
            p[i] = box_.min() + cmptMultiply(rnd_.sample01<vector>(), box_.span());
        }
        tries += batch;
        const boolList in(inRegion(p));
        forAll(p, i)
        {
            const bool full =
                (number_ >= 0)
              ? (bubbles.size() - first >= number_) : (gas >= targetGas);
            if (in[i] && !full)
            {
                bubbles.append(newBubble{p[i], velocity_, d[i]});
                gas += constant::mathematical::pi/6*pow3(d[i]);
            }
        }
    }
}


void Foam::bubbleInjectors::boxFill::writeState(dictionary& state) const
{
    state.set("done", done_);
}


void Foam::bubbleInjectors::boxFill::readState(const dictionary& state)
{
    done_ = state.getOrDefault<bool>("done", done_);
}


// ************************************************************************* //
