/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
Description
    Stop on keywords a froth dictionary does not know: OpenFOAM ignores
    unknown entries, so a typo would otherwise silently fall back to a
    default.
\*---------------------------------------------------------------------------*/

#ifndef frothKeywords_H
#define frothKeywords_H

#include "dictionary.H"
#include "wordList.H"
#include "error.H"

namespace Foam
{

//- FatalIOError naming the first entry of dict that is not in known;
//- where says whose dictionary it is (e.g. "froth force 'drag'")
inline void checkFrothKeywords
(
    const dictionary& dict,
    const wordList& known,
    const std::string& where
)
{
    for (const entry& e : dict)
    {
        if (!known.found(e.keyword()))
        {
            FatalIOErrorInFunction(dict)
                << where.c_str() << ": unknown keyword '" << e.keyword()
                << "'; known keywords: " << known << nl
                << exit(FatalIOError);
        }
    }
}

} // End namespace Foam

#endif
