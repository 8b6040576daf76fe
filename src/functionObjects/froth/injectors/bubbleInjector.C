/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
    froth: base class of the bubble injectors.
\*---------------------------------------------------------------------------*/

#include "bubbleInjector.H"
#include "froth/Random.h"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(bubbleInjector, 0);
    defineRunTimeSelectionTable(bubbleInjector, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bubbleInjector::bubbleInjector
(
    const word& name,
    const fvMesh& mesh,
    const dictionary& dict,
    const label seed,
    const bool withSizes
)
:
    name_(name),
    mesh_(mesh),
    dict_(dict),
    seed_(seed),
    rnd_(seed),
    sizes_(),
    start_(dict.getOrDefault<scalar>("start", 0)),
    end_(dict.getOrDefault<scalar>("end", GREAT))
{
    if (end_ < start_)
    {
        badEntry("end", "end (" + Foam::name(end_) + ") is before start ("
          + Foam::name(start_) + ")");
    }
    if (!withSizes)
    {
        return;
    }
    if (!dict.isDict("sizeDistribution"))
    {
        badEntry
        (
            "sizeDistribution",
            "missing: a dictionary of a distributionModel of diameters [m]"
        );
    }
    // distributionModels stop with a FatalError that does not say where:
    // catch it and name the keyword.
    const bool throwing = FatalError.throwExceptions();
    try
    {
        sizes_ = distributionModel::New(dict.subDict("sizeDistribution"), rnd_);
    }
    catch (const Foam::error& err)
    {
        FatalError.throwExceptions(throwing);
        badEntry("sizeDistribution", err.message());
    }
    FatalError.throwExceptions(throwing);
    if (sizes_->minValue() <= 0)
    {
        badEntry
        (
            "sizeDistribution",
            "diameters must be positive; minValue is "
          + Foam::name(sizes_->minValue())
        );
    }
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

void Foam::bubbleInjector::reseed(const int64_t key, const int64_t subKey) const
{
    // Mix (seed, key, subKey) into the generator's 32-bit seed.
    uint64_t z = froth::mix64(uint64_t(seed_));
    z = froth::splitMixFinalise(z ^ uint64_t(key));
    z = froth::splitMixFinalise(z ^ uint64_t(subKey));
    rnd_.reset(label(z & 0x7FFFFFFF));
}


Foam::scalar Foam::bubbleInjector::sampleDiameter() const
{
    return sizes_->sample();
}


bool Foam::bubbleInjector::activeInterval(scalar& t0, scalar& t1) const
{
    t0 = max(t0, start_);
    t1 = min(t1, end_);
    return t1 > t0;
}


void Foam::bubbleInjector::badEntry
(
    const word& keyword,
    const string& reason
) const
{
    FatalIOErrorInFunction(dict_)
        << "froth injector '" << name_ << "' (" << type() << "), keyword '"
        << keyword << "': " << reason.c_str() << nl
        << exit(FatalIOError);
    ::abort();  // not reached
}


// * * * * * * * * * * * * * * * * Selector  * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::bubbleInjector> Foam::bubbleInjector::New
(
    const word& name,
    const fvMesh& mesh,
    const dictionary& dict,
    const label seed
)
{
    const word modelType(dict.get<word>("type"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "froth injector",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return cstrIter()(name, mesh, dict, seed);
}


// ************************************************************************* //
