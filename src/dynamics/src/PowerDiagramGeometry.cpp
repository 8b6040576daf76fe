// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// The one adapter between the geometry core (froth/PowerDiagram.h) and the
// dynamics' Topology.
#include "froth/Topology.h"
#include "froth/PowerDiagram.h"

#include <algorithm>
#include <cstring>
#include <unordered_map>

namespace froth {

void addHiddenContacts(const Bubbles& b, Topology& t);

namespace {

class PowerDiagramGeometry : public Geometry
{
public:
    void compute(const Bubbles& b, bool withVolumes, bool withFilms, Topology& t) override
    {
        t.clear();
        // The same bubbles in the same order as last time: keep the
        // triangulation (PowerDiagram::update certifies or repairs it).
        const bool same = keep_ && b.size() == ids_.size() && std::equal(ids_.begin(), ids_.end(), b.id.begin());
        if (same)
        {
            t.keptTriangulation = pd_.update(b.x, b.r);
            t.repairs = pd_.lastRepairs();
        }
        else if (keep_ && !ids_.empty() && b.size() > 0)
        {
            // Another set (lone bubbles split off or merged back, bursts,
            // injections): the bubbles that stay keep their vertices.
            std::unordered_map<BubbleId, std::int32_t> at(2 * ids_.size());
            for (std::size_t k = 0; k < ids_.size(); ++k) at.emplace(ids_[k], std::int32_t(k));
            previous_.resize(b.size());
            for (std::size_t i = 0; i < b.size(); ++i)
            {
                const auto it = at.find(b.id[i]);
                previous_[i] = it == at.end() ? -1 : it->second;
            }
            t.keptTriangulation = pd_.update(b.x, b.r, previous_);
            t.repairs = pd_.lastRepairs();
            ids_.assign(b.id.begin(), b.id.end());
        }
        else
        {
            pd_.build(b.x, b.r);
            ids_.assign(b.id.begin(), b.id.end());
        }
        if (withVolumes && withFilms) pd_.computeContactsVolumesAndFilms();
        else if (withVolumes) pd_.computeContactsAndVolumes();
        else pd_.computeContacts();
        static_assert(sizeof(BubblePair) == sizeof(std::pair<std::int32_t, std::int32_t>), "pair layout");
        const auto& c = pd_.contacts();
        t.contacts.resize(c.size());
        for (std::size_t e = 0; e < c.size(); ++e) t.contacts[e] = {c[e].i, c[e].j};
        const auto& w = pd_.weakNeighbours();
        t.weakNeighbours.resize(w.size());
        for (std::size_t e = 0; e < w.size(); ++e) t.weakNeighbours[e] = {w[e].i, w[e].j};
        t.hidden = pd_.hidden();
        if (withVolumes)
        {
            t.volumes = pd_.volumes();
            t.hasVolumes = true;
            if (withFilms)
            {
                t.filmAreas = pd_.filmAreas();
                t.hasFilms = true;
            }
        }
        addHiddenContacts(b, t);
        if (t.hasFilms) t.filmAreas.resize(t.contacts.size(), 0.0); // hidden bubbles' contacts: no film
    }

    void startAdvance() override { pd_.forgetFailures(); }

    // The foam keeps large foams in a spatial order (froth/SpatialOrder.h):
    // the sweeps and the contact list follow it.
    explicit PowerDiagramGeometry(bool keep) : keep_(keep) { pd_.setInputOrder(true); }

private:
    PowerDiagram pd_;
    bool keep_;
    std::vector<BubbleId> ids_; // the bubbles of the last build, in order
    std::vector<std::int32_t> previous_; // scratch: each bubble's index in ids_
};

} // namespace

std::unique_ptr<Geometry> makePowerDiagramGeometry(bool keepTriangulation)
{
    return std::make_unique<PowerDiagramGeometry>(keepTriangulation);
}

} // namespace froth
