/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
    froth: Lagrangian bubble foam function object.
\*---------------------------------------------------------------------------*/

#include "froth.H"
#include "frothCompat.H"
#include "frothCloud.H"
#include "frothForce.H"
#include "frothKeywords.H"
#include "bubbleInjector.H"
#include "meshSampler.H"
#include "meshFields.H"
#include "volFields.H"
#include "wallPolyPatch.H"
#include "uniformDimensionedFields.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "addToRunTimeSelectionTable.H"

#include "froth/BubbleFoam.h"
#include "froth/PowerDiagram.h"
#include "froth/version.h"

#include <algorithm>
#include <unordered_map>
#include <fstream>
#include <iomanip>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(froth, 0);
    addToRunTimeSelectionTable(functionObject, froth, dictionary);
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{
    using ::froth::Vec3;

    inline Foam::vector toVector(const Vec3& v)
    {
        return Foam::vector(v.x(), v.y(), v.z());
    }

    inline Vec3 toVec3(const Foam::vector& v)
    {
        return Vec3(v.x(), v.y(), v.z());
    }

    // Run a core call; turn its InvalidInput into a FatalIOError on dict.
    template<class Call>
    auto guarded(const Foam::dictionary& dict, const char* what, Call&& call)
        -> decltype(call())
    {
        try
        {
            return call();
        }
        catch (const std::exception& e)
        {
            FatalIOErrorInFunction(dict)
                << "froth: " << what << ": " << e.what() << Foam::nl
                << Foam::exit(Foam::FatalIOError);
            throw;  // not reached
        }
    }

    // Statistics of several advances in one fluid step: sums and maxima of
    // the per-advance numbers, the state numbers of the last.
    void accumulate(::froth::StepStats& acc, const ::froth::StepStats& s, bool first)
    {
        if (first)
        {
            acc = s;
            return;
        }
        ::froth::StepStats sum = s;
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

    // The core parameter an InvalidInput names ("parameter sigma = 0: ..."),
    // else an empty string.
    std::string parameterNamed(const std::string& what)
    {
        const std::string tag("parameter ");
        const auto start = what.find(tag);
        if (start == std::string::npos)
        {
            return std::string();
        }
        const auto begin = start + tag.size();
        const auto end = what.find_first_of(" =:,", begin);
        return what.substr(begin, end == std::string::npos ? end : end - begin);
    }

    const char* preconditionerName(::froth::Preconditioner p)
    {
        switch (p)
        {
            case ::froth::Preconditioner::jacobi: return "jacobi";
            case ::froth::Preconditioner::blockJacobi: return "blockJacobi";
            case ::froth::Preconditioner::incompleteCholesky:
                return "incompleteCholesky";
        }
        return "?";
    }

    const char* volumeMethodName(::froth::VolumeMethod m)
    {
        switch (m)
        {
            case ::froth::VolumeMethod::newton: return "newton";
            case ::froth::VolumeMethod::relaxation: return "relaxation";
        }
        return "?";
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class FieldType>
const FieldType* Foam::functionObjects::froth::lookupField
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


void Foam::functionObjects::froth::checkKeywords
(
    const dictionary& dict,
    const wordList& known,
    const word& context
) const
{
    checkFrothKeywords(dict, known, "froth '" + name() + "'" + context);
}


void Foam::functionObjects::froth::readParameters(const dictionary& dict)
{
    // Physical properties: transportProperties of interFoam where it has
    // them, gravity from constant/g, then the dictionary's physicalProperties.
    // Each value taken from a case file is noted with its file and keyword: a
    // bad one is reported there, with the froth keyword that overrides it.
    ::froth::PhysicalProperties q;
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
    const auto rejectCaseValue = [&](const std::string& what)
    {
        const auto it = fromCase.find(parameterNamed(what));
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
            [&]{ return ::froth::Parameters::preset(presetName); }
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
        defaults_.g = q.g;
    }
    else
    {
        try
        {
            defaults_ = ::froth::Parameters::fromPhysics(q);
        }
        catch (const std::exception& e)
        {
            rejectCaseValue(e.what());
            const std::string parameter(parameterNamed(e.what()));
            FatalIOErrorInFunction(dict)
                << "froth '" << name() << "', keyword 'physicalProperties"
                << (parameter.size() ? ("." + parameter).c_str() : "")
                << "': " << e.what() << nl << exit(FatalIOError);
        }
    }
    // The mesh's alpha = 0.5 surface is flat within a cell, and bubbles are
    // about a cell across: the tangent plane at the centre gives phi on the
    // sphere as well as a search per sample would, for nothing.
    defaults_.sphereSampling = ::froth::SphereSampling::tangentPlane;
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
            sd, {"preconditioner", "tolerance", "maxIterations", "warmStart", "loneBubbles"},
            " solver"
        );
        const Enum<::froth::Preconditioner> names
        ({
            {::froth::Preconditioner::jacobi, "jacobi"},
            {::froth::Preconditioner::blockJacobi, "blockJacobi"},
            {::froth::Preconditioner::incompleteCholesky, "incompleteCholesky"}
        });
        params_.preconditioner =
            names.getOrDefault("preconditioner", sd, params_.preconditioner);
        params_.pcgTolerance =
            sd.getOrDefault<scalar>("tolerance", params_.pcgTolerance);
        params_.pcgMaxIterations =
            sd.getOrDefault<label>("maxIterations", params_.pcgMaxIterations);
        params_.warmStart = sd.getOrDefault<bool>("warmStart", params_.warmStart);
        params_.loneBubbles =
            sd.getOrDefault<bool>("loneBubbles", params_.loneBubbles);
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
            vd, {"method", "gamma", "passes", "solidFactor", "measure"},
            " volumeCorrection"
        );
        const Enum<::froth::VolumeMethod> methods
        ({
            {::froth::VolumeMethod::newton, "newton"},
            {::froth::VolumeMethod::relaxation, "relaxation"}
        });
        params_.volumeMethod =
            methods.getOrDefault("method", vd, params_.volumeMethod);
        params_.volumeCorrection =
            vd.getOrDefault<scalar>("gamma", params_.volumeCorrection);
        params_.volumePasses = vd.getOrDefault<label>("passes", params_.volumePasses);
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
            {"law", "rate", "referenceStep", "coalesce", "wallFactor", "wallDistance"},
            " bursting"
        );
        const Enum<::froth::BurstLaw> laws
        ({
            {::froth::BurstLaw::hazard, "hazard"},
            {::froth::BurstLaw::paper, "paper"}
        });
        params_.burstLaw = laws.getOrDefault("law", bd, params_.burstLaw);
        params_.burstRate = bd.getOrDefault<scalar>("rate", params_.burstRate);
        params_.burstReferenceStep =
            bd.getOrDefault<scalar>("referenceStep", params_.burstReferenceStep);
        params_.coalesce = bd.getOrDefault<bool>("coalesce", params_.coalesce);
        params_.wallBurstFactor =
            bd.getOrDefault<scalar>("wallFactor", params_.wallBurstFactor);
        params_.wallBurstDistance =
            bd.getOrDefault<scalar>("wallDistance", params_.wallBurstDistance);
    }
    if (dict.found("classification"))
    {
        const dictionary& cd = dict.subDict("classification");
        checkKeywords(cd, {"samples", "sphereSampling"}, " classification");
        const Enum<::froth::SphereSampling> sphereSamplings
        ({
            {::froth::SphereSampling::tangentPlane, "tangentPlane"},
            {::froth::SphereSampling::field, "field"}
        });
        params_.sphereSamples = cd.getOrDefault<label>("samples", params_.sphereSamples);
        params_.sphereSampling = sphereSamplings.getOrDefault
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
        // The core names its parameters; say which keyword sets each.
        static const std::pair<const char*, const char*> keywords[] =
        {
            {"rhoLiquid", "physicalProperties.rhoLiquid"},
            {"rhoGas", "physicalProperties.rhoGas"},
            {"wetness", "forces.strongInteraction.wetness"},
            {"dryWetness", "forces.strongInteraction.dryWetness"},
            {"drainageHeight", "forces.strongInteraction.drainageHeight"},
            {"stiffness", "forces.strongInteraction.stiffness"},
            {"weakAttraction", "forces.weakInteraction.alpha"},
            {"dragCoefficient", "forces.drag.Cd"},
            {"liquidAdhesion", "forces.liquidAdhesion.sigma"},
            {"solidAdhesion", "forces.solidAdhesion.sigma"},
            {"solidAttractionRange", "forces.solidAttraction.range"},
            {"solidAttraction", "forces.solidAttraction.beta"},
            {"viscousDamping", "forces.damping.viscous"},
            {"laplacianDamping", "forces.damping.laplacian"},
            {"filmDamping", "forces.damping.film"},
            {"referenceRadius", "physicalProperties.bubbleRadius"},
            {"capillaryLength", "physicalProperties"},
            {"addedMass", "mass.addedMass"},
            {"filmMassFraction", "mass.filmMassFraction"},
            {"maxStep", "maxDeltaT"},
            {"minStep", "minDeltaT"},
            {"maxDisplacement", "maxDisplacement"},
            {"pcgTolerance", "solver.tolerance"},
            {"pcgMaxIterations", "solver.maxIterations"},
            {"volumePasses", "volumeCorrection.passes"},
            {"volumeCorrection", "volumeCorrection.gamma"},
            {"solidVolumeFactor", "volumeCorrection.solidFactor"},
            {"burstReferenceStep", "bursting.referenceStep"},
            {"burstRate", "bursting.rate"},
            {"wallBurstFactor", "bursting.wallFactor"},
            {"wallBurstDistance", "bursting.wallDistance"},
            {"sphereSamples", "classification.samples"},
            {"g", "physicalProperties.g"}
        };
        const std::string what(e.what());
        rejectCaseValue(what);
        std::string keyword;
        for (const auto& k : keywords)
        {
            if (what.find(std::string("parameter ") + k.first) != std::string::npos)
            {
                keyword = k.second;
                break;
            }
        }
        FatalIOErrorInFunction(dict)
            << "froth '" << name() << "'"
            << (keyword.size() ? (", keyword '" + keyword + "'").c_str() : "")
            << ": " << what.c_str() << nl << exit(FatalIOError);
    }
}


void Foam::functionObjects::froth::readInjection(const dictionary& dict)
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


void Foam::functionObjects::froth::inject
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
        WarningInFunction
            << "froth '" << name() << "': maxBubbles " << maxBubbles_
            << " reached; " << born.size() - n << " bubbles not injected"
            << endl;
    }
    if (!n)
    {
        return;
    }
    std::vector<Vec3> x(n), v(n);
    std::vector<::froth::Scalar> r(n);
    for (label i = 0; i < n; ++i)
    {
        x[i] = toVec3(born[i].x);
        v[i] = toVec3(born[i].U);
        r[i] = 0.5*born[i].d;
    }
    guarded(dict_, "injection", [&]{ return foam_->inject(x, v, r); });
}


void Foam::functionObjects::froth::syncReplicas()
{
    // Every processor steps the whole foam from the same state and samples,
    // but not bit for bit: round-off in the sampled fields and the solves
    // differs between them, and a foam is chaotic, so the replicas drift
    // apart until a burst happens on one and not the other (and their
    // gathers mismatch).  So after each advance all take the master's state
    // (about 120 bytes a bubble).  Hints are mesh cells of each processor.
    if (!Pstream::parRun())
    {
        return;
    }
    ::froth::BubbleFoam::State s = foam_->state();
    std::unordered_map<::froth::BubbleId, ::froth::Hint> hintOf;
    for (std::size_t i = 0; i < s.bubbles.size(); ++i)
    {
        hintOf.emplace(s.bubbles.id[i], s.bubbles.hint[i]);
    }
    // 64-bit integers as two exact doubles.
    auto putU = [](List<scalar>& buf, label& k, std::uint64_t v)
    {
        buf[k++] = scalar(v >> 32);
        buf[k++] = scalar(v & 0xffffffffu);
    };
    auto getU = [](const List<scalar>& buf, label& k)
    {
        const std::uint64_t hi = std::uint64_t(buf[k++]);
        return (hi << 32) | std::uint64_t(buf[k++]);
    };
    constexpr label header = 2*8 + 3, perBubble = 2 + 3 + 3 + 3 + 3 + 2;
    List<scalar> buf;
    if (Pstream::master())
    {
        const ::froth::Bubbles& b = s.bubbles;
        buf.setSize(header + perBubble*label(b.size()));
        label k = 0;
        putU(buf, k, b.size());
        putU(buf, k, s.step);
        putU(buf, k, s.nextId);
        putU(buf, k, s.counters.injected);
        putU(buf, k, s.counters.burst);
        putU(buf, k, s.counters.merged);
        putU(buf, k, s.counters.left);
        putU(buf, k, s.counters.killed);
        buf[k++] = s.time;
        buf[k++] = s.nextStep;
        buf[k++] = s.lastStep;
        for (std::size_t i = 0; i < b.size(); ++i)
        {
            putU(buf, k, b.id[i]);
            for (int c = 0; c < 3; ++c) buf[k++] = b.x[i][c];
            for (int c = 0; c < 3; ++c) buf[k++] = b.v[i][c];
            for (int c = 0; c < 3; ++c) buf[k++] = b.dv[i][c];
            buf[k++] = b.r[i];
            buf[k++] = b.V0[i];
            buf[k++] = b.age[i];
            buf[k++] = scalar(b.cls[i]);
            buf[k++] = scalar(b.touchedSolid[i]);
        }
    }
    Pstream::scatter(buf);
    if (!Pstream::master())
    {
        label k = 0;
        const std::size_t n = getU(buf, k);
        s.step = getU(buf, k);
        s.nextId = getU(buf, k);
        s.counters.injected = getU(buf, k);
        s.counters.burst = getU(buf, k);
        s.counters.merged = getU(buf, k);
        s.counters.left = getU(buf, k);
        s.counters.killed = getU(buf, k);
        s.time = buf[k++];
        s.nextStep = buf[k++];
        s.lastStep = buf[k++];
        ::froth::Bubbles& b = s.bubbles;
        b.clear();
        b.reserve(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            const ::froth::BubbleId id = getU(buf, k);
            ::froth::Vec3 x, v, dv;
            for (int c = 0; c < 3; ++c) x[c] = buf[k++];
            for (int c = 0; c < 3; ++c) v[c] = buf[k++];
            for (int c = 0; c < 3; ++c) dv[c] = buf[k++];
            const scalar r = buf[k++];
            const scalar V0 = buf[k++];
            const auto h = hintOf.find(id);
            b.push(id, x, v, r, V0, h == hintOf.end() ? ::froth::Hint(-1) : h->second);
            b.dv.back() = dv;
            b.age.back() = buf[k++];
            b.cls.back() = ::froth::BubbleClass(label(buf[k++]));
            b.touchedSolid.back() = std::uint8_t(label(buf[k++]));
        }
    }
    // The master too, so that every replica starts the next advance from
    // the same state and the same (cleared) caches.
    foam_->restore(s);
}


void Foam::functionObjects::froth::removeLost()
{
    const ::froth::Bubbles& b = foam_->bubbles();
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

    std::vector<::froth::BubbleId> left, killed;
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
        foam_->remove(left, ::froth::Removal::left);
    }
    if (killed.size())
    {
        foam_->remove(killed, ::froth::Removal::killed);
    }
}


void Foam::functionObjects::froth::updateCloud
(
    const pointField& x,
    const labelList& cells,
    const labelList& owner,
    const boolList& lost
)
{
    const ::froth::Bubbles& b = foam_->bubbles();
    const ::froth::Topology& topo = foam_->topology();
    const label n = b.size();

    labelList nContacts(n, 0);
    for (const auto& c : topo.contacts)
    {
        if (c.first < n && c.second < n)
        {
            ++nContacts[c.first];
            ++nContacts[c.second];
        }
    }
    const bool haveVolumes = topo.hasVolumes && label(topo.volumes.size()) == n;

    // This processor's bubbles: those whose cell it holds (lowest processor).
    DynamicList<point> pos;
    DynamicList<label> cel, ids;
    DynamicList<frothParticle::bubbleData> data;
    for (label i = 0; i < n; ++i)
    {
        if (owner[i] != Pstream::myProcNo() || lost[i])
        {
            continue;
        }
        frothParticle::bubbleData d;
        d.d = 2*b.r[i];
        d.U = toVector(b.v[i]);
        d.age = b.age[i];
        d.type = label(b.cls[i]);
        d.V0 = b.V0[i];
        d.volume = haveVolumes ? topo.volumes[i] : 0;
        d.nContacts = nContacts[i];
        d.touchedSolid = b.touchedSolid[i];
        d.dv = toVector(b.dv[i]);
        pos.append(x[i]);
        cel.append(cells[i]);
        ids.append(label(b.id[i]));
        data.append(d);
    }
    cloud_->set(pos, cel, ids, data);
}


void Foam::functionObjects::froth::readRestart()
{
    // The cloud read at construction holds this processor's part.
    DynamicList<label> ids;
    DynamicList<point> pos;
    DynamicList<frothParticle::bubbleData> data;
    for (const frothParticle& p : *cloud_)
    {
        ids.append(p.origId());
        pos.append(p.position());
        data.append(p.data());
    }
    List<labelList> procIds(Pstream::nProcs());
    List<pointField> procPos(Pstream::nProcs());
    List<List<frothParticle::bubbleData>> procData(Pstream::nProcs());
    procIds[Pstream::myProcNo()] = ids;
    procPos[Pstream::myProcNo()] = pos;
    procData[Pstream::myProcNo()] = data;
    Pstream::gatherList(procIds); Pstream::scatterList(procIds);
    Pstream::gatherList(procPos); Pstream::scatterList(procPos);
    Pstream::gatherList(procData); Pstream::scatterList(procData);

    // Every processor: all bubbles in ascending id (the same order on every
    // processor; the core re-sorts them in space at its next interval).
    std::vector<std::tuple<label, point, frothParticle::bubbleData>> all;
    forAll(procIds, proci)
    {
        forAll(procIds[proci], k)
        {
            all.emplace_back(procIds[proci][k], procPos[proci][k], procData[proci][k]);
        }
    }
    std::sort
    (
        all.begin(), all.end(),
        [](const auto& a, const auto& b) { return std::get<0>(a) < std::get<0>(b); }
    );

    ::froth::BubbleFoam::State s;
    s.time = mesh_.time().value();
    for (const auto& t : all)
    {
        const frothParticle::bubbleData& d = std::get<2>(t);
        s.bubbles.push
        (
            ::froth::BubbleId(std::get<0>(t)),
            toVec3(std::get<1>(t)),
            toVec3(d.U),
            0.5*d.d,
            d.V0,
            -1
        );
        s.bubbles.age.back() = d.age;
        s.bubbles.cls.back() = ::froth::BubbleClass(d.type);
        s.bubbles.touchedSolid.back() = d.touchedSolid;
        s.bubbles.dv.back() = toVec3(d.dv);
    }

    const dictionary& props = propertyDict();
    s.counters.injected = props.getOrDefault<label>("injected", label(all.size()));
    s.counters.burst = props.getOrDefault<label>("burst", 0);
    s.counters.merged = props.getOrDefault<label>("merged", 0);
    s.counters.left = props.getOrDefault<label>("left", 0);
    s.counters.killed = props.getOrDefault<label>("killed", 0);
    s.step = props.getOrDefault<label>("step", 0);
    s.nextId = props.getOrDefault<label>
    (
        "nextId",
        all.empty() ? 0 : std::get<0>(all.back()) + 1
    );
    s.nextStep = props.getOrDefault<scalar>("nextStep", 0);
    s.lastStep = props.getOrDefault<scalar>("lastStep", 0);
    injectedTo_ = props.getOrDefault<scalar>("injectedTo", s.time);
    if (props.isDict("injectors"))
    {
        for (bubbleInjector& inj : injectors_)
        {
            const dictionary* d = props.subDict("injectors").findDict(inj.name());
            if (d)
            {
                inj.readState(*d);
            }
        }
    }
    guarded(dict_, "restart", [&]{ foam_->restore(s); return 0; });

    if (all.size())
    {
        Log << type() << " " << name() << ": restarted " << all.size()
            << " bubbles at time " << mesh_.time().timeName() << nl;
    }
}


void Foam::functionObjects::froth::writeFileHeader(Ostream& os)
{
    writeHeader(os, "froth: one row per foam advance");
    writeCommented(os, "Time");
    for
    (
        const char* c :
        {
            "alive", "liquid", "surface", "air",
            "injected", "burst", "merged", "left", "killed",
            "contacts", "hidden", "maxVolErr", "meanVolErr",
            "pcgIter", "pcgMaxIter", "substeps", "retries", "maxSpeed",
            "s_geometry", "s_sampling", "s_classification", "s_forces",
            "s_assembly", "s_solve", "s_walls", "s_volume", "s_topology",
            "s_core", "s_functionObject", "cpuShare", "cpuRatioToFluid"
        }
    )
    {
        writeTabbed(os, c);
    }
    os << endl;
}


void Foam::functionObjects::froth::writeStats
(
    const ::froth::StepStats& s,
    const scalar foSeconds,
    const scalar foCpuSeconds
)
{
    // The share of the run in CPU time of this process: wall-clock shares
    // mean little on a loaded machine.
    cpuSeconds_ += foCpuSeconds;
    const scalar cpuTotal = max(runCpu_.elapsedCpuTime(), SMALL);
    const scalar share = cpuSeconds_/cpuTotal;
    // Against interFoam's own time (everything but froth).
    const scalar ratio = cpuSeconds_/max(cpuTotal - cpuSeconds_, SMALL);

    Log << type() << " " << name() << ": t = " << mesh_.time().timeName()
        << ", bubbles " << s.alive << " (liquid " << s.liquid << ", surface "
        << s.surface << ", air " << s.air << "), injected " << s.total.injected
        << ", burst " << s.total.burst << ", merged " << s.total.merged
        << ", left " << s.total.left << ", killed " << s.total.killed
        << ", contacts " << s.contacts << ", substeps " << s.substeps
        << ", pcg " << s.pcgIterations << ", " << foSeconds << " s ("
        << 100*share << "% of the run's CPU time, " << 100*ratio
        << "% of the fluid's)" << endl;

    if (!Pstream::master() || !writeToFile())
    {
        return;
    }
    OFstream& os = file();
    writeCurrentTime(os);
    os  << tab << s.alive << tab << s.liquid << tab << s.surface << tab << s.air
        << tab << label(s.total.injected) << tab << label(s.total.burst)
        << tab << label(s.total.merged) << tab << label(s.total.left)
        << tab << label(s.total.killed)
        << tab << s.contacts << tab << s.hidden
        << tab << s.maxVolumeError << tab << s.meanVolumeError
        << tab << s.pcgIterations << tab << s.pcgMaxIterations
        << tab << s.substeps << tab << s.retries << tab << s.maxSpeed
        << tab << s.seconds.geometry << tab << s.seconds.sampling
        << tab << s.seconds.classification << tab << s.seconds.forces
        << tab << s.seconds.assembly << tab << s.seconds.solve
        << tab << s.seconds.walls << tab << s.seconds.volume
        << tab << s.seconds.topology << tab << s.seconds.total
        << tab << foSeconds << tab << share << tab << ratio << endl;
}


void Foam::functionObjects::froth::writeVTK() const
{
    if (!Pstream::master())
    {
        return;
    }
    // Every processor holds the whole foam: the master writes it all.
    const ::froth::Bubbles& b = foam_->bubbles();
    const fileName dir
    (
        mesh_.time().globalPath()/functionObject::outputPrefix/name()/"VTK"
    );
    mkDir(dir);
    const word fileStem(cloudName_ + "_" + mesh_.time().timeName());
    std::ofstream os((dir/fileStem + ".vtp").c_str());
    os << std::setprecision(9);
    const std::size_t n = b.size();
    os  << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "<PolyData>\n<Piece NumberOfPoints=\"" << n
        << "\" NumberOfVerts=\"" << n << "\">\n<Points>\n"
        << "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i)
    {
        os << b.x[i].x() << ' ' << b.x[i].y() << ' ' << b.x[i].z() << '\n';
    }
    os  << "</DataArray>\n</Points>\n<PointData Scalars=\"radius\">\n"
        << "<DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i) os << b.r[i] << '\n';
    os  << "</DataArray>\n<DataArray type=\"Int32\" Name=\"type\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i) os << int(b.cls[i]) << '\n';
    os  << "</DataArray>\n<DataArray type=\"Float64\" Name=\"age\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i) os << b.age[i] << '\n';
    os  << "</DataArray>\n<DataArray type=\"Int64\" Name=\"id\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i) os << b.id[i] << '\n';
    os  << "</DataArray>\n<DataArray type=\"Float64\" Name=\"U\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i)
    {
        os << b.v[i].x() << ' ' << b.v[i].y() << ' ' << b.v[i].z() << '\n';
    }
    os  << "</DataArray>\n</PointData>\n<Verts>\n"
        << "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i) os << i << '\n';
    os  << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i) os << i + 1 << '\n';
    os  << "</DataArray>\n</Verts>\n</Piece>\n</PolyData>\n</VTKFile>\n";

    if (writeFilms_ && n > 1)
    {
        writeFilmsVTK(dir/("films_" + mesh_.time().timeName() + ".vtp"));
    }

    // The series file ParaView opens as one time-dependent dataset, made
    // from the files there (so restarts extend it).
    DynamicList<std::pair<scalar, word>> entries;
    for (const fileName& f : readDir(dir, fileName::FILE))
    {
        scalar ft;
        if
        (
            f.hasExt("vtp") && f.startsWith(cloudName_ + "_")
         && readScalar(f.lessExt().substr(cloudName_.size() + 1), ft)
        )
        {
            entries.append({ft, f});
        }
    }
    std::sort(entries.begin(), entries.end());
    std::ofstream ss((dir/cloudName_ + ".vtp.series").c_str());
    ss << std::setprecision(12) << "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n";
    forAll(entries, k)
    {
        ss  << "    { \"name\" : \"" << entries[k].second.c_str()
            << "\", \"time\" : " << entries[k].first << " }"
            << (k + 1 < entries.size() ? "," : "") << "\n";
    }
    ss << "  ]\n}\n";
}


void Foam::functionObjects::froth::writeFilmsVTK(const fileName& file) const
{
    // The films: power faces within the lenses of contacting bubbles.
    const ::froth::Bubbles& b = foam_->bubbles();
    ::froth::PowerDiagram pd;
    pd.build(b.x, b.r);
    pd.computeContacts();
    scalar meanR = 0;
    for (const scalar r : b.r)
    {
        meanR += r;
    }
    meanR /= max(b.size(), std::size_t(1));
    const scalar tol = (filmTolerance_ > 0) ? filmTolerance_ : 0.05*meanR;
    const ::froth::FilmPolygons films = pd.filmPolygons(tol);
    const std::size_t nPoly = films.offsets.empty() ? 0 : films.offsets.size() - 1;
    const std::size_t nPts = films.xyz.size()/3;

    std::ofstream os(file.c_str());
    os << std::setprecision(9);
    os  << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "<PolyData>\n<Piece NumberOfPoints=\"" << nPts
        << "\" NumberOfPolys=\"" << nPoly << "\">\n<Points>\n"
        << "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < nPts; ++k)
    {
        os << films.xyz[3*k] << ' ' << films.xyz[3*k + 1] << ' ' << films.xyz[3*k + 2] << '\n';
    }
    os  << "</DataArray>\n</Points>\n<CellData>\n"
        << "<DataArray type=\"Int64\" Name=\"bubbleA\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < nPoly; ++k) os << b.id[pd.contacts()[k].i] << '\n';
    os  << "</DataArray>\n<DataArray type=\"Int64\" Name=\"bubbleB\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < nPoly; ++k) os << b.id[pd.contacts()[k].j] << '\n';
    os  << "</DataArray>\n</CellData>\n<Polys>\n"
        << "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < nPts; ++k) os << k << '\n';
    os  << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (std::size_t k = 1; k <= nPoly; ++k) os << films.offsets[k] << '\n';
    os  << "</DataArray>\n</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n";
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::froth::froth
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    alphaName_(),
    UName_("U"),
    cloudName_("froth"),
    maxBubbles_(1000000),
    minInterval_(0),
    timeInterpolation_(false),
    surfaceBand_(0),
    writeVTK_(true),
    writeFilms_(false),
    filmTolerance_(0),
    maxInjectedDiameter_(0),
    injectedTo_(runTime.value()),
    runCpu_(),
    cpuSeconds_(0)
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


Foam::functionObjects::froth::~froth()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::froth::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);
    dict_ = dict;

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
            "killZones", "writeVTK", "writeFilms", "filmTolerance"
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

    // Solid patches: named, else every wall patch.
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

    sampler_.reset(new frothSampling::meshSampler(mesh_, solidPatches));
    if (timeInterpolation_)
    {
        previousSampler_.reset(new frothSampling::meshSampler(mesh_, solidPatches));
    }

    foam_.reset(new ::froth::BubbleFoam(params_));
    {
        ::froth::BubbleFoam::State start;
        start.time = mesh_.time().value();
        foam_->restore(start);
    }
    cloud_.reset(new frothCloud(mesh_, cloudName_, params_.rhoGas));
    // Written by write() after the foam has reached the write time, not
    // by the case's write before it.
    cloud_->writeOpt() = IOobject::NO_WRITE;
    readRestart();

    const ::froth::FieldNeeds needs = foam_->needs();
    Log << type() << " " << name() << ": froth core " << ::froth::versionString()
        << ", OpenFOAM API " << frothCompat::openfoamApi << nl
        << "    liquid phase fraction " << alphaName_ << ", velocity " << UName_
        << ", cloud " << cloudName_ << nl
        << "    models:";
    if (params_.stiffness > 0)
    {
        Log << " strongInteraction(k " << params_.stiffness << ", wetness " << params_.wetness;
        if (params_.drainage())
        {
            Log << " to " << params_.dryWetness << " over " << params_.drainageHeight << " m";
        }
        Log << ")";
    }
    if (params_.weakAttraction > 0)
    {
        Log << " weakInteraction(alpha " << params_.weakAttraction
            << ", l_c " << params_.capillaryLength << " m)";
    }
    if (params_.dragCoefficient > 0) Log << " drag(Cd " << params_.dragCoefficient << ")";
    if (params_.buoyancy) Log << " buoyancy";
    if (params_.gravity) Log << " gravity";
    if (params_.liquidAdhesion > 0) Log << " liquidAdhesion(" << params_.liquidAdhesion << ")";
    if (params_.solidAdhesion > 0) Log << " solidAdhesion(" << params_.solidAdhesion << ")";
    if (params_.solidAttraction > 0) Log << " solidAttraction(" << params_.solidAttraction << ")";
    if (params_.viscousDamping > 0 || params_.laplacianDamping > 0 || params_.filmDamping > 0)
    {
        Log << " damping(viscous " << params_.viscousDamping
            << ", laplacian " << params_.laplacianDamping
            << ", film " << params_.filmDamping << ")";
    }
    if (params_.walls) Log << " walls";
    if (params_.burstRate > 0)
    {
        Log << " bursting(rate " << params_.burstRate << (params_.coalesce ? ", coalescing" : "");
        if (params_.wallBurstFactor != 1) Log << ", x" << params_.wallBurstFactor << " at walls";
        Log << ")";
    }
    Log << nl << "    sampled: phi" << (needs.liquidVelocity ? ", U" : "")
        << (needs.sphereSamples ? ", sphere samples" : "")
        << (needs.solid ? ", psi" : "") << nl
        << "    solver: PCG, " << preconditionerName(params_.preconditioner)
        << ", max step " << params_.maxStep << " s" << nl
        << "    volume correction: " << volumeMethodName(params_.volumeMethod)
        << ", gamma " << params_.volumeCorrection << " 1/s, passes "
        << params_.volumePasses << nl
        << "    injectors: " << injectors_.size() << nl << endl;

    return true;
}


bool Foam::functionObjects::froth::execute()
{
    const clockValue start(true);
    const scalar cpuStart = runCpu_.elapsedCpuTime();

    const volScalarField* alpha = lookupField<volScalarField>(alphaName_, "alpha");
    const volVectorField* U = lookupField<volVectorField>(UName_, "U");
    const scalar t = mesh_.time().value();

    // Super-cycling: advance only every minInterval (and at write times).
    const bool due =
        (t - foam_->time() >= minInterval_ - SMALL) || mesh_.time().writeTime();
    if (!due)
    {
        return true;
    }

    if (mesh_.moving() || mesh_.topoChanging())
    {
        sampler_->moveMesh();
        if (previousSampler_.valid())
        {
            previousSampler_->moveMesh();
        }
    }

    inject(t, alpha, U);

    // Where phi must be exact: around the bubbles.
    const ::froth::Bubbles& b = foam_->bubbles();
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

    const ::froth::FieldNeeds needs = foam_->needs();
    sampler_->updateFields(alpha, needs.liquidVelocity ? U : nullptr, bubbles, band);
    if (previousSampler_.valid())
    {
        previousSampler_->updateFields
        (
            &alpha->oldTime(),
            needs.liquidVelocity ? &U->oldTime() : nullptr,
            bubbles,
            band
        );
    }

    frothSampling::meshLiquid liquid(*sampler_, needs.liquidVelocity);
    frothSampling::meshSolid solid(*sampler_, band);
    const ::froth::SolidField* solidPtr = needs.solid ? &solid : nullptr;

    ::froth::StepStats stats;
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
            const ::froth::StepStats s = guarded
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


bool Foam::functionObjects::froth::write()
{
    // The foam is written with the fields, at the case's write times,
    // whatever the function object's writeControl; with -postProcess at
    // every time processed.
    if (!mesh_.time().writeTime() && !functionObject::postProcess)
    {
        return true;
    }

    // 17 digits: a restart from this time continues exactly.
    const unsigned oldPrecision = IOstream::defaultPrecision();
    IOstream::defaultPrecision(17);
    cloud_->write();
    IOstream::defaultPrecision(oldPrecision);

    const ::froth::Counters& c = foam_->counters();
    setProperty("injected", label(c.injected));
    setProperty("burst", label(c.burst));
    setProperty("merged", label(c.merged));
    setProperty("left", label(c.left));
    setProperty("killed", label(c.killed));
    setProperty("step", label(foam_->stepCount()));
    const ::froth::BubbleFoam::State state(foam_->state());
    setProperty("nextId", label(state.nextId));
    setProperty("nextStep", state.nextStep);
    setProperty("lastStep", state.lastStep);
    setProperty("injectedTo", injectedTo_);
    dictionary injState;
    for (const bubbleInjector& inj : injectors_)
    {
        dictionary d;
        inj.writeState(d);
        injState.add(inj.name(), d);
    }
    setProperty("injectors", injState);
    if (functionObject::postProcess)
    {
        // Time writes uniform/functionObjects/functionObjectProperties only
        // when it writes a time, which -postProcess never does: without this
        // a post-pass restarted from a time lost nextStep, step (the burst
        // draws' key), the counters and the injectors' state.
        IOdictionary& props = stateDict();
        props.instance() = mesh_.time().timeName();
        props.regIOobject::write();
    }

    if (writeVTK_)
    {
        writeVTK();
    }
    return true;
}


// ************************************************************************* //
