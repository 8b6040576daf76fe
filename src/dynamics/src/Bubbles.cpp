// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
#include "froth/Bubbles.h"
#include "froth/SpatialOrder.h"

#include <cmath>
#include <sstream>

namespace froth {

const char* toString(BubbleClass c)
{
    switch (c)
    {
    case BubbleClass::liquid: return "liquid";
    case BubbleClass::surface: return "surface";
    case BubbleClass::air: return "air";
    }
    return "?";
}

void Bubbles::reserve(std::size_t n)
{
    id.reserve(n); x.reserve(n); v.reserve(n); r.reserve(n); V0.reserve(n);
    age.reserve(n); cls.reserve(n); touchedSolid.reserve(n); hint.reserve(n); dv.reserve(n);
}

void Bubbles::clear()
{
    id.clear(); x.clear(); v.clear(); r.clear(); V0.clear();
    age.clear(); cls.clear(); touchedSolid.clear(); hint.clear(); dv.clear();
}

void Bubbles::push(BubbleId i, const Vec3& xi, const Vec3& vi, Scalar ri, Scalar V0i, Hint h)
{
    id.push_back(i); x.push_back(xi); v.push_back(vi); r.push_back(ri); V0.push_back(V0i);
    age.push_back(0); cls.push_back(BubbleClass::air); touchedSolid.push_back(0);
    hint.push_back(h); dv.push_back(Vec3::Zero());
}

void Bubbles::append(const Bubbles& from, std::size_t i)
{
    push(from.id[i], from.x[i], from.v[i], from.r[i], from.V0[i], from.hint[i]);
    age.back() = from.age[i];
    cls.back() = from.cls[i];
    touchedSolid.back() = from.touchedSolid[i];
    dv.back() = from.dv[i];
}

namespace {
template <class T>
void compactOne(std::vector<T>& a, const std::vector<std::uint8_t>& keep)
{
    std::size_t k = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (keep[i]) a[k++] = a[i];
    a.resize(k);
}
} // namespace

void Bubbles::compact(const std::vector<std::uint8_t>& keep)
{
    compactOne(id, keep); compactOne(x, keep); compactOne(v, keep); compactOne(r, keep);
    compactOne(V0, keep); compactOne(age, keep); compactOne(cls, keep);
    compactOne(touchedSolid, keep); compactOne(hint, keep); compactOne(dv, keep);
}

void Bubbles::permute(const std::vector<std::int32_t>& order)
{
    if (order.size() != size()) throw InvalidInput("Bubbles::permute: the order must hold every bubble once");
    applyOrder(id, order); applyOrder(x, order); applyOrder(v, order); applyOrder(r, order);
    applyOrder(V0, order); applyOrder(age, order); applyOrder(cls, order);
    applyOrder(touchedSolid, order); applyOrder(hint, order); applyOrder(dv, order);
}

void Bubbles::check(const char* where) const
{
    const std::size_t n = id.size();
    auto fail = [&](const std::string& m) { throw InvalidInput(std::string(where) + ": " + m); };
    if (x.size() != n || v.size() != n || r.size() != n || V0.size() != n || age.size() != n ||
        cls.size() != n || touchedSolid.size() != n || hint.size() != n || dv.size() != n)
        fail("bubble arrays differ in size");
    for (std::size_t i = 0; i < n; ++i)
    {
        std::ostringstream s;
        s << "bubble " << id[i] << ": ";
        if (!x[i].allFinite()) fail(s.str() + "centre is not finite");
        if (!v[i].allFinite()) fail(s.str() + "velocity is not finite");
        if (!(r[i] > 0) || !std::isfinite(r[i])) fail(s.str() + "radius must be positive and finite");
        if (!(V0[i] > 0) || !std::isfinite(V0[i])) fail(s.str() + "V0 must be positive and finite");
        if (!(age[i] >= 0) || !std::isfinite(age[i])) fail(s.str() + "age must be >= 0 and finite");
    }
}

} // namespace froth
