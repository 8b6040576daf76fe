// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// The table of force models (froth/ForceTable.h): every model reachable by
// name, switched off and on through its row, its coefficients checked by
// validate() with the parameter named, and the dispatcher calling exactly
// the enabled ones.
#include <gtest/gtest.h>

#include <set>

#include "froth/ForceTable.h"

using namespace froth;

TEST(ForceTable, NamesAndParametersAreUnique)
{
    std::set<std::string> names, parameters;
    for (const ForceModel& m : forceModels())
    {
        EXPECT_TRUE(names.insert(m.name).second) << m.name;
        EXPECT_EQ(findForceModel(m.name), &m);
        EXPECT_TRUE(m.add != nullptr) << m.name;
        // A model is switched by a flag or by at least one strength.
        bool strength = false;
        for (const auto& c : m.coefficients)
        {
            EXPECT_TRUE(parameters.insert(c.parameter).second) << c.parameter;
            strength |= c.strength;
        }
        for (const auto& c : m.choices) EXPECT_TRUE(parameters.insert(c.parameter).second) << c.parameter;
        EXPECT_NE(strength, m.flag != nullptr) << m.name;
    }
    EXPECT_EQ(findForceModel("dragg"), nullptr);
    EXPECT_EQ(forceModelNames().size(), forceModels().size());
    // Pinning holds a bubble against all the others: it is evaluated last.
    EXPECT_STREQ(forceModels().back().name, "pinning");
}

TEST(ForceTable, DisableAllSwitchesEveryModelOff)
{
    Parameters p = Parameters::preset("coke");
    bool any = false;
    for (const ForceModel& m : forceModels()) any |= m.enabled(p);
    EXPECT_TRUE(any);
    disableAllForces(p);
    for (const ForceModel& m : forceModels()) EXPECT_FALSE(m.enabled(p)) << m.name;
    EXPECT_NO_THROW(p.validate()); // the other coefficients kept their values
    // No force at all on a bubble in a liquid and at a wall.
    Bubbles b;
    b.push(0, Vec3::Zero(), Vec3(0.1, 0, 0), 1e-3, 4.19e-9, -1);
    b.touchedSolid[0] = 1;
    BubbleSamples s;
    s.hasLiquid = s.hasVelocity = s.hasSolid = true;
    s.phi = {-0.5e-3}; s.gradPhi = {Vec3::UnitZ()}; s.u = {Vec3(0.2, 0, 0)};
    s.psi = {0.5e-3}; s.gradPsi = {Vec3::UnitX()}; s.wall = s.psi; s.gradWall = s.gradPsi;
    s.submerged = {0.8}; s.surfaceWeight = {0.5};
    const Topology t;
    ForceAccumulator out;
    computeForces({b, t, s, p, b.V0}, out);
    EXPECT_EQ(out.f[0], Vec3::Zero());
    EXPECT_EQ(out.dfdv[0], Mat3::Zero());
}

TEST(ForceTable, EachModelIsCalledWhenEnabledAndItsFieldsAreThere)
{
    Parameters p = Parameters::preset("soap");
    p.pinningHysteresis = 0.05;
    BubbleSamples none; // no liquid, no solid
    BubbleSamples both;
    both.hasLiquid = both.hasSolid = true;
    for (const ForceModel& m : forceModels())
    {
        ASSERT_TRUE(m.enabled(p)) << m.name;
        EXPECT_TRUE(m.applies(p, both)) << m.name;
        EXPECT_EQ(m.applies(p, none), !m.needsLiquid && !m.needsSolid) << m.name;
        Parameters q = p;
        m.disable(q);
        EXPECT_FALSE(m.enabled(q)) << m.name;
        for (const ForceModel& o : forceModels())
            if (&o != &m) EXPECT_EQ(o.enabled(q), o.enabled(p)) << m.name << " switched " << o.name;
    }
}

TEST(ForceTable, ValidateNamesTheCoefficient)
{
    for (const ForceModel& m : forceModels())
        for (const auto& c : m.coefficients)
        {
            Parameters p;
            p.*(c.field) = -1;
            try
            {
                p.validate();
                ADD_FAILURE() << c.parameter << " = -1 accepted";
            }
            catch (const InvalidInput& e)
            {
                EXPECT_EQ(e.parameter(), c.parameter);
                EXPECT_NE(std::string(e.what()).find(c.parameter), std::string::npos);
            }
            if (std::isfinite(c.hi))
            {
                p = Parameters();
                p.*(c.field) = c.hi * 1.5 + 1;
                EXPECT_THROW(p.validate(), InvalidInput) << c.parameter;
            }
        }
    Parameters p;
    p.pinningHysteresis = 2.5; // cos theta_r - cos theta_a <= 2
    EXPECT_THROW(p.validate(), InvalidInput);
    p = Parameters();
    p.dragLaw = DragLaw::schillerNaumann;
    p.muLiquid = 0; // a Reynolds number needs a viscosity
    try { p.validate(); ADD_FAILURE(); }
    catch (const InvalidInput& e) { EXPECT_EQ(e.parameter(), "muLiquid"); }
}

TEST(ForceTable, ChoicesReadAndWriteTheirParameter)
{
    const ForceModel* drag = findForceModel("drag");
    ASSERT_TRUE(drag);
    ASSERT_EQ(drag->choices.size(), 1u);
    const ForceChoice& law = drag->choices[0];
    EXPECT_STREQ(law.keyword, "law");
    Parameters p;
    for (const auto& n : law.names())
    {
        law.set(p, n);
        EXPECT_EQ(law.get(p), n);
    }
    try { law.set(p, "stokes"); ADD_FAILURE(); }
    catch (const InvalidInput& e) { EXPECT_EQ(e.parameter(), "dragLaw"); }
}
