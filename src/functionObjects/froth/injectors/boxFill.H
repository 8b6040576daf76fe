/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
Class
    Foam::bubbleInjectors::boxFill

Description
    Fills a box, or a cellZone, with bubbles once, at the first foam step at
    or after `time`. The count is given directly or as the gas volume
    fraction of the region; positions are uniform in the region (the foam's
    contact forces push overlapping bubbles apart).

Usage
    \table
        Property       | Description                        | Required | Default
        type           | boxFill                            | yes      |
        box            | (min max) corners [m]              | one of box/cellZone |
        cellZone       | Name of a cellZone                 | one of box/cellZone |
        number         | Number of bubbles                  | one of number/volumeFraction |
        volumeFraction | Gas volume fraction of the region  | one of number/volumeFraction |
        velocity       | Initial velocity [m/s]             | no       | (0 0 0)
        time           | When to fill [s]                   | no       | start time
        sizeDistribution | Diameters (distributionModel)    | yes      |
    \endtable

\*---------------------------------------------------------------------------*/

#ifndef bubbleInjectors_boxFill_H
#define bubbleInjectors_boxFill_H

#include "bubbleInjector.H"
#include "boundBox.H"

namespace Foam
{
namespace bubbleInjectors
{

class boxFill
:
    public bubbleInjector
{
    boundBox box_;
    word zoneName_;
    label zoneID_;
    label number_;
    scalar volumeFraction_;
    vector velocity_;
    scalar time_;
    bool done_;

    //- Is p in the region? (identical answer on every processor)
    boolList inRegion(const pointField& p) const;

public:

    TypeName("boxFill");

    boxFill
    (
        const word& name,
        const fvMesh& mesh,
        const dictionary& dict,
        const label seed
    );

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
