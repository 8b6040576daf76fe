// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// The rows of the force-model table (froth/ForceTable.h).
#include "froth/ForceTable.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "froth/DragLaws.h"

namespace froth {

namespace {

constexpr Scalar inf = std::numeric_limits<Scalar>::infinity();

// A strength: in [0, hi], zero switches the model off.
ForceCoefficient strength(const char* keyword, const char* parameter, Scalar Parameters::*field, const char* meaning,
                          Scalar hi = inf)
{
    return {keyword, parameter, field, 0, hi, false, true, meaning};
}
// Another number of the model, in [lo, hi] ((lo, hi] if positive).
ForceCoefficient number(const char* keyword, const char* parameter, Scalar Parameters::*field, Scalar lo, Scalar hi,
                        bool positive, const char* meaning)
{
    return {keyword, parameter, field, lo, hi, positive, false, meaning};
}

// A choice among names.
ForceChoice choice(const char* keyword, const char* parameter, std::vector<std::string> (*names)(),
                   std::string (*get)(const Parameters&), void (*set)(Parameters&, const std::string&))
{
    return {keyword, parameter, names, get, set};
}

const std::vector<ForceModel> table = {
    {"strongInteraction",
     {strength("stiffness", "stiffness", &Parameters::stiffness, "spring stiffness k [N/m]"),
      number("wetness", "wetness", &Parameters::wetness, 0, 1, false, "wetness lambda (at the liquid surface)"),
      number("dryWetness", "dryWetness", &Parameters::dryWetness, 0, 1, false, "lambda drainageHeight above it"),
      number("drainageHeight", "drainageHeight", &Parameters::drainageHeight, 0, inf, false, "[m]; 0: constant lambda")},
     {}, nullptr, false, false, addStrongInteraction, "springs of the contacts (method.md 4.1)"},
    {"weakInteraction",
     {strength("alpha", "weakAttraction", &Parameters::weakAttraction, "weak attraction alpha [N]")},
     {}, nullptr, true, false, addWeakInteraction, "flotation attraction of surface bubbles (4.2)"},
    {"drag",
     {strength("Cd", "dragCoefficient", &Parameters::dragCoefficient, "C_D of law constant [-]; 0: no drag"),
      number("flow", "inducedFlow", &Parameters::inducedFlow, 0, 1, false,
             "share of the potential flow round a moving bubble that the others' drag sees [-]; 0: none")},
     {choice("law", "dragLaw", dragLawNames, [](const Parameters& p) { return std::string(toString(p.dragLaw)); },
             [](Parameters& p, const std::string& n) { p.dragLaw = dragLawFromName(n); })},
     nullptr, true, false, addDrag, "drag of the liquid on the volume-equivalent sphere (4.3)"},
    {"buoyancy", {}, {}, &Parameters::buoyancy, true, false, addBuoyancy, "on the submerged part (4.4)"},
    {"liquidAdhesion",
     {strength("sigma", "liquidAdhesion", &Parameters::liquidAdhesion, "liquid adhesion sigma_lad [N/m]")},
     {}, nullptr, true, false, addLiquidAdhesion, "surface bubbles to the free surface (4.5)"},
    {"solidAdhesion",
     {strength("sigma", "solidAdhesion", &Parameters::solidAdhesion, "solid adhesion sigma_sad [N/m]")},
     {}, nullptr, false, true, addSolidAdhesion, "bubbles that touched a solid, to it (4.6)"},
    {"solidAttraction",
     {strength("beta", "solidAttraction", &Parameters::solidAttraction, "solid attraction beta [N m]"),
      number("range", "solidAttractionRange", &Parameters::solidAttractionRange, 0, inf, true,
             "distance within which it acts [m]")},
     {}, nullptr, true, true, addSolidAttraction, "surface bubbles near a solid (4.7)"},
    {"gravity", {}, {}, &Parameters::gravity, false, false, addGravity, "gas and film weight (4.8)"},
    {"damping",
     {strength("viscous", "viscousDamping", &Parameters::viscousDamping, "c_vis [kg/s]"),
      strength("laplacian", "laplacianDamping", &Parameters::laplacianDamping, "c_lap [kg/s]"),
      strength("film", "filmDamping", &Parameters::filmDamping, "film friction [kg/(m^2 s)]"),
      number("yield", "filmYield", &Parameters::filmYield, 0, inf, false,
             "yield of a film, over sigma / R times its area [-] (Princen & Kiss)")},
     {}, nullptr, false, false, addDamping, "viscous, graph-Laplacian and film friction (4.8)"},
    // Last: it holds a bubble against the sum of all the others.
    {"pinning",
     {strength("hysteresis", "pinningHysteresis", &Parameters::pinningHysteresis,
               "cos(theta_r) - cos(theta_a) [-]", 2),
      number("factor", "pinningFactor", &Parameters::pinningFactor, 0, inf, true, "k of F_pin [-]"),
      number("creep", "pinningCreep", &Parameters::pinningCreep, 0, inf, true, "creep speed below F_pin [m/s]")},
     {}, nullptr, false, true, addPinning, "contact-line pinning on solids"},
};

} // namespace

bool ForceModel::enabled(const Parameters& p) const
{
    if (flag) return p.*flag;
    for (const auto& c : coefficients)
        if (c.strength && p.*(c.field) > 0) return true;
    return false;
}

bool ForceModel::applies(const Parameters& p, const BubbleSamples& s) const
{
    return enabled(p) && (!needsLiquid || s.hasLiquid) && (!needsSolid || s.hasSolid);
}

void ForceModel::disable(Parameters& p) const
{
    if (flag) p.*flag = false;
    for (const auto& c : coefficients)
        if (c.strength) p.*(c.field) = 0;
}

void ForceModel::check(const Parameters& p) const
{
    for (const auto& c : coefficients)
    {
        const Scalar v = p.*(c.field);
        const bool ok = std::isfinite(v) && (c.positive ? v > c.lo : v >= c.lo) && v <= c.hi;
        if (ok) continue;
        std::ostringstream s;
        s << "parameter " << c.parameter << " = " << v << ": must ";
        if (std::isfinite(c.hi)) s << "lie in " << (c.positive ? "(" : "[") << c.lo << ", " << c.hi << "]";
        else if (c.positive) s << "be positive and finite";
        else s << "be >= " << c.lo << " and finite";
        throw InvalidInput(c.parameter, s.str());
    }
}

const std::vector<ForceModel>& forceModels() { return table; }

const ForceModel* findForceModel(const std::string& name)
{
    for (const auto& m : table)
        if (name == m.name) return &m;
    return nullptr;
}

std::vector<std::string> forceModelNames()
{
    std::vector<std::string> n;
    for (const auto& m : table) n.push_back(m.name);
    return n;
}

void disableAllForces(Parameters& p)
{
    for (const auto& m : table) m.disable(p);
}

} // namespace froth
