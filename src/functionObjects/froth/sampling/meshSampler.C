/*---------------------------------------------------------------------------*\
    froth: sampling an OpenFOAM case at the bubbles.
\*---------------------------------------------------------------------------*/

#include "meshSampler.H"
#include "isoSurfaceTopo.H"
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


void Foam::frothSampling::meshSampler::updateFields
(
    const volScalarField* alpha,
    const volVectorField* U,
    const boundBox& bubbles,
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

    // The iso-surface only where bubbles are (plus the band).
    boundBox bounds(bubbles);
    if (bounds.valid())
    {
        bounds.inflate(0);   // no relative growth; widen by the band below
        bounds.min() -= vector::uniform(band);
        bounds.max() += vector::uniform(band);
    }

    pointField pts;
    List<triFace> tris;
    vectorField ns;
    if (bounds.valid())
    {
        const volPointInterpolation& vpi = volPointInterpolation::New(mesh_);
        const tmp<pointScalarField> tpointAlpha = vpi.interpolate(*alpha);
        isoSurfaceTopo iso
        (
            mesh_,
            alpha->primitiveField(),
            tpointAlpha().primitiveField(),
            0.5,
            isoSurfaceTopo::filterType::DIAGCELL,
            bounds
        );
        // Triangles; faceMap: the original face (and so cell) of each.
        const labelList originalCells(iso.meshCells());
        labelList faceMap;
        iso.triangulate(faceMap);

        // Orient each triangle toward the gas: the centre of the cell it
        // cuts lies on the liquid side if that cell is mostly liquid (no
        // gradient over the whole mesh needed).
        const vectorField& C = mesh_.C();
        pts = iso.points();
        tris.setSize(iso.size());
        ns.setSize(iso.size());
        forAll(iso, facei)
        {
            const face& f = iso[facei];
            tris[facei] = triFace(f[0], f[1], f[2]);
            vector n = f.unitNormal(pts);
            const label orig = faceMap.empty() ? facei : faceMap[facei];
            const label celli =
                (orig >= 0 && orig < originalCells.size())
              ? originalCells[orig] : -1;
            if (celli >= 0)
            {
                const scalar toCentre = n & (C[celli] - f.centre(pts));
                const scalar a = (*alpha)[celli] - 0.5;
                // Liquid centre (a > 0) must be behind the normal.
                if ((a > 0 && toCentre > 0) || (a < 0 && toCentre < 0))
                {
                    n = -n;
                }
            }
            ns[facei] = n;
        }
    }
    liquidSurface_.reset(pts, tris, ns);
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
    return search_->findCell(p, (seed < mesh_.nCells() ? seed : -1), true);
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
