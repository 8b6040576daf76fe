/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
    froth: the foam's state, in one form for the restart, the parallel
    broadcast and the cloud.

    A bubble is its cloud particle: origId, position and bubbleData (written
    and read by cloud/frothParticle.C). The rest of the state is a list of
    named scalars (foamScalars), written to the function object's properties
    for a restart and sent with the bubbles in the broadcast. A field added
    to the state is added in toParticle/pushParticle or in foamScalars, and
    the restart, the broadcast and the cloud all carry it.
\*---------------------------------------------------------------------------*/

#include "froth.H"
#include "frothCoreAdaptor.H"
#include "frothCloud.H"
#include "bubbleInjector.H"
#include "IOdictionary.H"
#include "Pstream.H"

#include "froth/BubbleFoam.h"

#include <algorithm>
#include <type_traits>
#include <unordered_map>

using namespace Foam::frothCore;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace Foam
{
namespace
{
    typedef froth::BubbleFoam::State foamState;

    // The state besides the bubbles, each scalar with its name: the
    // properties' keyword at a restart, and its place in the broadcast.
    template<class State, class Op>
    void foamScalars(State& s, Op&& op)
    {
        op("injected", s.counters.injected);
        op("burst", s.counters.burst);
        op("merged", s.counters.merged);
        op("left", s.counters.left);
        op("killed", s.counters.killed);
        op("step", s.step);
        op("nextId", s.nextId);
        op("time", s.time);
        op("nextStep", s.nextStep);
        op("lastStep", s.lastStep);
    }

    // Bubble i as a cloud particle's data; the cloud adds the derived
    // volume and nContacts.
    frothParticle::bubbleData toParticle(const froth::Bubbles& b, const label i)
    {
        frothParticle::bubbleData d;
        d.d = 2*b.r[i];
        d.U = toVector(b.v[i]);
        d.age = b.age[i];
        d.type = label(b.cls[i]);
        d.V0 = b.V0[i];
        d.touchedSolid = b.touchedSolid[i];
        d.dv = toVector(b.dv[i]);
        return d;
    }

    // Appends the bubble of a particle (r = d/2 is exact).
    void pushParticle
    (
        froth::Bubbles& b,
        const label id,
        const point& x,
        const frothParticle::bubbleData& d,
        const froth::Hint hint
    )
    {
        b.push(froth::BubbleId(id), toVec3(x), toVec3(d.U), 0.5*d.d, d.V0, hint);
        b.age.back() = d.age;
        b.cls.back() = froth::BubbleClass(d.type);
        b.touchedSolid.back() = std::uint8_t(d.touchedSolid);
        b.dv.back() = toVec3(d.dv);
    }

    // The whole state as a message for Pstream::scatter: the scalars as
    // doubles (counters exact below 2^53), then the bubbles as particles,
    // in binary (bit for bit).  The receiver's hints are kept by id.
    struct stateMessage
    {
        foamState& s;
    };

    Ostream& operator<<(Ostream& os, const stateMessage& m)
    {
        foamScalars(m.s, [&](const char*, const auto& v) { os << scalar(v); });
        const froth::Bubbles& b = m.s.bubbles;
        const label n = b.size();
        labelList ids(n);
        pointField x(n);
        List<frothParticle::bubbleData> data(n);
        for (label i = 0; i < n; ++i)
        {
            ids[i] = label(b.id[i]);
            x[i] = toVector(b.x[i]);
            data[i] = toParticle(b, i);
        }
        os << ids << x << data;
        // The walls each bubble rests against (count, three normals), when
        // the foam remembers them: a bubble in a corner keeps its
        // constraints.  The broadcast only: a restart starts without them.
        const std::vector<froth::WallNormals>& wn = m.s.wallNormals;
        List<scalar> walls(wn.size() == b.size() ? 10*n : 0);
        for (label i = 0; i < walls.size()/10; ++i)
        {
            walls[10*i] = wn[i].count;
            for (label k = 0; k < 9; ++k)
            {
                walls[10*i + 1 + k] = wn[i].n[k/3][k%3];
            }
        }
        os << walls;
        // The radii at which the last volume pass measured the foam, when
        // its geometry was carried: every replica measures it again, and
        // steps as the serial foam does.
        os << List<scalar>(m.s.measuredRadii.begin(), m.s.measuredRadii.end());
        return os;
    }

    Istream& operator>>(Istream& is, stateMessage& m)
    {
        foamScalars
        (
            m.s,
            [&](const char*, auto& v)
            {
                scalar value;
                is >> value;
                v = std::decay_t<decltype(v)>(value);
            }
        );
        labelList ids;
        pointField x;
        List<frothParticle::bubbleData> data;
        List<scalar> walls, measured;
        is >> ids >> x >> data >> walls >> measured;
        m.s.measuredRadii.assign(measured.begin(), measured.end());
        m.s.wallNormals.assign(walls.size()/10, froth::WallNormals());
        for (froth::WallNormals& w : m.s.wallNormals)
        {
            const label i = label(&w - m.s.wallNormals.data());
            w.count = label(walls[10*i]);
            for (label k = 0; k < 9; ++k)
            {
                w.n[k/3][k%3] = walls[10*i + 1 + k];
            }
        }

        froth::Bubbles& b = m.s.bubbles;
        std::unordered_map<froth::BubbleId, froth::Hint> hintOf;
        for (std::size_t i = 0; i < b.size(); ++i)
        {
            hintOf.emplace(b.id[i], b.hint[i]);
        }
        b.clear();
        b.reserve(ids.size());
        forAll(ids, i)
        {
            const auto h = hintOf.find(froth::BubbleId(ids[i]));
            pushParticle
            (
                b, ids[i], x[i], data[i],
                h == hintOf.end() ? froth::Hint(-1) : h->second
            );
        }
        return is;
    }
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::frothFunctionObject::syncReplicas()
{
    // Every processor steps the whole foam from the same state and samples,
    // but not bit for bit: round-off in the sampled fields and the solves
    // differs between them, and a foam is chaotic, so the replicas drift
    // apart until a burst happens on one and not the other (and their
    // gathers mismatch).  So after each advance all take the master's state.
    // Hints are mesh cells of each processor.
    if (!Pstream::parRun())
    {
        return;
    }
    foamState s = foam_->state();
    stateMessage m{s};
    Pstream::scatter(m);
    // The master too, so that every replica starts the next advance from
    // the same state and the same (cleared) caches.
    foam_->restore(s);
}


void Foam::functionObjects::frothFunctionObject::updateCloud
(
    const pointField& x,
    const labelList& cells,
    const labelList& owner,
    const boolList& lost
)
{
    const froth::Bubbles& b = foam_->bubbles();
    const froth::Topology& topo = foam_->topology();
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
        frothParticle::bubbleData d = toParticle(b, i);
        d.volume = haveVolumes ? topo.volumes[i] : 0;
        d.nContacts = nContacts[i];
        pos.append(x[i]);
        cel.append(cells[i]);
        ids.append(label(b.id[i]));
        data.append(d);
    }
    cloud_->set(pos, cel, ids, data);
}


void Foam::functionObjects::frothFunctionObject::readRestart()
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

    foamState s;
    for (const auto& t : all)
    {
        pushParticle(s.bubbles, std::get<0>(t), std::get<1>(t), std::get<2>(t), -1);
    }

    // Written by writeState; a cloud without them (written by another
    // program) starts its counters from its bubbles.
    s.counters.injected = all.size();
    s.nextId = all.empty() ? 0 : std::get<0>(all.back()) + 1;
    const dictionary& props = propertyDict();
    if
    (
        props.getOrDefault<string>("cloudTime", string()) == mesh_.time().timeName()
     && props.found("cloudBubbles")
     && props.get<label>("cloudBubbles") != label(all.size())
    )
    {
        FatalIOErrorInFunction(dict_)
            << "froth '" << name() << "': the cloud of time "
            << mesh_.time().timeName() << " holds " << all.size()
            << " bubbles, but " << props.get<label>("cloudBubbles")
            << " were written (uniform/functionObjects/functionObjectProperties,"
            << " froth.cloudBubbles): the cloud is incomplete. Restart from"
            << " an earlier time." << nl << exit(FatalIOError);
    }
    foamScalars
    (
        s,
        [&](const char* key, auto& v)
        {
            typedef std::decay_t<decltype(v)> T;
            if constexpr (std::is_integral<T>::value)
            {
                v = T(props.getOrDefault<label>(key, label(v)));
            }
            else
            {
                v = T(props.getOrDefault<scalar>(key, scalar(v)));
            }
        }
    );
    // The foam goes on from the fluid's time, read from the time's name.
    s.time = mesh_.time().value();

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


void Foam::functionObjects::frothFunctionObject::writeState()
{
    foamState s = foam_->state();
    foamScalars
    (
        s,
        [&](const char* key, const auto& v)
        {
            typedef std::decay_t<decltype(v)> T;
            if constexpr (std::is_integral<T>::value)
            {
                setProperty(key, label(v));
            }
            else
            {
                setProperty(key, scalar(v));
            }
        }
    );
    setProperty("injectedTo", injectedTo_);
    dictionary injState;
    for (const bubbleInjector& inj : injectors_)
    {
        dictionary d;
        inj.writeState(d);
        injState.add(inj.name(), d);
    }
    setProperty("injectors", injState);
    // Last: a state cut short by a kill lacks the record.
    recordCloudWrite();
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
}


// ************************************************************************* //
