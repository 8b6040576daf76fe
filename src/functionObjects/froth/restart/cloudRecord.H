/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
Namespace
    Foam::frothRestart

Description
    A record of a complete cloud write, to tell a complete time directory
    from one a killed run left half written.

    OpenFOAM writes a time in order: the fields, then each function object's
    files, then uniform/functionObjects/functionObjectProperties (the state
    of every function object) last. froth writes the size and a checksum of
    each file of its cloud into its state, so the state is written after the
    cloud and describes it. At a restart the cloud is read only if its files
    match the record; a time written up to the fields but not the state, or
    up to part of the cloud, is reported with the files that are missing or
    incomplete.

SourceFiles
    cloudRecord.C

\*---------------------------------------------------------------------------*/

#ifndef frothRestart_cloudRecord_H
#define frothRestart_cloudRecord_H

#include "dictionary.H"
#include "fileName.H"
#include "stringList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace frothRestart
{

//- Each file of dir as name "size:checksum" (empty if dir does not exist)
dictionary fileRecord(const fileName& dir);

//- The files of dir that are missing, differ from the record, or are not
//- in it: one line each ("positions: 2048 bytes, 8126 written")
stringList incompleteFiles(const fileName& dir, const dictionary& record);

} // End namespace frothRestart
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif
