/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
Class
    Foam::bubbleInjector

Description
    Base class of froth's runtime-selectable bubble injectors. An injector
    says which bubbles are born in a time interval (t0, t1]: position,
    velocity, diameter. Sizes come from OpenFOAM's distributionModels.

    Every processor computes the same global list (injectors that look at
    local fields gather their candidates), so the foam does not depend on
    the decomposition. Random numbers come from a Random reseeded for every
    bubble from (seed, injector, a per-bubble key), so they do not depend on
    the step size or the order of evaluation either.

    Common entries of every injector:
    \table
        Property         | Description                        | Required | Default
        type             | Injector type                      | yes      |
        sizeDistribution | Diameter distribution [m] (distributionModel) | yes |
        start            | Time injection starts [s]          | no       | 0
        end              | Time injection stops [s]           | no       | GREAT
    \endtable

SourceFiles
    bubbleInjector.C
    bubbleInjectorNew.C

\*---------------------------------------------------------------------------*/

#ifndef bubbleInjector_H
#define bubbleInjector_H

#include "fvMesh.H"
#include "volFields.H"
#include "dictionary.H"
#include "Random.H"
#include "distributionModel.H"
#include "runTimeSelectionTables.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class bubbleInjector Declaration
\*---------------------------------------------------------------------------*/

class bubbleInjector
{
public:

    //- One bubble to add
    struct newBubble
    {
        point x;
        vector U;
        scalar d;
    };


protected:

    // Protected Data

        const word name_;

        const fvMesh& mesh_;

        const dictionary dict_;

        //- Seed of this injector's random numbers
        const label seed_;

        //- The random generator the size distribution samples from
        mutable Random rnd_;

        autoPtr<distributionModel> sizes_;

        scalar start_;

        scalar end_;


    // Protected Member Functions

        //- Reseed the generator for the bubble with this key
        void reseed(const int64_t key, const int64_t subKey = 0) const;

        //- A diameter from the size distribution (after reseed)
        scalar sampleDiameter() const;

        //- The part of (t0, t1] in which the injector is active
        bool activeInterval(scalar& t0, scalar& t1) const;

        //- A FatalIOError for keyword in the injector's dictionary
        [[noreturn]] void badEntry
        (
            const word& keyword,
            const string& reason
        ) const;


public:

    //- Runtime type information
    TypeName("bubbleInjector");

    // Declare run-time constructor selection table
    declareRunTimeSelectionTable
    (
        autoPtr,
        bubbleInjector,
        dictionary,
        (
            const word& name,
            const fvMesh& mesh,
            const dictionary& dict,
            const label seed
        ),
        (name, mesh, dict, seed)
    );


    // Constructors

        //- Construct; withSizes: read the sizeDistribution
        bubbleInjector
        (
            const word& name,
            const fvMesh& mesh,
            const dictionary& dict,
            const label seed,
            const bool withSizes = true
        );


    //- Select from dictionary
    static autoPtr<bubbleInjector> New
    (
        const word& name,
        const fvMesh& mesh,
        const dictionary& dict,
        const label seed
    );


    //- Destructor
    virtual ~bubbleInjector() = default;


    // Member Functions

        const word& name() const
        {
            return name_;
        }

        //- Largest diameter this injector gives [m]
        virtual scalar maxDiameter() const
        {
            return sizes_.valid() ? sizes_->maxValue() : 0;
        }

        //- Bubbles born in (t0, t1], the same list on every processor.
        //- alpha and U are the current fluid fields (nullptr if absent).
        virtual void inject
        (
            const scalar t0,
            const scalar t1,
            const volScalarField* alpha,
            const volVectorField* U,
            DynamicList<newBubble>& bubbles
        ) = 0;

        //- State to keep through a restart (counters)
        virtual void writeState(dictionary& state) const
        {}

        //- Read the state written by writeState
        virtual void readState(const dictionary& state)
        {}
};


// Streaming a newBubble (gathering over processors)
inline Ostream& operator<<(Ostream& os, const bubbleInjector::newBubble& b)
{
    return os << b.x << token::SPACE << b.U << token::SPACE << b.d;
}

inline Istream& operator>>(Istream& is, bubbleInjector::newBubble& b)
{
    return is >> b.x >> b.U >> b.d;
}

inline bool operator!=
(
    const bubbleInjector::newBubble& a,
    const bubbleInjector::newBubble& b
)
{
    return a.x != b.x || a.U != b.U || a.d != b.d;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif
