/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
Class
    Foam::frothForce

Description
    Runtime-selectable force models of the foam (doc/method.md, §4). Each
    entry of the froth dictionary's `forces` sub-dictionary selects one
    model by its keyword and switches that force on in the foam core, with
    its coefficients; forces not listed are not evaluated. Coefficients
    not given default to the preset's (or the physical defaults') values.

    \verbatim
    forces
    {
        strongInteraction { stiffness 0.45; wetness 0.4; }
        // or drier up the foam: { wetness 0.5; dryWetness 0.2; drainageHeight 0.03; }
        weakInteraction   { alpha 1e-6; }
        drag              { Cd 0.5; }
        buoyancy          {}
        gravity           {}
        liquidAdhesion    { sigma 0.45; }
        solidAdhesion     { sigma 0.45; }
        solidAttraction   { beta 1e-9; range 5e-3; }
        damping           { viscous 0; laplacian 1e-4; film 18850; }
    }
    \endverbatim

    \table
        Model             | Keyword   | Meaning [unit]
        strongInteraction | stiffness | spring stiffness k [N/m]
        strongInteraction | wetness   | wetness lambda in [0, 1] (at the liquid surface with drainage)
        strongInteraction | dryWetness | lambda at drainageHeight above the surface and higher
        strongInteraction | drainageHeight | height over which lambda goes from wetness to dryWetness [m]; 0: constant
        weakInteraction   | alpha     | weak attraction alpha [N]
        drag              | Cd        | drag coefficient C_D [-]
        liquidAdhesion    | sigma     | liquid adhesion sigma_lad [N/m]
        solidAdhesion     | sigma     | solid adhesion sigma_sad [N/m]
        solidAttraction   | beta      | solid attraction beta [N m]
        solidAttraction   | range     | distance within which it acts [m]
        damping           | viscous   | c_vis [kg/s]
        damping           | laplacian | c_lap [kg/s]
        damping           | film      | film friction [kg/(m^2 s)]: b = film R*^2 on the relative velocity of a contact, R* = r_i r_j/(r_i + r_j); R* = r against the free surface and a wall (normal velocity)
    \endtable

    Wetness with height (drainage): with drainageHeight > 0 a bubble's
    lambda goes linearly with phi (the signed distance of its centre to the
    liquid surface) from wetness at the surface to dryWetness at
    drainageHeight above it; a contact's rest length uses the mean of its
    two bubbles' lambda. phi is exact within surfaceBand of the surface (froth.H)
    and capped there, so keep drainageHeight below surfaceBand.

SourceFiles
    frothForce.C
    frothForces.C

\*---------------------------------------------------------------------------*/

#ifndef frothForce_H
#define frothForce_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "froth/Parameters.h"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class frothForce Declaration
\*---------------------------------------------------------------------------*/

class frothForce
{
protected:

    //- The model's dictionary (may be empty)
    const dictionary dict_;

    //- Read a coefficient (default: the current value), checked >= 0
    scalar coefficient(const word& keyword, const scalar current) const;

    //- Stop on keywords the model does not know (typos)
    void checkKeywords(const wordList& known) const;

public:

    //- Runtime type information
    TypeName("frothForce");

    declareRunTimeSelectionTable
    (
        autoPtr,
        frothForce,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    explicit frothForce(const dictionary& dict)
    :
        dict_(dict)
    {}

    //- Select by name, with the model's dictionary
    static autoPtr<frothForce> New
    (
        const word& modelType,
        const dictionary& dict
    );

    virtual ~frothForce() = default;

    //- Switch the force on in p with this model's coefficients;
    //- coefficients not given default to those of d
    virtual void configure
    (
        const ::froth::Parameters& d,
        ::froth::Parameters& p
    ) const = 0;

    //- Switch every force off (before the listed ones are configured)
    static void disableAll(::froth::Parameters& p);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif
