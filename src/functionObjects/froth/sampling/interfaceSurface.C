/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
    froth: the alpha = 0.5 surface in selected cells (marching tetrahedra).
\*---------------------------------------------------------------------------*/

#include "interfaceSurface.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{
using namespace Foam;

struct tetVertex
{
    point p;
    scalar v;
};

inline point cut(const tetVertex& a, const tetVertex& b, const scalar iso)
{
    return a.p + (iso - a.v)/(b.v - a.v)*(b.p - a.p);
}

//- One triangle, oriented away from the point 'above' (a vertex over iso)
inline void append
(
    const point& a,
    const point& b,
    const point& c,
    const point& above,
    DynamicList<point>& points,
    DynamicList<triFace>& triangles,
    DynamicList<vector>& normals
)
{
    vector n = (b - a) ^ (c - a);
    const scalar magN = mag(n);
    if (magN < VSMALL)
    {
        return;     // degenerate: a cut through a vertex
    }
    n /= magN;
    if ((n & (above - a)) > 0)
    {
        n = -n;
    }
    const label start = points.size();
    points.append(a);
    points.append(b);
    points.append(c);
    triangles.append(triFace(start, start + 1, start + 2));
    normals.append(n);
}

void marchTet
(
    const tetVertex t[4],
    const scalar iso,
    DynamicList<point>& points,
    DynamicList<triFace>& triangles,
    DynamicList<vector>& normals
)
{
    label above[4], below[4];
    label nAbove = 0, nBelow = 0;
    for (label k = 0; k < 4; ++k)
    {
        if (t[k].v > iso)
        {
            above[nAbove++] = k;
        }
        else
        {
            below[nBelow++] = k;
        }
    }
    if (nAbove == 0 || nBelow == 0)
    {
        return;
    }
    if (nAbove == 1 || nBelow == 1)
    {
        // One vertex alone on its side: a triangle on its three edges.
        const bool lonelyAbove = (nAbove == 1);
        const tetVertex& l = t[lonelyAbove ? above[0] : below[0]];
        const label* others = lonelyAbove ? below : above;
        const point a = cut(l, t[others[0]], iso);
        const point b = cut(l, t[others[1]], iso);
        const point c = cut(l, t[others[2]], iso);
        const point& up = lonelyAbove ? l.p : t[above[0]].p;
        append(a, b, c, up, points, triangles, normals);
        return;
    }
    // Two and two: a quadrilateral a0-b0, a0-b1, a1-b1, a1-b0.
    const tetVertex& a0 = t[above[0]];
    const tetVertex& a1 = t[above[1]];
    const tetVertex& b0 = t[below[0]];
    const tetVertex& b1 = t[below[1]];
    const point p0 = cut(a0, b0, iso);
    const point p1 = cut(a0, b1, iso);
    const point p2 = cut(a1, b1, iso);
    const point p3 = cut(a1, b0, iso);
    append(p0, p1, p2, a0.p, points, triangles, normals);
    append(p0, p2, p3, a0.p, points, triangles, normals);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * //

bool Foam::frothSampling::cutByIso
(
    const polyMesh& mesh,
    const label celli,
    const scalarField& cellValues,
    const scalarField& pointValues,
    const scalar iso
)
{
    const bool centreAbove = cellValues[celli] > iso;
    for (const label pointi : mesh.cellPoints()[celli])
    {
        if ((pointValues[pointi] > iso) != centreAbove)
        {
            return true;
        }
    }
    return false;
}


void Foam::frothSampling::interfaceSurface
(
    const polyMesh& mesh,
    const scalarField& cellValues,
    const scalarField& pointValues,
    const scalar iso,
    const labelUList& cells,
    DynamicList<point>& points,
    DynamicList<triFace>& triangles,
    DynamicList<vector>& normals
)
{
    const pointField& P = mesh.points();
    const vectorField& C = mesh.cellCentres();
    const vectorField& Cf = mesh.faceCentres();
    const faceList& faces = mesh.faces();

    for (const label celli : cells)
    {
        tetVertex t[4];
        t[0] = {C[celli], cellValues[celli]};
        for (const label facei : mesh.cells()[celli])
        {
            const face& f = faces[facei];
            scalar fv = 0;
            for (const label pointi : f)
            {
                fv += pointValues[pointi];
            }
            t[1] = {Cf[facei], fv/f.size()};
            forAll(f, k)
            {
                const label p0 = f[k];
                const label p1 = f.nextLabel(k);
                t[2] = {P[p0], pointValues[p0]};
                t[3] = {P[p1], pointValues[p1]};
                marchTet(t, iso, points, triangles, normals);
            }
        }
    }
}


// ************************************************************************* //
