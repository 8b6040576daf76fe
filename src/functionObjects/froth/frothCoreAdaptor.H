/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
Description
    Between the froth core and OpenFOAM, for the function object's sources:
    vectors in each other's types, and core calls whose InvalidInput becomes
    a FatalIOError on the froth dictionary.
\*---------------------------------------------------------------------------*/

#ifndef frothCoreAdaptor_H
#define frothCoreAdaptor_H

#include "vector.H"
#include "dictionary.H"
#include "error.H"

#include "froth/Types.h"

#include <exception>

namespace Foam
{
namespace frothCore
{

inline vector toVector(const froth::Vec3& v)
{
    return vector(v.x(), v.y(), v.z());
}

inline froth::Vec3 toVec3(const vector& v)
{
    return froth::Vec3(v.x(), v.y(), v.z());
}

//- Run a core call; turn its InvalidInput into a FatalIOError on dict
template<class Call>
auto guarded(const dictionary& dict, const char* what, Call&& call)
    -> decltype(call())
{
    try
    {
        return call();
    }
    catch (const std::exception& e)
    {
        FatalIOErrorInFunction(dict)
            << "froth: " << what << ": " << e.what() << nl
            << exit(FatalIOError);
        throw;  // not reached
    }
}

} // End namespace frothCore
} // End namespace Foam

#endif
