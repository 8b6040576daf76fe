/*---------------------------------------------------------------------------*\
Class
    Foam::functionObjects::froth

Group
    grpLagrangianFunctionObjects

Description
    Adds a Lagrangian bubble foam to a VOF (interFoam) case: bubbles that
    cluster, stack, stick to walls, float on the surface, burst and merge,
    on a weighted Voronoi (power) diagram. One-way coupled: the fluid is
    sampled, never changed.

    Status: this version proves the coupling chain (dictionary, fields,
    per-step log); the foam itself is added by the core and injector issues.

Usage
    Example of function object specification in system/controlDict:
    \verbatim
    functions
    {
        froth
        {
            type        froth;
            libs        ("libfroth.so");
            alpha       alpha.water;
        }
    }
    \endverbatim

    Where the entries comprise:
    \table
        Property     | Description                          | Required | Default
        type         | Type name: froth                     | yes      |
        libs         | Library name: libfroth.so            | yes      |
        alpha        | Liquid phase-fraction field name     | yes      |
        U            | Velocity field name                  | no       | U
    \endtable

    The inherited entries (region, enabled, log, timeStart, timeEnd,
    executeControl, writeControl, ...) are those of every function object.

SourceFiles
    froth.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_froth_H
#define functionObjects_froth_H

#include "fvMeshFunctionObject.H"
#include "volFieldsFwd.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                            Class froth Declaration
\*---------------------------------------------------------------------------*/

class froth
:
    public fvMeshFunctionObject
{
    // Private Data

        //- Name of the liquid phase-fraction field
        word alphaName_;

        //- Name of the velocity field
        word UName_;

        //- Number of fluid steps seen
        label nSteps_;


    // Private Member Functions

        //- The named field, or a FatalError that names the field and keyword
        template<class FieldType>
        const FieldType& lookupField
        (
            const word& fieldName,
            const word& keyword
        ) const;

        //- No copy construct
        froth(const froth&) = delete;

        //- No copy assignment
        void operator=(const froth&) = delete;


public:

    //- Runtime type information
    TypeName("froth");


    // Constructors

        //- Construct from Time and dictionary
        froth
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~froth() = default;


    // Member Functions

        //- Read the froth dictionary
        virtual bool read(const dictionary& dict);

        //- Advance the foam to the current fluid time
        virtual bool execute();

        //- Write the foam at write times
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif
