/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
    froth: sampling an OpenFOAM case at the bubbles.
\*---------------------------------------------------------------------------*/

#include "meshSampler.H"
#include "volPointInterpolation.H"
#include "emptyPolyPatch.H"
#include "wedgePolyPatch.H"
#include "symmetryPolyPatch.H"
#include "symmetryPlanePolyPatch.H"
#include "wallPolyPatch.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::frothSampling::meshSampler::patchTriangles
(
    const labelHashSet& patches,
    pointField& points,
    List<triFace>& triangles,
    vectorField& normals
) const
{
    DynamicList<point> pts;
    DynamicList<triFace> tris;
    DynamicList<vector> ns;
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    for (const label patchi : patches.sortedToc())
    {
        const polyPatch& pp = pbm[patchi];
        const pointField& lp = pp.localPoints();
        const label offset = pts.size();
        pts.append(lp);
        forAll(pp.localFaces(), facei)
        {
            const face& f = pp.localFaces()[facei];
            // Patch normals point out of the domain: psi is positive inside.
            const vector n = -pp.faceNormals()[facei];
            // Fan triangulation: boundary faces of cells are convex enough.
            for (label k = 1; k + 1 < f.size(); ++k)
            {
                tris.append
                (
                    triFace(f[0] + offset, f[k] + offset, f[k + 1] + offset)
                );
                ns.append(n);
            }
        }
    }
    points.transfer(pts);
    triangles.transfer(tris);
    normals.transfer(ns);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::frothSampling::meshSampler::meshSampler
(
    const fvMesh& mesh,
    const labelHashSet& solidPatches
)
:
    mesh_(mesh),
    solidPatches_(solidPatches),
    containingPatches_(solidPatches),
    search_(),
    liquidSurface_(surfaceDistance::searchType::grid),
    solids_(surfaceDistance::searchType::octree),
    container_(surfaceDistance::searchType::octree),
    alphaPtr_(nullptr),
    band_(0)
{
    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        if
        (
            isA<emptyPolyPatch>(pp) || isA<wedgePolyPatch>(pp)
         || isA<symmetryPolyPatch>(pp) || isA<symmetryPlanePolyPatch>(pp)
         || isA<wallPolyPatch>(pp)
        )
        {
            containingPatches_.insert(pp.index());
        }
    }
    moveMesh();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::frothSampling::meshSampler::moveMesh()
{
    search_.reset(new meshSearch(mesh_));
    localBounds_ = boundBox(mesh_.points(), false);
    localBounds_.inflate(1e-6);

    pointField pts;
    List<triFace> tris;
    vectorField ns;
    patchTriangles(solidPatches_, pts, tris, ns);
    solids_.reset(pts, tris, ns);
    patchTriangles(containingPatches_, pts, tris, ns);
    container_.reset(pts, tris, ns);
}


void Foam::frothSampling::meshSampler::addContainingPatches
(
    const labelHashSet& patches,
    const bool solid
)
{
    containingPatches_ |= patches;
    if (solid)
    {
        solidPatches_ |= patches;
    }
    moveMesh();
}


void Foam::frothSampling::meshSampler::updateFields
(
    const volScalarField* alpha,
    const volVectorField* U,
    const UList<point>& bubbles,
    const scalar band
)
{
    alphaPtr_ = alpha;
    band_ = band;

    UInterp_.clear();
    if (U)
    {
        UInterp_.reset(new interpolationCellPoint<vector>(*U));
    }

    if (!alpha)
    {
        return;
    }

    // The surface only in the cells cut by alpha = 0.5 whose centre lies
    // within the band of a bubble: buckets of the band's size marked around
    // every bubble, two deep so that a cell centre a cell's size beyond the
    // band is still in.
    const scalar bucket = max(band, SMALL);
    HashSet<FixedList<label, 3>, FixedList<label, 3>::Hash<>> near;
    auto key = [bucket](const point& p)
    {
        FixedList<label, 3> k;
        for (direction d = 0; d < 3; ++d)
        {
            k[d] = label(std::floor(p[d]/bucket));
        }
        return k;
    };
    for (const point& x : bubbles)
    {
        if (!localBounds_.overlaps(x, sqr(3*bucket)))
        {
            continue;
        }
        const FixedList<label, 3> k = key(x);
        for (label dk = -2; dk <= 2; ++dk)
        for (label dj = -2; dj <= 2; ++dj)
        for (label di = -2; di <= 2; ++di)
        {
            near.insert(FixedList<label, 3>({k[0] + di, k[1] + dj, k[2] + dk}));
        }
    }

    DynamicList<point> pts;
    DynamicList<triFace> tris;
    DynamicList<vector> ns;
    // The point interpolation communicates: every processor, or none (the
    // bubbles are the same everywhere).
    if (bubbles.size())
    {
        const volPointInterpolation& vpi = volPointInterpolation::New(mesh_);
        const tmp<pointScalarField> tpointAlpha = vpi.interpolate(*alpha);
        const scalarField& pointAlpha = tpointAlpha().primitiveField();
        const scalarField& cellAlpha = alpha->primitiveField();
        const vectorField& C = mesh_.cellCentres();
        DynamicList<label> cells;
        forAll(C, celli)
        {
            if
            (
                near.size()
             && cutByIso(mesh_, celli, cellAlpha, pointAlpha, 0.5)
             && near.found(key(C[celli]))
            )
            {
                cells.append(celli);
            }
        }
        interfaceSurface
        (
            mesh_, cellAlpha, pointAlpha, 0.5, cells, pts, tris, ns
        );
    }
    liquidSurface_.reset(pointField(pts), tris, vectorField(ns));
}


Foam::label Foam::frothSampling::meshSampler::locate
(
    const point& p,
    const label seed
) const
{
    if (seed >= 0 && seed < mesh_.nCells() && mesh_.pointInCell(p, seed))
    {
        return seed;
    }
    // Parallel: most bubbles are on other processors; reject them cheaply.
    if (seed < 0 && !localBounds_.contains(p))
    {
        return -1;
    }
    const label walked =
        search_->findCell(p, (seed < mesh_.nCells() ? seed : -1), true);
    if (walked >= 0 || seed < 0 || seed >= mesh_.nCells() || !localBounds_.contains(p))
    {
        return walked;
    }
    // The walk from the seed goes to the neighbour whose centre is nearest
    // and gives up where none is nearer (graded or skewed cells, a bubble
    // that moved far, a moved mesh): it says "outside" of a point inside.
    return search_->findCell(p, -1, true);
}


void Foam::frothSampling::meshSampler::sampleU
(
    const UList<point>& x,
    const labelUList& cells,
    vectorField& u
) const
{
    u.setSize(x.size());
    forAll(x, i)
    {
        u[i] =
            (UInterp_.valid() && cells[i] >= 0)
          ? UInterp_->interpolate(x[i], cells[i])
          : Zero;
    }
}


void Foam::frothSampling::meshSampler::sampleAlpha
(
    const UList<point>& x,
    const labelUList& cells,
    scalarField& alpha
) const
{
    alpha.setSize(x.size());
    forAll(x, i)
    {
        alpha[i] =
            (alphaPtr_ && cells[i] >= 0) ? (*alphaPtr_)[cells[i]] : 0;
    }
}


void Foam::frothSampling::meshSampler::samplePhi
(
    const UList<point>& x,
    const labelUList& cells,
    const scalarField& fallbackSign,
    scalarField& phi,
    vectorField& gradPhi,
    const scalar maxDistance
) const
{
    phi.setSize(x.size());
    gradPhi.setSize(x.size());
    boolList found;
    const scalar reach = (maxDistance > 0) ? maxDistance : band_;
    liquidSurface_.sample(x, reach, phi, gradPhi, found);
    forAll(x, i)
    {
        if (found[i])
        {
            // surfaceDistance is positive on the gas side: that is phi.
            continue;
        }
        // Beyond the band: only the side matters.
        scalar side = fallbackSign[i];
        if (alphaPtr_ && cells[i] >= 0)
        {
            side = ((*alphaPtr_)[cells[i]] > 0.5) ? -1 : 1;
        }
        phi[i] = side*reach;
        gradPhi[i] = Zero;
    }
}


void Foam::frothSampling::meshSampler::samplePsi
(
    const UList<point>& x,
    const scalar maxDistance,
    scalarField& psi,
    vectorField& gradPsi
) const
{
    solids_.sampleCapped(x, maxDistance, psi, gradPsi);
}


void Foam::frothSampling::meshSampler::sampleContainer
(
    const UList<point>& x,
    const scalar maxDistance,
    scalarField& dist,
    vectorField& gradDist
) const
{
    container_.sampleCapped(x, maxDistance, dist, gradDist);
}


// ************************************************************************* //
