/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
Class
    Foam::frothForce

Description
    The force models of the foam (doc/method.md, §4), read from the froth
    dictionary's `forces` sub-dictionary. Each entry selects one model of
    the core's table (froth/ForceTable.h) by its name and switches it on,
    with its coefficients; forces not listed are not evaluated.
    Coefficients not given default to the preset's (or the physical
    defaults') values. The table gives the models, their keywords, the
    ranges they are checked against and the log line: a model added to it
    is read here with nothing else to change.

    \verbatim
    forces
    {
        strongInteraction { stiffness 0.45; wetness 0.4; }
        // or drier up the foam: { wetness 0.5; dryWetness 0.2; drainageHeight 0.03; }
        weakInteraction   { alpha 1e-6; }
        drag              { law tomiyamaContaminated; }   // or { Cd 0.5; } (law constant)
        buoyancy          {}
        gravity           {}
        liquidAdhesion    { sigma 0.45; }
        solidAdhesion     { sigma 0.45; }
        solidAttraction   { beta 1e-9; range 5e-3; }
        damping           { viscous 0; laplacian 1e-4; film 18850; }
        pinning           { hysteresis 0.1; }
    }
    \endverbatim

    \table
        Model             | Keyword   | Meaning [unit]
        strongInteraction | stiffness | spring stiffness k [N/m]
        strongInteraction | wetness   | wetness lambda in [0, 1] (at the liquid surface with drainage)
        strongInteraction | dryWetness | lambda at drainageHeight above the surface and higher
        strongInteraction | drainageHeight | height over which lambda goes from wetness to dryWetness [m]; 0: constant
        weakInteraction   | alpha     | weak attraction alpha [N]
        drag              | Cd        | drag coefficient C_D of law constant [-]; 0: no drag, whatever the law
        drag              | law       | constant, schillerNaumann (rigid sphere), meiKlausnerLawrence (clean sphere), tomiyamaPure, tomiyamaContaminated (deformed bubbles); C_D of Re = rho_l dU d/mu_l and Eo = drho g d^2/sigma (doc/parameters.md)
        drag              | flow      | share in [0, 1] of the potential flow round a bubble moving through the liquid that the others' drag sees (1: a sphere's dipole, R^3/(2 d^3) (3 (w.e) e - w), faded out from 3 to 4 R; 0: none)
        liquidAdhesion    | sigma     | liquid adhesion sigma_lad [N/m]
        solidAdhesion     | sigma     | solid adhesion sigma_sad [N/m]
        solidAttraction   | beta      | solid attraction beta [N m]
        solidAttraction   | range     | distance within which it acts [m]
        damping           | viscous   | c_vis [kg/s]
        damping           | laplacian | c_lap [kg/s]
        damping           | film      | film friction [kg/(m^2 s)]: b = film R*^2 on the relative velocity of a contact, R* = r_i r_j/(r_i + r_j); R* = r against the free surface and a wall (normal velocity)
        damping           | yield     | yield of the film network [-]: sliding a film of area A between bubbles of mean radius R costs up to yield sigma/R A (Princen and Kiss's yield stress of a foam; a regularised Coulomb friction); default phi^(1/3) max(0, -0.080 - 0.114 log10(1 - phi)), phi = 1 - liquidFraction
        pinning           | hysteresis | cos(theta_r) - cos(theta_a) in [0, 2] of the contact angles on the solids; F_pin = factor sigma w hysteresis, w the width of a bubble's contact with a solid
        pinning           | factor    | k of F_pin [-] (24/pi^3: a circular contact)
        pinning           | creep     | speed [m/s] under which a bubble sticks; pushed below F_pin it creeps at most at it
    \endtable

    Wetness with height (drainage): with drainageHeight > 0 a bubble's
    lambda goes linearly with phi (the signed distance of its centre to the
    liquid surface) from wetness at the surface to dryWetness at
    drainageHeight above it; a contact's rest length uses the mean of its
    two bubbles' lambda. phi is exact within surfaceBand of the surface (froth.H)
    and capped there, so keep drainageHeight below surfaceBand.

    The drag laws' Reynolds number takes mu_l of the case (transportProperties,
    nu times rho) or of physicalProperties; the Eötvös number and the
    pinning force take sigma of the preset or of physicalProperties.

SourceFiles
    frothForce.C

\*---------------------------------------------------------------------------*/

#ifndef frothForce_H
#define frothForce_H

#include "dictionary.H"
#include "autoPtr.H"
#include "Ostream.H"
#include "froth/ForceTable.h"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class frothForce Declaration
\*---------------------------------------------------------------------------*/

class frothForce
{
    //- The core's row of this model
    const froth::ForceModel& model_;

    //- The model's dictionary (may be empty)
    const dictionary dict_;

public:

    frothForce(const froth::ForceModel& model, const dictionary& dict);

    //- Select by name from the core's table, with the model's dictionary
    static autoPtr<frothForce> New
    (
        const word& modelType,
        const dictionary& dict
    );

    //- Switch the force on in p with this model's coefficients;
    //- coefficients not given default to those of d
    void configure
    (
        const froth::Parameters& d,
        froth::Parameters& p
    ) const;

    //- Switch every force off (before the listed ones are configured)
    static void disableAll(froth::Parameters& p);

    //- The keyword that sets a core force parameter,
    //- "forces.<model>.<keyword>", or empty if no model has it
    static std::string keywordOf(const std::string& parameter);

    //- The enabled models and their coefficients, for the log
    static void log(Ostream& os, const froth::Parameters& p);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif
