/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
    froth: Lagrangian bubble foam function object: its lifecycle
    (construct, read, execute, write). The dictionary is read in frothIO.C,
    the foam's state kept in frothState.C, the output written in
    frothOutput.C.
\*---------------------------------------------------------------------------*/

#include "froth.H"
#include "frothCoreAdaptor.H"
#include "frothCloud.H"
#include "bubbleInjector.H"
#include "meshSampler.H"
#include "meshFields.H"
#include "containerPatches.H"
#include "volFields.H"
#include "addToRunTimeSelectionTable.H"

#include "froth/BubbleFoam.h"
#include "froth/PowerDiagram.h"

#include <algorithm>

using namespace Foam::frothCore;

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(frothFunctionObject, 0);
    addToRunTimeSelectionTable(functionObject, frothFunctionObject, dictionary);
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{
    // Statistics of several advances in one fluid step: sums and maxima of
    // the per-advance numbers, the state numbers of the last.
    void accumulate(froth::StepStats& acc, const froth::StepStats& s, bool first)
    {
        if (first)
        {
            acc = s;
            return;
        }
        froth::StepStats sum = s;
        sum.dt += acc.dt;
        sum.substeps += acc.substeps;
        sum.retries += acc.retries;
        sum.pcgIterations += acc.pcgIterations;
        sum.pcgMaxIterations = std::max(sum.pcgMaxIterations, acc.pcgMaxIterations);
        sum.pcgConverged = sum.pcgConverged && acc.pcgConverged;
        sum.maxVolumeError = std::max(sum.maxVolumeError, acc.maxVolumeError);
        sum.maxSpeed = std::max(sum.maxSpeed, acc.maxSpeed);
        sum.seconds.add(acc.seconds);
        acc = sum;
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class FieldType>
const FieldType* Foam::functionObjects::frothFunctionObject::lookupField
(
    const word& fieldName,
    const word& keyword
) const
{
    const FieldType* fieldPtr = mesh_.findObject<FieldType>(fieldName);
    if (!fieldPtr)
    {
        FatalErrorInFunction
            << "froth '" << name() << "': keyword '" << keyword << "'"
            << (dict_.found(keyword) ? "" : " (not set: its default)")
            << " names field '" << fieldName << "', but there is no "
            << FieldType::typeName << " of that name in region '"
            << mesh_.name() << "'." << nl
            << "    Available " << FieldType::typeName << " fields: "
            << mesh_.sortedNames<FieldType>() << nl
            << exit(FatalError);
    }
    return fieldPtr;
}


void Foam::functionObjects::frothFunctionObject::inject
(
    const scalar t,
    const volScalarField* alpha,
    const volVectorField* U
)
{
    DynamicList<bubbleInjector::newBubble> born;
    for (bubbleInjector& inj : injectors_)
    {
        inj.inject(injectedTo_, t, alpha, U, born);
    }
    injectedTo_ = t;

    const label room = max(label(0), maxBubbles_ - label(foam_->bubbles().size()));
    const label n = min(born.size(), room);
    if (n < born.size())
    {
        // Once as a warning, then counted and reported at each write time
        // (a warning per step would flood the log of a long run).
        if (!notInjected_)
        {
            WarningInFunction
                << "froth '" << name() << "': maxBubbles " << maxBubbles_
                << " reached at t = " << t << "; " << born.size() - n
                << " bubbles not injected (counted from now on, reported at"
                << " each write time)" << endl;
        }
        notInjected_ += born.size() - n;
    }
    if (!n)
    {
        return;
    }
    std::vector<froth::Vec3> x(n), v(n);
    std::vector<froth::Scalar> r(n);
    for (label i = 0; i < n; ++i)
    {
        x[i] = toVec3(born[i].x);
        v[i] = toVec3(born[i].U);
        r[i] = 0.5*born[i].d;
    }
    guarded(dict_, "injection", [&]{ return foam_->inject(x, v, r); });
}


void Foam::functionObjects::frothFunctionObject::removeLost()
{
    const froth::Bubbles& b = foam_->bubbles();
    const label n = b.size();
    pointField x(n);
    labelList cells(n);
    for (label i = 0; i < n; ++i)
    {
        x[i] = toVector(b.x[i]);
        cells[i] = label(b.hint[i]);
    }
    labelList owner;
    frothSampling::locateAll(*sampler_, x, cells, owner);

    std::vector<froth::BubbleId> left, killed;
    boolList lost(n, false);
    for (label i = 0; i < n; ++i)
    {
        if (owner[i] < 0)
        {
            left.push_back(b.id[i]);
            lost[i] = true;
            continue;
        }
        for (const boundBox& bb : killZones_)
        {
            if (bb.contains(x[i]))
            {
                killed.push_back(b.id[i]);
                lost[i] = true;
                break;
            }
        }
    }

    // The cloud from the same cells, while the topology still indexes the
    // bubbles as they are now.
    updateCloud(x, cells, owner, lost);

    if (left.size())
    {
        foam_->remove(left, froth::Removal::left);
    }
    if (killed.size())
    {
        foam_->remove(killed, froth::Removal::killed);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::frothFunctionObject::frothFunctionObject
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    // The keywords' values and their defaults: read() below, the one place.
    alphaName_(),
    UName_(),
    cloudName_(),
    maxBubbles_(0),
    notInjected_(0),
    minInterval_(0),
    timeInterpolation_(false),
    surfaceBand_(0),
    writeVTK_(false),
    writeFilms_(false),
    filmTolerance_(0),
    maxInjectedDiameter_(0),
    injectedTo_(runTime.value()),
    runCpu_(),
    cpuSeconds_(0),
    dict_(),
    defaultSolids_(true),
    closedPatchesFound_(false),
    meshChanged_(false),
    URelative_(),
    URelativeOld_(),
    MRFReported_(false)
{
    // OpenFOAM turns a FatalError while constructing a function object into
    // a warning and runs on without it; bad input to froth must stop the run.
    try
    {
        read(dict);
    }
    catch (const Foam::IOerror&)
    {
        throw;
    }
    catch (const Foam::error& err)
    {
        FatalIOErrorInFunction(dict)
            << "froth '" << name << "': " << err.message().c_str() << nl
            << exit(FatalIOError);
    }
}


Foam::functionObjects::frothFunctionObject::~frothFunctionObject()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::frothFunctionObject::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);
    dict_ = dict;

    readControls(dict);

    // The fields are looked up at each execute: with -postProcess they are
    // read after the function objects are constructed.

    readParameters(dict);

    if (foam_)
    {
        // Re-read at run time (runTimeModifiable): new parameters, same foam,
        // same injectors and patches.
        guarded(dict, "parameters", [&]{ foam_->setParameters(params_); return 0; });
        Log << type() << " " << name() << ": parameters re-read" << nl;
        return true;
    }

    readInjection(dict);

    if (Pstream::master() && writeToFile())
    {
        writeFileHeader(file());
    }

    frothSampling::checkNotPeriodic(mesh_, dict, name());

    // The solid patches; the patches that the velocity conditions close
    // join them at the first step (addClosedPatches).
    const labelHashSet solidPatches(readSolidPatches(dict));
    defaultSolids_ = !dict.found("solidPatches");

    sampler_.reset(new frothSampling::meshSampler(mesh_, solidPatches));
    if (timeInterpolation_)
    {
        previousSampler_.reset(new frothSampling::meshSampler(mesh_, solidPatches));
    }

    foam_.reset(new froth::BubbleFoam(params_));
    {
        froth::BubbleFoam::State start;
        start.time = mesh_.time().value();
        foam_->restore(start);
    }
    checkRestartComplete();
    cloud_.reset(new frothCloud(mesh_, cloudName_, params_.rhoGas));
    // Written by write() after the foam has reached the write time, not
    // by the case's write before it.
    cloud_->writeOpt() = IOobject::NO_WRITE;
    readRestart();
    if (const volVectorField* U = mesh_.findObject<volVectorField>(UName_))
    {
        addClosedPatches(*U);
    }

    logModels();

    return true;
}


bool Foam::functionObjects::frothFunctionObject::execute()
{
    const clockValue start(true);
    const scalar cpuStart = runCpu_.elapsedCpuTime();

    const volScalarField* alpha = lookupField<volScalarField>(alphaName_, "alpha");
    const volVectorField* U = lookupField<volVectorField>(UName_, "U");
    const scalar t = mesh_.time().value();
    if (!closedPatchesFound_)
    {
        addClosedPatches(*U);
    }

    // Super-cycling: advance only every minInterval (and at write times).
    const bool due =
        (t - foam_->time() >= minInterval_ - SMALL) || mesh_.time().writeTime();
    if (!due)
    {
        return true;
    }

    // In an MRF zone the mesh stands still in the rotating frame: the
    // bubbles move with the velocity relative to it, as alpha does.
    const volVectorField& UAbsolute = *U;
    U = relativeVelocity(UAbsolute, URelative_);

    if (meshChanged_ || mesh_.moving() || mesh_.topoChanging())
    {
        meshChanged_ = false;
        sampler_->moveMesh();
        if (previousSampler_.valid())
        {
            previousSampler_->moveMesh();
        }
    }

    inject(t, alpha, U);

    // Where phi must be exact: around the bubbles.
    const froth::Bubbles& b = foam_->bubbles();
    pointField bubbles(label(b.size()));
    scalar rMax = 0;
    for (std::size_t i = 0; i < b.size(); ++i)
    {
        bubbles[i] = toVector(b.x[i]);
        rMax = max(rMax, b.r[i]);
    }
    const scalar band =
        (surfaceBand_ > 0)
      ? surfaceBand_
      : 4*max(2*rMax, maxInjectedDiameter_) + SMALL;

    const froth::FieldNeeds needs = foam_->needs();
    sampler_->updateFields(alpha, needs.liquidVelocity ? U : nullptr, bubbles, band);
    if (previousSampler_.valid())
    {
        previousSampler_->updateFields
        (
            &alpha->oldTime(),
            needs.liquidVelocity
          ? relativeVelocity(UAbsolute.oldTime(), URelativeOld_)
          : nullptr,
            bubbles,
            band
        );
    }

    frothSampling::meshLiquid liquid(*sampler_, needs.liquidVelocity);
    frothSampling::meshSolid solid(*sampler_, band);
    const froth::SolidField* solidPtr = needs.solid ? &solid : nullptr;

    froth::StepStats stats;
    const scalar t0 = foam_->time();
    if (previousSampler_.valid() && t > t0)
    {
        // Piecewise: each piece sees the fields blended at its midpoint.
        const scalar tOld = t - mesh_.time().deltaTValue();
        const label nPieces = max(label(1), label(std::ceil((t - t0)/params_.maxStep - 1e-9)));
        for (label k = 0; k < nPieces; ++k)
        {
            const scalar ta = t0 + (t - t0)*k/nPieces;
            const scalar tb = (k + 1 == nPieces) ? t : t0 + (t - t0)*(k + 1)/nPieces;
            const scalar w = min(max((0.5*(ta + tb) - tOld)/max(t - tOld, SMALL), 0), 1);
            liquid.setTimeBlend(previousSampler_.get(), w);
            const froth::StepStats s = guarded
            (
                dict_, "foam step",
                [&]{ return foam_->advanceTo(&liquid, solidPtr, tb); }
            );
            accumulate(stats, s, k == 0);
        }
    }
    else
    {
        stats = guarded
        (
            dict_, "foam step",
            [&]{ return foam_->advanceTo(&liquid, solidPtr, t); }
        );
    }

    // Removes (counted) the bubbles that left or entered a kill zone, and
    // refills the registered cloud with the others.
    removeLost();
    if (!foam_->balanced())
    {
        FatalErrorInFunction
            << "froth '" << name() << "': bookkeeping does not balance "
            << "(injected != alive + burst + merged + left + killed)"
            << exit(FatalError);
    }
    stats.total = foam_->counters();
    stats.alive = foam_->bubbles().size();

    syncReplicas();

    writeStats(stats, start.elapsed(), runCpu_.elapsedCpuTime() - cpuStart);
    return true;
}


bool Foam::functionObjects::frothFunctionObject::write()
{
    // The foam is written with the fields, at the case's write times,
    // whatever the function object's writeControl; with -postProcess at
    // every time processed.
    if (!mesh_.time().writeTime() && !functionObject::postProcess)
    {
        return true;
    }

    if (notInjected_)
    {
        Log << "froth '" << name() << "': " << notInjected_
            << " bubbles not injected so far (maxBubbles " << maxBubbles_
            << ")" << endl;
    }

    // A diagram of the bubbles as written, built when the first writer asks.
    writtenDiagram_.reset();

    // 17 digits: a restart from this time continues exactly.
    const unsigned oldPrecision = IOstream::defaultPrecision();
    IOstream::defaultPrecision(17);
    cloud_->write();
    IOstream::defaultPrecision(oldPrecision);

    writeState();

    if (writeVTK_)
    {
        writeVTK();
    }
    if (surfaces_.active() && Pstream::master())
    {
        // Every processor holds the whole foam: the master writes it all.
        const label nFaces = surfaces_.write
        (
            foam_->bubbles(),
            writtenDiagram(),
            mesh_.time().globalPath()/functionObject::outputPrefix/name()
           /"surfaces",
            instant(mesh_.time().value(), mesh_.time().timeName())
        );
        Log << type() << " " << name() << ": surfaces, " << nFaces
            << " faces" << endl;
    }
    writtenDiagram_.reset();
    return true;
}


// ************************************************************************* //
