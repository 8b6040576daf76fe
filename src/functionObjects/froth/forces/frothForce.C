/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
    froth: runtime-selectable force models, base class.
\*---------------------------------------------------------------------------*/

#include "frothForce.H"
#include "frothKeywords.H"

namespace Foam
{
    defineTypeNameAndDebug(frothForce, 0);
    defineRunTimeSelectionTable(frothForce, dictionary);
}


Foam::scalar Foam::frothForce::coefficient
(
    const word& keyword,
    const scalar current
) const
{
    const scalar v = dict_.getOrDefault<scalar>(keyword, current);
    if (!(v >= 0) || !std::isfinite(v))
    {
        FatalIOErrorInFunction(dict_)
            << "froth force '" << dict_.dictName() << "', keyword '"
            << keyword << "': must be a finite number >= 0, not " << v << nl
            << exit(FatalIOError);
    }
    return v;
}


void Foam::frothForce::checkKeywords(const wordList& known) const
{
    checkFrothKeywords(dict_, known, "froth force '" + dict_.dictName() + "'");
}


Foam::autoPtr<Foam::frothForce> Foam::frothForce::New
(
    const word& modelType,
    const dictionary& dict
)
{
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "froth force",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }
    return cstrIter()(dict);
}


void Foam::frothForce::disableAll(::froth::Parameters& p)
{
    p.stiffness = 0;
    p.weakAttraction = 0;
    p.dragCoefficient = 0;
    p.buoyancy = false;
    p.gravity = false;
    p.liquidAdhesion = 0;
    p.solidAdhesion = 0;
    p.solidAttraction = 0;
    p.viscousDamping = 0;
    p.laplacianDamping = 0;
    p.filmDamping = 0;
}


// ************************************************************************* //
