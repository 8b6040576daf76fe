/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
    froth: the force models (one small class each).
\*---------------------------------------------------------------------------*/

#include "frothForce.H"
#include "addToRunTimeSelectionTable.H"

// A force model: its name, the keywords it reads, and how it configures p.
#define FROTH_FORCE(Name, Keywords, Body)                                     \
    namespace Foam                                                            \
    {                                                                         \
    namespace frothForces                                                     \
    {                                                                         \
        class Name : public frothForce                                        \
        {                                                                     \
        public:                                                               \
            TypeName(#Name);                                                  \
            explicit Name(const dictionary& dict)                             \
            :                                                                 \
                frothForce(dict)                                              \
            {                                                                 \
                checkKeywords(wordList Keywords);                             \
            }                                                                 \
            virtual void configure                                            \
            (                                                                 \
                const ::froth::Parameters& d,                                 \
                ::froth::Parameters& p                                        \
            ) const                                                           \
            Body                                                              \
        };                                                                    \
        defineTypeNameAndDebug(Name, 0);                                      \
        addToRunTimeSelectionTable(frothForce, Name, dictionary);             \
    }                                                                         \
    }

// d: the defaults (preset or physical), p: the parameters being configured.

FROTH_FORCE(strongInteraction,
    ({"stiffness", "wetness", "dryWetness", "drainageHeight"}),
{
    p.stiffness = coefficient("stiffness", d.stiffness);
    p.wetness = coefficient("wetness", d.wetness);
    p.dryWetness = coefficient("dryWetness", d.dryWetness);
    p.drainageHeight = coefficient("drainageHeight", d.drainageHeight);
    for (const auto& w : {std::make_pair("wetness", p.wetness),
                          std::make_pair("dryWetness", p.dryWetness)})
    {
        if (w.second > 1)
        {
            FatalIOErrorInFunction(dict_)
                << "froth force 'strongInteraction', keyword '" << w.first
                << "': must be in [0, 1], not " << w.second << nl
                << exit(FatalIOError);
        }
    }
})

FROTH_FORCE(weakInteraction, ({"alpha"}),
{
    p.weakAttraction = coefficient("alpha", d.weakAttraction);
})

FROTH_FORCE(drag, ({"Cd"}),
{
    p.dragCoefficient = coefficient("Cd", d.dragCoefficient);
})

FROTH_FORCE(buoyancy, ({}),
{
    p.buoyancy = true;
})

FROTH_FORCE(gravity, ({}),
{
    p.gravity = true;
})

FROTH_FORCE(liquidAdhesion, ({"sigma"}),
{
    p.liquidAdhesion = coefficient("sigma", d.liquidAdhesion);
})

FROTH_FORCE(solidAdhesion, ({"sigma"}),
{
    p.solidAdhesion = coefficient("sigma", d.solidAdhesion);
})

FROTH_FORCE(solidAttraction, ({"beta", "range"}),
{
    p.solidAttraction = coefficient("beta", d.solidAttraction);
    p.solidAttractionRange = coefficient("range", d.solidAttractionRange);
})

FROTH_FORCE(damping, ({"viscous", "laplacian", "film"}),
{
    p.viscousDamping = coefficient("viscous", d.viscousDamping);
    p.laplacianDamping = coefficient("laplacian", d.laplacianDamping);
    p.filmDamping = coefficient("film", d.filmDamping);
})

#undef FROTH_FORCE

// ************************************************************************* //
