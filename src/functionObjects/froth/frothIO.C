/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
    froth: reading and checking the function object's dictionary.
\*---------------------------------------------------------------------------*/

#include "froth.H"
#include "frothCompat.H"
#include "frothCoreAdaptor.H"
#include "frothForce.H"
#include "frothKeywords.H"
#include "bubbleInjector.H"
#include "volFields.H"
#include "wallPolyPatch.H"
#include "uniformDimensionedFields.H"
#include "IOdictionary.H"

#include "froth/BubbleFoam.h"
#include "froth/version.h"

#include <unordered_map>

using namespace Foam::frothCore;

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<froth::Preconditioner>
Foam::functionObjects::frothFunctionObject::preconditionerNames
({
    // The names are the core's (froth::toString), as frothBench and
    // frothVerify spell them.
    {froth::Preconditioner::jacobi, froth::toString(froth::Preconditioner::jacobi)},
    {froth::Preconditioner::blockJacobi, froth::toString(froth::Preconditioner::blockJacobi)},
    {
        froth::Preconditioner::incompleteCholesky,
        froth::toString(froth::Preconditioner::incompleteCholesky)
    }
});


const Foam::Enum<froth::VolumeMethod>
Foam::functionObjects::frothFunctionObject::volumeMethodNames
({
    {froth::VolumeMethod::newton, "newton"},
    {froth::VolumeMethod::relaxation, "relaxation"}
});


const Foam::Enum<froth::BurstLaw>
Foam::functionObjects::frothFunctionObject::burstLawNames
({
    {froth::BurstLaw::hazard, "hazard"},
    {froth::BurstLaw::paper, "paper"}
});


const Foam::Enum<froth::SphereSampling>
Foam::functionObjects::frothFunctionObject::sphereSamplingNames
({
    {froth::SphereSampling::tangentPlane, "tangentPlane"},
    {froth::SphereSampling::field, "field"}
});


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{
    // The registered object, else one read from constant/ (with
    // -postProcess the solver has not created it yet), else nullptr.
    template<class Type>
    const Type* findOrRead
    (
        const Foam::fvMesh& mesh,
        const Foam::word& name,
        Foam::autoPtr<Type>& storage
    )
    {
        if (const Type* p = mesh.findObject<Type>(name))
        {
            return p;
        }
        Foam::IOobject io
        (
            name,
            mesh.time().constant(),
            mesh,
            Foam::IOobject::MUST_READ,
            Foam::IOobject::NO_WRITE,
            false
        );
        if (io.typeHeaderOk<Type>(true))
        {
            storage.reset(new Type(io));
            return storage.get();
        }
        return nullptr;
    }

    // A physical property froth took from a case file rather than from its
    // own entry: where it was written, for the error when it is bad.
    struct caseSource
    {
        Foam::fileName path;    // the file, absolute
        Foam::fileName file;    // as the user knows it: constant/transportProperties
        std::string keyword;    // there: sigma, water.rho
        Foam::label line;       // of the keyword, -1: unknown
    };

    // The core parameter an error names (froth::InvalidInput::parameter),
    // else an empty string.
    std::string parameterNamed(const std::exception& e)
    {
        const auto* bad = dynamic_cast<const froth::InvalidInput*>(&e);
        return bad ? bad->parameter() : std::string();
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::frothFunctionObject::checkKeywords
(
    const dictionary& dict,
    const wordList& known,
    const word& context
) const
{
    checkFrothKeywords(dict, known, "froth '" + name() + "'" + context);
}


void Foam::functionObjects::frothFunctionObject::readControls(const dictionary& dict)
{
    checkKeywords
    (
        dict,
        {
            // inherited from functionObject, fvMeshFunctionObject, writeFile
            "type", "libs", "region", "enabled", "log", "timeStart", "timeEnd",
            "executeControl", "executeInterval", "writeControl",
            "writeInterval", "writeToFile", "useUserTime", "updateHeader",
            // froth
            "alpha", "U", "cloud", "preset", "physicalProperties", "forces",
            "maxDeltaT", "minDeltaT", "maxDisplacement", "minInterval",
            "timeInterpolation", "walls", "solidPatches", "surfaceBand",
            "solver", "mass", "volumeCorrection", "bursting",
            "classification", "seed", "injectors", "maxBubbles",
            "killZones", "writeVTK", "writeFilms", "filmTolerance",
            "surfaces"
        },
        word::null
    );

    alphaName_ = dict.get<word>("alpha");
    UName_ = dict.getOrDefault<word>("U", "U");
    cloudName_ = dict.getOrDefault<word>("cloud", "froth");
    minInterval_ = dict.getOrDefault<scalar>("minInterval", 0);
    timeInterpolation_ = dict.getOrDefault<bool>("timeInterpolation", false);
    surfaceBand_ = dict.getOrDefault<scalar>("surfaceBand", 0);
    writeVTK_ = dict.getOrDefault<bool>("writeVTK", true);
    writeFilms_ = dict.getOrDefault<bool>("writeFilms", false);
    filmTolerance_ = dict.getOrDefault<scalar>("filmTolerance", 0);
    surfaces_.read(dict, "froth '" + name() + "'");
    if (minInterval_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "froth '" << name() << "', keyword 'minInterval': must be >= 0"
            << nl << exit(FatalIOError);
    }
    if (surfaceBand_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "froth '" << name() << "', keyword 'surfaceBand': must be >= 0"
            << nl << exit(FatalIOError);
    }
}


void Foam::functionObjects::frothFunctionObject::readParameters(const dictionary& dict)
{
    // Physical properties: transportProperties of interFoam where it has
    // them, gravity from constant/g, then the dictionary's physicalProperties.
    // Each value taken from a case file is noted with its file and keyword: a
    // bad one is reported there, with the froth keyword that overrides it.
    froth::PhysicalProperties q;
    std::unordered_map<std::string, caseSource> fromCase;
    autoPtr<IOdictionary> tpFile;
    const IOdictionary* tp =
        findOrRead<IOdictionary>(mesh_, "transportProperties", tpFile);
    if (tp)
    {
        const auto note = [&]
        (
            const char* parameter,
            const dictionary& d,
            const word& key,
            const std::string& shown
        )
        {
            const entry* e = d.findEntry(key, keyType::LITERAL);
            fromCase[parameter] = caseSource
            {
                tp->objectPath(), fileName(tp->instance())/tp->name(), shown,
                e ? e->startLineNumber() : -1
            };
        };
        wordList phases;
        if (tp->readIfPresent("phases", phases) && phases.size() == 2)
        {
            const dictionary* liquid = tp->findDict(phases[0]);
            const dictionary* gas = tp->findDict(phases[1]);
            if (liquid && liquid->found("rho"))
            {
                q.rhoLiquid = dimensionedScalar("rho", dimDensity, *liquid).value();
                note("rhoLiquid", *liquid, "rho", phases[0] + ".rho");
            }
            if (liquid && liquid->found("nu") && liquid->found("rho"))
            {
                q.muLiquid =
                    dimensionedScalar("nu", dimViscosity, *liquid).value()*q.rhoLiquid;
                note("muLiquid", *liquid, "nu", phases[0] + ".nu");
            }
            if (gas && gas->found("rho"))
            {
                q.rhoGas = dimensionedScalar("rho", dimDensity, *gas).value();
                note("rhoGas", *gas, "rho", phases[1] + ".rho");
            }
        }
        if (tp->found("sigma") && !tp->isDict("sigma"))
        {
            q.sigma = dimensionedScalar("sigma", dimMass/sqr(dimTime), *tp).value();
            note("sigma", *tp, "sigma", "sigma");
        }
    }
    autoPtr<uniformDimensionedVectorField> gFile;
    const auto* g = findOrRead<uniformDimensionedVectorField>(mesh_, "g", gFile);
    if (g)
    {
        q.g = toVec3(g->value());
        fromCase["g"] = caseSource
        {
            g->objectPath(), fileName(g->instance())/g->name(), "value", -1
        };
    }
    bool gravity = (g != nullptr);
    if (dict.found("physicalProperties"))
    {
        const dictionary& pd = dict.subDict("physicalProperties");
        checkKeywords
        (
            pd,
            {"sigma", "rhoLiquid", "rhoGas", "muGas", "muLiquid", "g",
             "filmThickness", "bubbleRadius", "liquidFraction", "referenceStep"},
            " physicalProperties"
        );
        q.sigma = pd.getOrDefault<scalar>("sigma", q.sigma);
        q.rhoLiquid = pd.getOrDefault<scalar>("rhoLiquid", q.rhoLiquid);
        q.rhoGas = pd.getOrDefault<scalar>("rhoGas", q.rhoGas);
        q.muGas = pd.getOrDefault<scalar>("muGas", q.muGas);
        q.muLiquid = pd.getOrDefault<scalar>("muLiquid", q.muLiquid);
        if (pd.found("g"))
        {
            q.g = toVec3(pd.get<vector>("g"));
            gravity = true;
        }
        q.filmThickness = pd.getOrDefault<scalar>("filmThickness", q.filmThickness);
        q.bubbleRadius = pd.getOrDefault<scalar>("bubbleRadius", q.bubbleRadius);
        q.liquidFraction = pd.getOrDefault<scalar>("liquidFraction", q.liquidFraction);
        q.referenceStep = pd.getOrDefault<scalar>("referenceStep", q.referenceStep);
        for (auto it = fromCase.begin(); it != fromCase.end();)
        {
            it = pd.found(word(it->first)) ? fromCase.erase(it) : std::next(it);
        }
    }
    // Gravity has no default: its direction is the case's (damBreak's is -y).
    if (!gravity)
    {
        const IOobject gIO("g", mesh_.time().constant(), mesh_);
        FatalIOErrorInFunction(gIO.objectPath())
            << "froth '" << name() << "': no gravity: the solver registered"
            << " no g and there is no file constant/g" << nl
            << "    gravity has no default (its direction is the case's):"
            << " write constant/g, or set it with"
            << " physicalProperties { g (0 0 -9.81); } in the froth entry"
            << nl << exit(FatalIOError);
    }

    // The core rejected a value froth took from a case file: name that file
    // and keyword, and the froth keyword that overrides it.
    const auto rejectCaseValue = [&](const std::exception& e)
    {
        const std::string what(e.what());
        const auto it = fromCase.find(parameterNamed(e));
        if (it == fromCase.end())
        {
            return;
        }
        const caseSource& s = it->second;
        FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, s.path, s.line, s.line)
            << "froth '" << name() << "': " << what.c_str() << nl
            << "    froth took " << it->first.c_str() << " from "
            << s.file.c_str() << ", keyword '" << s.keyword.c_str() << "';"
            << " override with physicalProperties { " << it->first.c_str()
            << " ...; } in the froth entry" << nl
            << exit(FatalIOError);
    };

    // Defaults: a preset, or the physical defaults.
    const word presetName(dict.getOrDefault<word>("preset", word::null));
    if (presetName.size())
    {
        defaults_ = guarded
        (
            dict, "keyword 'preset'",
            [&]{ return froth::Parameters::preset(presetName); }
        );
        // The case's fluid, whatever the preset's scene was.  The capillary
        // length of the flotation law, sqrt(sigma/(rho_l g)), follows the
        // case's density and gravity with the preset's sigma
        // (sigma = l_c^2 rho_l g); no gravity: no menisci, l_c = 1 m as in
        // fromPhysics.
        const scalar sigmaPreset =
            sqr(defaults_.capillaryLength)*defaults_.rhoLiquid*defaults_.g.norm();
        const scalar rhoG = q.rhoLiquid*q.g.norm();
        defaults_.capillaryLength =
            (rhoG > 0 && sigmaPreset > 0) ? std::sqrt(sigmaPreset/rhoG) : 1;
        defaults_.rhoLiquid = q.rhoLiquid;
        defaults_.rhoGas = q.rhoGas;
        defaults_.muLiquid = q.muLiquid;
        defaults_.g = q.g;
    }
    else
    {
        try
        {
            defaults_ = froth::Parameters::fromPhysics(q);
        }
        catch (const std::exception& e)
        {
            rejectCaseValue(e);
            const std::string parameter(parameterNamed(e));
            FatalIOErrorInFunction(dict)
                << "froth '" << name() << "', keyword 'physicalProperties"
                << (parameter.size() ? ("." + parameter).c_str() : "")
                << "': " << e.what() << nl << exit(FatalIOError);
        }
    }
    // The mesh's alpha = 0.5 surface is flat within a cell, and bubbles are
    // about a cell across: the tangent plane at the centre gives phi on the
    // sphere as well as a search per sample would, for nothing.
    defaults_.sphereSampling = froth::SphereSampling::tangentPlane;
    params_ = defaults_;

    // Forces: only those listed are evaluated.
    if (dict.found("forces"))
    {
        const dictionary& fd = dict.subDict("forces");
        frothForce::disableAll(params_);
        for (const entry& e : fd)
        {
            const dictionary empty;
            const dictionary& md = e.isDict() ? e.dict() : empty;
            frothForce::New(e.keyword(), md)->configure(defaults_, params_);
        }
    }

    params_.maxStep = dict.getOrDefault<scalar>("maxDeltaT", params_.maxStep);
    params_.minStep = dict.getOrDefault<scalar>("minDeltaT", params_.minStep);
    params_.maxDisplacement =
        dict.getOrDefault<scalar>("maxDisplacement", params_.maxDisplacement);
    params_.walls = dict.getOrDefault<bool>("walls", params_.walls);
    params_.seed = dict.getOrDefault<label>("seed", label(params_.seed));

    if (dict.found("solver"))
    {
        const dictionary& sd = dict.subDict("solver");
        checkKeywords
        (
            sd,
            {
                "preconditioner", "tolerance", "maxIterations", "warmStart",
                "loneBubbles", "multirate"
            },
            " solver"
        );
        params_.preconditioner =
            preconditionerNames.getOrDefault("preconditioner", sd, params_.preconditioner);
        params_.pcgTolerance =
            sd.getOrDefault<scalar>("tolerance", params_.pcgTolerance);
        params_.pcgMaxIterations =
            sd.getOrDefault<label>("maxIterations", params_.pcgMaxIterations);
        params_.warmStart = sd.getOrDefault<bool>("warmStart", params_.warmStart);
        params_.loneBubbles =
            sd.getOrDefault<bool>("loneBubbles", params_.loneBubbles);
        params_.multirate =
            sd.getOrDefault<bool>("multirate", params_.multirate);
    }
    if (dict.found("mass"))
    {
        const dictionary& md = dict.subDict("mass");
        checkKeywords(md, {"addedMass", "filmMassFraction"}, " mass");
        params_.addedMass = md.getOrDefault<scalar>("addedMass", params_.addedMass);
        params_.filmMassFraction =
            md.getOrDefault<scalar>("filmMassFraction", params_.filmMassFraction);
    }
    if (dict.found("volumeCorrection"))
    {
        const dictionary& vd = dict.subDict("volumeCorrection");
        checkKeywords
        (
            vd,
            {"method", "gamma", "passes", "passShare", "damping", "solidFactor", "measure"},
            " volumeCorrection"
        );
        params_.volumeMethod =
            volumeMethodNames.getOrDefault("method", vd, params_.volumeMethod);
        params_.volumeCorrection =
            vd.getOrDefault<scalar>("gamma", params_.volumeCorrection);
        params_.volumePasses = vd.getOrDefault<label>("passes", params_.volumePasses);
        params_.volumePassShare =
            vd.getOrDefault<scalar>("passShare", params_.volumePassShare);
        params_.volumeDamping =
            vd.getOrDefault<scalar>("damping", params_.volumeDamping);
        params_.solidVolumeFactor =
            vd.getOrDefault<scalar>("solidFactor", params_.solidVolumeFactor);
        params_.measureVolumes =
            vd.getOrDefault<bool>("measure", params_.measureVolumes);
    }
    if (dict.found("bursting"))
    {
        const dictionary& bd = dict.subDict("bursting");
        checkKeywords
        (
            bd,
            {"law", "rate", "referenceStep", "coalesce", "wallFactor", "wallDistance", "hangingTime"},
            " bursting"
        );
        params_.burstLaw = burstLawNames.getOrDefault("law", bd, params_.burstLaw);
        params_.burstRate = bd.getOrDefault<scalar>("rate", params_.burstRate);
        params_.burstReferenceStep =
            bd.getOrDefault<scalar>("referenceStep", params_.burstReferenceStep);
        params_.coalesce = bd.getOrDefault<bool>("coalesce", params_.coalesce);
        params_.wallBurstFactor =
            bd.getOrDefault<scalar>("wallFactor", params_.wallBurstFactor);
        params_.wallBurstDistance =
            bd.getOrDefault<scalar>("wallDistance", params_.wallBurstDistance);
        params_.hangingTime =
            bd.getOrDefault<scalar>("hangingTime", params_.hangingTime);
    }
    if (dict.found("classification"))
    {
        const dictionary& cd = dict.subDict("classification");
        checkKeywords(cd, {"samples", "sphereSampling"}, " classification");
        params_.sphereSamples = cd.getOrDefault<label>("samples", params_.sphereSamples);
        params_.sphereSampling = sphereSamplingNames.getOrDefault
        (
            "sphereSampling", cd, params_.sphereSampling
        );
    }

    try
    {
        params_.validate();
    }
    catch (const std::exception& e)
    {
        // The core names its parameters; say which keyword sets each: a
        // force model's from the core's table, the others here.
        static const std::pair<const char*, const char*> keywords[] =
        {
            {"rhoLiquid", "physicalProperties.rhoLiquid"},
            {"rhoGas", "physicalProperties.rhoGas"},
            {"muLiquid", "physicalProperties.muLiquid"},
            {"surfaceTension", "physicalProperties.sigma"},
            {"referenceRadius", "physicalProperties.bubbleRadius"},
            {"capillaryLength", "physicalProperties"},
            {"filmThickness", "physicalProperties.filmThickness"},
            {"addedMass", "mass.addedMass"},
            {"filmMassFraction", "mass.filmMassFraction"},
            {"maxStep", "maxDeltaT"},
            {"minStep", "minDeltaT"},
            {"maxDisplacement", "maxDisplacement"},
            {"pcgTolerance", "solver.tolerance"},
            {"pcgMaxIterations", "solver.maxIterations"},
            {"volumePasses", "volumeCorrection.passes"},
            {"volumePassShare", "volumeCorrection.passShare"},
            {"volumeDamping", "volumeCorrection.damping"},
            {"volumeCorrection", "volumeCorrection.gamma"},
            {"solidVolumeFactor", "volumeCorrection.solidFactor"},
            {"burstReferenceStep", "bursting.referenceStep"},
            {"burstRate", "bursting.rate"},
            {"wallBurstFactor", "bursting.wallFactor"},
            {"wallBurstDistance", "bursting.wallDistance"},
            {"hangingTime", "bursting.hangingTime"},
            {"sphereSamples", "classification.samples"},
            {"g", "physicalProperties.g"}
        };
        const std::string what(e.what());
        rejectCaseValue(e);
        const std::string parameter(parameterNamed(e));
        std::string keyword(frothForce::keywordOf(parameter));
        for (const auto& k : keywords)
        {
            if (keyword.empty() && parameter == k.first)
            {
                keyword = k.second;
            }
        }
        FatalIOErrorInFunction(dict)
            << "froth '" << name() << "'"
            << (keyword.size() ? (", keyword '" + keyword + "'").c_str() : "")
            << ": " << what.c_str() << nl << exit(FatalIOError);
    }
}


void Foam::functionObjects::frothFunctionObject::readInjection(const dictionary& dict)
{
    injectors_.clear();
    maxInjectedDiameter_ = 0;
    if (dict.found("injectors"))
    {
        const dictionary& id = dict.subDict("injectors");
        label k = 0;
        for (const entry& e : id)
        {
            if (!e.isDict())
            {
                FatalIOErrorInFunction(id)
                    << "froth '" << name() << "' injectors: entry '"
                    << e.keyword() << "' is not a dictionary" << nl
                    << exit(FatalIOError);
            }
            // Each injector's random numbers: the seed and its position.
            injectors_.append
            (
                bubbleInjector::New
                (
                    e.keyword(), mesh_, e.dict(), label(params_.seed)*7919 + k
                )
            );
            ++k;
        }
    }
    for (const bubbleInjector& inj : injectors_)
    {
        maxInjectedDiameter_ = max(maxInjectedDiameter_, inj.maxDiameter());
    }

    maxBubbles_ = dict.getOrDefault<label>("maxBubbles", 1000000);
    if (maxBubbles_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "froth '" << name() << "', keyword 'maxBubbles': must be >= 0, not "
            << maxBubbles_ << nl << exit(FatalIOError);
    }

    killZones_.clear();
    if (dict.found("killZones"))
    {
        const dictionary& kd = dict.subDict("killZones");
        for (const entry& e : kd)
        {
            if (!e.isDict())
            {
                FatalIOErrorInFunction(kd)
                    << "froth '" << name() << "' killZones: entry '"
                    << e.keyword() << "' must be a dictionary { box (min max); }"
                    << nl << exit(FatalIOError);
            }
            checkKeywords(e.dict(), {"box"}, " killZones " + e.keyword());
            const boundBox bb(e.dict().get<boundBox>("box"));
            if (!bb.valid())
            {
                FatalIOErrorInFunction(e.dict())
                    << "froth '" << name() << "' killZones " << e.keyword()
                    << ", keyword 'box': min must be < max" << nl
                    << exit(FatalIOError);
            }
            killZones_.append(bb);
        }
    }
}

Foam::labelHashSet
Foam::functionObjects::frothFunctionObject::readSolidPatches
(
    const dictionary& dict
) const
{
    labelHashSet solidPatches;
    if (dict.found("solidPatches"))
    {
        const wordRes names(dict.get<wordRes>("solidPatches"));
        solidPatches = mesh_.boundaryMesh().patchSet(names, false, true);
        if (solidPatches.empty())
        {
            FatalIOErrorInFunction(dict)
                << "froth '" << name() << "', keyword 'solidPatches': "
                << names << " matches no patch; patches: "
                << mesh_.boundaryMesh().names() << nl << exit(FatalIOError);
        }
    }
    else
    {
        for (const polyPatch& pp : mesh_.boundaryMesh())
        {
            if (isA<wallPolyPatch>(pp))
            {
                solidPatches.insert(pp.index());
            }
        }
    }
    return solidPatches;
}


void Foam::functionObjects::frothFunctionObject::logModels() const
{
    const froth::FieldNeeds needs = foam_->needs();
    Log << type() << " " << name() << ": froth core " << froth::versionString()
        << ", OpenFOAM API " << frothCompat::openfoamApi << nl
        << "    liquid phase fraction " << alphaName_ << ", velocity " << UName_
        << ", cloud " << cloudName_ << nl
        << "    models:";
    if (log)
    {
        frothForce::log(Info, params_);
    }
    if (params_.walls) Log << " walls";
    if (params_.burstRate > 0)
    {
        Log << " bursting(rate " << params_.burstRate << (params_.coalesce ? ", coalescing" : "");
        if (params_.wallBurstFactor != 1) Log << ", x" << params_.wallBurstFactor << " at walls";
        Log << ")";
    }
    if (params_.hangingTime > 0) Log << " hanging(" << params_.hangingTime << " s)";
    Log << nl << "    sampled: phi" << (needs.liquidVelocity ? ", U" : "")
        << (needs.sphereSamples ? ", sphere samples" : "")
        << (needs.solid ? ", psi" : "") << nl
        << "    solver: PCG, " << preconditionerNames[params_.preconditioner]
        << ", max step " << params_.maxStep << " s" << nl
        << "    volume correction: " << volumeMethodNames[params_.volumeMethod]
        << ", gamma " << params_.volumeCorrection << " 1/s, passes "
        << params_.volumePasses << nl
        << "    injectors: " << injectors_.size() << nl << endl;
}


// ************************************************************************* //
