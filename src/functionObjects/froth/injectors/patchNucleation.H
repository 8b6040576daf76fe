/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
Class
    Foam::bubbleInjectors::patchNucleation

Description
    Bubbles nucleating on wall patches (the glass of a carbonated drink).
    Nucleation sites are placed once, uniformly by area over the patches
    (siteDensity per square metre); each site emits bubbles at a steady
    rate, its centre 0.95 radius off the wall: it touches the wall it grew
    on (touchedSolid), so that solid adhesion, where configured, holds it. Sites are where real bubbles form:
    fixed spots on the glass, emitting trains of bubbles.

    The patch faces of every processor are gathered and ordered by their
    centres, so the sites do not depend on the decomposition.

Usage
    \table
        Property     | Description                          | Required | Default
        type         | patchNucleation                      | yes      |
        patches      | Wall patch names (wordRes)           | yes      |
        siteDensity  | Nucleation sites per area [1/m^2]    | yes      |
        ratePerSite  | Bubbles per second per site [1/s]    | yes      |
        onlyInLiquid | Emit only where alpha > 0.5          | no       | true
        sizeDistribution | Diameters (distributionModel)    | yes      |
        start, end   | Active interval [s]                  | no       | 0, GREAT
    \endtable

\*---------------------------------------------------------------------------*/

#ifndef bubbleInjectors_patchNucleation_H
#define bubbleInjectors_patchNucleation_H

#include "bubbleInjector.H"

namespace Foam
{
namespace bubbleInjectors
{

class patchNucleation
:
    public bubbleInjector
{
    scalar siteDensity_;
    scalar ratePerSite_;
    bool onlyInLiquid_;

    //- Site positions and inward unit normals (identical on all processors)
    pointField sites_;
    vectorField normals_;

    //- Liquid at each site (updated each step when onlyInLiquid)
    boolList wet_;

    //- Local cell just inside each site (-1: another processor's)
    labelList siteCells_;

    void placeSites(const labelList& patchIDs);

    void updateWet(const volScalarField& alpha);

public:

    TypeName("patchNucleation");

    patchNucleation
    (
        const word& name,
        const fvMesh& mesh,
        const dictionary& dict,
        const label seed
    );

    label nSites() const
    {
        return sites_.size();
    }

    virtual void inject
    (
        const scalar t0,
        const scalar t1,
        const volScalarField* alpha,
        const volVectorField* U,
        DynamicList<newBubble>& bubbles
    );
};

} // End namespace bubbleInjectors
} // End namespace Foam

#endif
