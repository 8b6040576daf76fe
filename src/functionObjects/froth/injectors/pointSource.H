/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
Class
    Foam::bubbleInjectors::pointSource

Description
    Bubbles from a point (a nozzle, an air stone) at a steady rate. The
    count in (t0, t1] is floor(rate t1) - floor(rate t0): exact over any
    run and independent of the step size.

Usage
    \table
        Property     | Description                         | Required | Default
        type         | pointSource                         | yes      |
        position     | Emission point [m]                  | yes      |
        rate         | Bubbles per second [1/s]            | yes      |
        velocity     | Initial bubble velocity [m/s]       | no       | (0 0 0)
        spread       | Radius of the emitting ball [m]     | no       | 0
        sizeDistribution | Diameters (distributionModel)   | yes      |
        start, end   | Active interval [s]                 | no       | 0, GREAT
    \endtable

\*---------------------------------------------------------------------------*/

#ifndef bubbleInjectors_pointSource_H
#define bubbleInjectors_pointSource_H

#include "bubbleInjector.H"

namespace Foam
{
namespace bubbleInjectors
{

class pointSource
:
    public bubbleInjector
{
    point position_;
    scalar rate_;
    vector velocity_;
    scalar spread_;

public:

    TypeName("pointSource");

    pointSource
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
};

} // End namespace bubbleInjectors
} // End namespace Foam

#endif
