/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
    froth: a restart reads only a cloud that was written completely
    (cloudRecord.H).
\*---------------------------------------------------------------------------*/

#include "froth.H"
#include "frothCloud.H"
#include "cloudRecord.H"
#include "OSspecific.H"

#include "froth/BubbleFoam.h"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{
    // The latest time directory before time t, else an empty word.
    Foam::word previousTime(const Foam::Time& time)
    {
        Foam::word best;
        Foam::scalar bestValue = -Foam::GREAT;
        for (const Foam::instant& i : time.times())
        {
            if (i.value() < time.value() - 0.5*Foam::SMALL && i.value() > bestValue)
            {
                best = i.name();
                bestValue = i.value();
            }
        }
        return best;
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::frothFunctionObject::recordCloudWrite()
{
    const Time& time = mesh_.time();
    const fileName dir(time.path()/time.timeName()/cloud::prefix/cloudName_);

    List<dictionary> procFiles(Pstream::nProcs());
    procFiles[Pstream::myProcNo()] = frothRestart::fileRecord(dir);
    Pstream::gatherList(procFiles);
    Pstream::scatterList(procFiles);
    dictionary files;
    forAll(procFiles, proci)
    {
        files.add(word("processor" + Foam::name(proci)), procFiles[proci]);
    }
    setProperty("cloudFiles", files);
    setProperty("cloudProcessors", Pstream::nProcs());
    setProperty("cloudBubbles", label(foam_->bubbles().size()));
    // The time last: the mark that the record is whole.
    setProperty("cloudTime", string(time.timeName()));
}


void Foam::functionObjects::frothFunctionObject::checkRestartComplete()
{
    const Time& time = mesh_.time();
    const word t(time.timeName());
    const fileName timeDir(time.path()/t);
    const fileName dir(timeDir/cloud::prefix/cloudName_);
    const fileName state(timeDir/"uniform"/"functionObjects"/"functionObjectProperties");
    // As the user finds them from the case: processorN/<time>/...
    const std::string where
    (
        Pstream::parRun()
      ? "processor" + Foam::name(Pstream::myProcNo()) + "/" + t : std::string(t)
    );
    const std::string shown(where + "/" + cloud::prefix + "/" + cloudName_);
    const std::string stateShown
    (
        where + "/uniform/functionObjects/functionObjectProperties"
    );

    const dictionary& props = propertyDict();
    const bool recorded =
        props.isDict("cloudFiles")
     && props.getOrDefault<string>("cloudTime", string()) == t;

    stringList bad;
    string why;
    if (recorded)
    {
        if (props.getOrDefault<label>("cloudProcessors", -1) != Pstream::nProcs())
        {
            // Decomposed or reconstructed since: the files are not the ones
            // recorded; readRestart still checks the number of bubbles.
            return;
        }
        const word proc(word("processor" + Foam::name(Pstream::myProcNo())));
        const dictionary* files = props.subDict("cloudFiles").findDict(proc);
        bad = frothRestart::incompleteFiles(dir, files ? *files : dictionary());
        why = "its files differ from the record of their write in " + stateShown;
    }
    else if (props.found("injected") && !props.found("cloudTime"))
    {
        // Written by a froth that kept no record: a state cut short does
        // not parse, so this one is whole, and so is the cloud before it.
        return;
    }
    else if (isDir(dir) && readDir(dir, fileName::FILE).size())
    {
        for (const fileName& f : readDir(dir, fileName::FILE))
        {
            bad.append(f + ": no record of a complete write");
        }
        why =
            isFile(state)
          ? "the state " + stateShown + " has no record of its write"
          : "the state " + stateShown + " is missing";
    }
    else if (isFile(timeDir/"uniform"/"time") && !isFile(state))
    {
        // Written up to the fields: the run stopped before the function
        // objects' state, so whether froth held bubbles here is unknown.
        bad.append("functionObjectProperties: missing");
        why = "the run that wrote it stopped before the function objects' state";
    }

    if (bad.size())
    {
        const word before(previousTime(time));
        FatalIOErrorInFunction(dict_)
            << "froth '" << name() << "': the bubbles of time " << t << " ("
            << shown.c_str() << ") are incomplete: " << why.c_str()
            << ". The run that wrote time " << t
            << " was stopped while writing it:" << nl;
        for (const string& b : bad)
        {
            FatalIOError << "        " << b.c_str() << nl;
        }
        FatalIOError
            << "    Restart from an earlier time: delete " << t;
        if (before.size())
        {
            FatalIOError
                << ", or set startFrom startTime; startTime " << before
                << "; in system/controlDict";
        }
        FatalIOError << "." << nl << exit(FatalIOError);
    }
}


// ************************************************************************* //
