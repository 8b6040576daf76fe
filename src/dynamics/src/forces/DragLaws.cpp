// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
#include "froth/DragLaws.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "froth/BallGeometry.h" // pi

namespace froth {

namespace {

// C_D Re as a function of Re, and its log-slope d ln(C_D Re) / d ln Re:
// the drag rate is a = pi/4 mu_l r C_D Re, and Re is proportional to the speed.
struct CdRe
{
    Scalar value, slope;
};

// 1 + 0.15 Re^0.687 (Schiller & Naumann's correction) and its log-slope.
CdRe schillerNaumannFactor(Scalar lnRe)
{
    const Scalar t = 0.15 * std::exp(0.687 * lnRe);
    return {1 + t, 0.687 * t / (1 + t)};
}

// C_D Re of Re = exp(lnRe) (lnRe = -inf: Re = 0), ce = C_D of the deformed bubble.
CdRe cdRe(DragLaw law, Scalar cd, Scalar lnRe, Scalar ce)
{
    const Scalar Re = std::exp(lnRe);
    switch (law)
    {
        case DragLaw::constant: return {cd * Re, 1};
        case DragLaw::schillerNaumann:
        {
            if (Re > 1000) return {0.44 * Re, 1};
            const CdRe f = schillerNaumannFactor(lnRe);
            return {24 * f.value, f.slope};
        }
        case DragLaw::meiKlausnerLawrence:
        {
            if (!(Re > 0)) return {16, 0};
            const Scalar irs = std::exp(-0.5 * lnRe), B = 8 / Re + 0.5 * (1 + 3.315 * irs);
            return {16 * (1 + 1 / B), (8 / Re + 0.5 * 3.315 * 0.5 * irs) / (B * B + B)};
        }
        case DragLaw::tomiyamaPure:
        {
            const CdRe f = schillerNaumannFactor(lnRe);
            CdRe v = 16 * f.value < 48 ? CdRe{16 * f.value, f.slope} : CdRe{48, 0};
            if (ce * Re > v.value) v = {ce * Re, 1};
            return v;
        }
        case DragLaw::tomiyamaContaminated:
        {
            const CdRe f = schillerNaumannFactor(lnRe);
            CdRe v{24 * f.value, f.slope};
            if (ce * Re > v.value) v = {ce * Re, 1};
            return v;
        }
    }
    return {0, 1};
}

// A law at one bubble size: C_D Re and the drag rate a = pi/4 mu_l r C_D Re
// of ln Re = lnRe0 + ln s.
struct LawAt
{
    DragLaw law;
    Scalar cd, prefactor, lnRe0, ce;
    LawAt(const Parameters& p, Scalar r)
        : law(p.dragLaw), cd(p.dragCoefficient), prefactor(0.25 * pi * p.muLiquid * r),
          lnRe0(std::log(p.rhoLiquid * 2 * r / p.muLiquid))
    {
        // Deformed bubbles (Tomiyama): C_D = 8/3 Eo / (Eo + 4), independent of Re.
        const Scalar d = 2 * r, Eo = (p.rhoLiquid - p.rhoGas) * p.g.norm() * d * d / p.surfaceTension;
        ce = 8.0 / 3.0 * Eo / (Eo + 4);
    }
    DragRate rate(Scalar lnSpeed) const
    {
        const CdRe c = cdRe(law, cd, lnRe0 + lnSpeed, ce);
        return {prefactor * c.value, c.slope};
    }
};

} // namespace

std::vector<std::string> dragLawNames()
{
    return {"constant", "schillerNaumann", "meiKlausnerLawrence", "tomiyamaPure", "tomiyamaContaminated"};
}

const char* toString(DragLaw law)
{
    switch (law)
    {
        case DragLaw::constant: return "constant";
        case DragLaw::schillerNaumann: return "schillerNaumann";
        case DragLaw::meiKlausnerLawrence: return "meiKlausnerLawrence";
        case DragLaw::tomiyamaPure: return "tomiyamaPure";
        case DragLaw::tomiyamaContaminated: return "tomiyamaContaminated";
    }
    return "?";
}

DragLaw dragLawFromName(const std::string& name)
{
    for (const DragLaw law : {DragLaw::constant, DragLaw::schillerNaumann, DragLaw::meiKlausnerLawrence,
                              DragLaw::tomiyamaPure, DragLaw::tomiyamaContaminated})
        if (name == toString(law)) return law;
    std::string names;
    for (const auto& n : dragLawNames()) names += " " + n;
    throw InvalidInput("dragLaw", "drag law '" + name + "': unknown (known:" + names + ")");
}

DragRate dragRate(const Parameters& p, Scalar r, Scalar s)
{
    if (p.dragLaw == DragLaw::constant) return {p.dragFactor() * r * r * s, 1};
    return LawAt(p, r).rate(std::log(s));
}

Scalar dragCoefficientAt(const Parameters& p, Scalar r, Scalar s)
{
    if (p.dragLaw == DragLaw::constant) return p.dragCoefficient;
    const LawAt at(p, r);
    return cdRe(at.law, at.cd, at.lnRe0 + std::log(s), at.ce).value / std::exp(at.lnRe0 + std::log(s));
}

Scalar lawTerminalVelocity(const Parameters& p, Scalar r, Scalar lift, Scalar b)
{
    // (a(v) + b) v = lift, increasing in v: Newton on u = ln v, with
    // ln((a + b) v) = ln(a + b) + u (the drag is close to a power of v, so
    // two or three steps from a start within a factor of two), kept in a
    // bracket that bisection (in u) narrows when Newton leaves it.
    const LawAt at(p, r);
    const Scalar lnLift = std::log(lift), inf = std::numeric_limits<Scalar>::infinity();
    // Start: the slower of the creeping-flow and the C_D = 0.44 estimates,
    // combined as 1/v = 1/v_slow + 1/v_fast.
    const Scalar creep = lift / (at.rate(-inf).rate + b), inertial = std::sqrt(lift / (0.22 * pi * p.rhoLiquid * r * r));
    Scalar u = std::log(1 / (1 / creep + 1 / inertial));
    Scalar lo = -inf, hi = inf;
    for (int it = 0; it < 100; ++it)
    {
        const DragRate d = at.rate(u);
        const Scalar total = d.rate + b;
        const Scalar res = std::log(total) + u - lnLift, step = res / (1 + d.rate * d.slope / total);
        if (!(std::abs(step) > 1e-14)) break; // also res = 0 (and NaN)
        (res < 0 ? lo : hi) = u;
        Scalar next = u - step;
        if (!(next > lo && next < hi))
            next = std::isfinite(lo) && std::isfinite(hi) ? 0.5 * (lo + hi) : u + (res < 0 ? 1 : -1);
        if (hi - lo < 1e-14) break;
        u = next;
    }
    return std::exp(u);
}

} // namespace froth
