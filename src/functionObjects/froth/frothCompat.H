/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
Description
    Everything in froth that depends on the OpenFOAM version, in one place.

    Tested: OpenFOAM v1912 (ESI), as shipped by Debian 12.
    Other versions: adapt the definitions here, not the code that uses them.
\*---------------------------------------------------------------------------*/

#ifndef frothCompat_H
#define frothCompat_H

#include "foamVersion.H"

#if !defined(OPENFOAM) || (OPENFOAM < 1912)
    #error "froth needs OpenFOAM v1912 or newer (ESI, openfoam.com line)"
#endif

namespace Foam
{
namespace frothCompat
{

//- OpenFOAM API number this build was compiled against, e.g. 1912
constexpr int openfoamApi = OPENFOAM;

} // End namespace frothCompat
} // End namespace Foam

#endif
