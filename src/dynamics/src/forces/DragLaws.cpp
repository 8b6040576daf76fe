// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
#include "froth/DragLaws.h"

#include <algorithm>
#include <cmath>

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
CdRe schillerNaumannFactor(Scalar Re)
{
    const Scalar t = 0.15 * std::pow(Re, 0.687);
    return {1 + t, 0.687 * t / (1 + t)};
}

CdRe cdRe(const Parameters& p, Scalar Re, Scalar Eo)
{
    if (!(Re > 1e-300)) Re = 0;
    // Deformed bubbles (Tomiyama): C_D = 8/3 Eo / (Eo + 4), independent of Re.
    const Scalar ce = 8.0 / 3.0 * Eo / (Eo + 4);
    switch (p.dragLaw)
    {
        case DragLaw::constant: return {p.dragCoefficient * Re, 1};
        case DragLaw::schillerNaumann:
        {
            if (Re > 1000) return {0.44 * Re, 1};
            const CdRe f = schillerNaumannFactor(Re);
            return {24 * f.value, f.slope};
        }
        case DragLaw::meiKlausnerLawrence:
        {
            if (Re == 0) return {16, 0};
            const Scalar rs = std::sqrt(Re), B = 8 / Re + 0.5 * (1 + 3.315 / rs);
            return {16 * (1 + 1 / B), (8 / Re + 0.5 * 3.315 * 0.5 / rs) / (B * B + B)};
        }
        case DragLaw::tomiyamaPure:
        {
            const CdRe f = schillerNaumannFactor(Re);
            CdRe v = 16 * f.value < 48 ? CdRe{16 * f.value, f.slope} : CdRe{48, 0};
            if (ce * Re > v.value) v = {ce * Re, 1};
            return v;
        }
        case DragLaw::tomiyamaContaminated:
        {
            const CdRe f = schillerNaumannFactor(Re);
            CdRe v{24 * f.value, f.slope};
            if (ce * Re > v.value) v = {ce * Re, 1};
            return v;
        }
    }
    return {0, 1};
}

Scalar eotvos(const Parameters& p, Scalar d)
{
    return (p.rhoLiquid - p.rhoGas) * p.g.norm() * d * d / p.surfaceTension;
}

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
    const Scalar d = 2 * r, Re = p.rhoLiquid * s * d / p.muLiquid;
    const CdRe c = cdRe(p, Re, eotvos(p, d));
    return {0.25 * pi * p.muLiquid * r * c.value, c.slope};
}

Scalar dragCoefficientAt(const Parameters& p, Scalar r, Scalar s)
{
    if (p.dragLaw == DragLaw::constant) return p.dragCoefficient;
    const Scalar d = 2 * r, Re = p.rhoLiquid * s * d / p.muLiquid;
    return cdRe(p, Re, eotvos(p, d)).value / Re;
}

} // namespace froth
