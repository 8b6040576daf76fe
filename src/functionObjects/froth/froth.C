/*---------------------------------------------------------------------------*\
    froth: Lagrangian bubble foam function object.
\*---------------------------------------------------------------------------*/

#include "froth.H"
#include "frothCompat.H"
#include "volFields.H"
#include "addToRunTimeSelectionTable.H"

#include <froth/version.h>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(froth, 0);
    addToRunTimeSelectionTable(functionObject, froth, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class FieldType>
const FieldType& Foam::functionObjects::froth::lookupField
(
    const word& fieldName,
    const word& keyword
) const
{
    const FieldType* fieldPtr = mesh_.findObject<FieldType>(fieldName);
    if (!fieldPtr)
    {
        FatalErrorInFunction
            << "froth '" << name() << "': keyword '" << keyword
            << "' names field '" << fieldName << "', but there is no "
            << FieldType::typeName << " of that name in region '"
            << mesh_.name() << "'." << nl
            << "    Available " << FieldType::typeName << " fields: "
            << mesh_.sortedNames<FieldType>() << nl
            << exit(FatalError);
    }
    return *fieldPtr;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::froth::froth
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    alphaName_(),
    UName_("U"),
    nSteps_(0)
{
    read(dict);

    Log << type() << " " << name << ": froth core " << ::froth::versionString()
        << ", OpenFOAM API " << frothCompat::openfoamApi << nl
        << "    liquid phase fraction: " << alphaName_ << nl
        << "    velocity:              " << UName_ << nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::froth::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);

    alphaName_ = dict.get<word>("alpha");
    UName_ = dict.getOrDefault<word>("U", "U");

    return true;
}


bool Foam::functionObjects::froth::execute()
{
    const volScalarField& alpha = lookupField<volScalarField>(alphaName_, "alpha");
    const volVectorField& U = lookupField<volVectorField>(UName_, "U");

    ++nSteps_;

    const scalar liquidVolume = gSum(alpha.primitiveField()*mesh_.V());
    const scalar maxU = gMax(mag(U.primitiveField())());

    Log << type() << " " << name() << ": step " << nSteps_
        << " time " << mesh_.time().timeName()
        << " liquid volume " << liquidVolume
        << " max |U| " << maxU << endl;

    return true;
}


bool Foam::functionObjects::froth::write()
{
    return true;
}


// ************************************************************************* //
