/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
Class
    Foam::bubbleInjectors::fromFile

Description
    Bubbles listed in a text file, one per line:

        t  x y z  u v w  d

    (birth time [s], position [m], velocity [m/s], diameter [m]); blank
    lines and lines starting with # are ignored. A bubble is injected at the
    first foam step whose interval (t0, t1] contains its time. The file is
    read on every processor (the list is global).

Usage
    \table
        Property     | Description                  | Required | Default
        type         | fromFile                     | yes      |
        file         | Path, relative to the case   | yes      |
    \endtable
    No sizeDistribution: the file gives the diameters.

\*---------------------------------------------------------------------------*/

#ifndef bubbleInjectors_fromFile_H
#define bubbleInjectors_fromFile_H

#include "bubbleInjector.H"

namespace Foam
{
namespace bubbleInjectors
{

class fromFile
:
    public bubbleInjector
{
    fileName file_;
    scalarList times_;
    List<newBubble> bubbles_;

public:

    TypeName("fromFile");

    fromFile
    (
        const word& name,
        const fvMesh& mesh,
        const dictionary& dict,
        const label seed
    );

    virtual scalar maxDiameter() const
    {
        scalar d = 0;
        for (const newBubble& b : bubbles_)
        {
            d = max(d, b.d);
        }
        return d;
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
