/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
Class
    Foam::frothCloud

Description
    The bubbles of a froth foam as an OpenFOAM cloud, registered on the mesh
    so that ParaView's reader, reconstructPar -lagrangian and OpenFOAM's own
    cloudInfo and vtkCloud function objects see them.

    The foam core owns the bubble state; the function object refills this
    cloud from it after every foam step (set()), and reads it back at a
    restart (the cloud reads <startTime>/lagrangian/<cloud>/ when present).

SourceFiles
    frothCloud.C

\*---------------------------------------------------------------------------*/

#ifndef frothCloud_H
#define frothCloud_H

#include "Cloud.H"
#include "kinematicCloud.H"
#include "frothParticle.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class frothCloud Declaration
\*---------------------------------------------------------------------------*/

class frothCloud
:
    public Cloud<frothParticle>,
    public kinematicCloud
{
    // Private Data

        //- Density of the gas in the bubbles, for massInSystem [kg/m^3]
        scalar rhoGas_;


    // Private Member Functions

        //- Mean diameter moment sum_i d^p over all processors
        scalar sumDiameterPower(const label p) const;

        //- Per cell: sum of the bubbles' target volumes over cell volume
        tmp<volScalarField> volumeFraction(const word& name) const;

        const fvMesh& mesh_;

        //- No copy construct
        frothCloud(const frothCloud&) = delete;

        //- No copy assignment
        void operator=(const frothCloud&) = delete;


public:

    //- Runtime type information
    TypeName("frothCloud");


    // Constructors

        //- Construct, reading the cloud of the current time if it exists
        frothCloud
        (
            const polyMesh& mesh,
            const word& cloudName,
            const scalar rhoGas
        );


    //- Destructor
    virtual ~frothCloud() = default;


    // Member Functions

        //- Replace the bubbles: positions, cells and data, one per bubble
        void set
        (
            const UList<point>& positions,
            const labelUList& cells,
            const labelUList& ids,
            const UList<frothParticle::bubbleData>& data
        );

        //- Number of bubbles on this processor
        virtual label nParcels() const
        {
            return Cloud<frothParticle>::size();
        }

        //- Gas mass of the bubbles in the system (all processors)
        virtual scalar massInSystem() const;

        //- Total linear momentum of the system (all processors)
        virtual vector linearMomentumOfSystem() const;

        //- Total linear kinetic energy in the system (all processors)
        virtual scalar linearKineticEnergyOfSystem() const;

        //- Mean diameter Dij (all processors)
        virtual scalar Dij(const label i, const label j) const;

        //- Max diameter (all processors)
        virtual scalar Dmax() const;

        //- Volume swept per unit time (bubbles do not sweep the mesh): zero
        virtual const tmp<volScalarField> vDotSweep() const;

        //- Gas volume fraction of the bubbles per cell
        virtual const tmp<volScalarField> theta() const;

        //- One minus theta
        virtual const tmp<volScalarField> alpha() const;

        //- Gas mass of the bubbles per cell volume [kg/m^3]
        virtual const tmp<volScalarField> rhoEff() const;

        //- Write the bubble fields into an objectRegistry (vtkCloud)
        virtual void writeObjects(objectRegistry& obr) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif
