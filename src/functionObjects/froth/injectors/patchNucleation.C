/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
    froth: bubbles nucleating at fixed sites on wall patches.
\*---------------------------------------------------------------------------*/

#include "patchNucleation.H"
#include "addToRunTimeSelectionTable.H"
#include "wordRes.H"
#include "SortableList.H"
#include "triPointRef.H"

namespace Foam
{
namespace bubbleInjectors
{
    defineTypeNameAndDebug(patchNucleation, 0);
    addToRunTimeSelectionTable(bubbleInjector, patchNucleation, dictionary);
}
}


void Foam::bubbleInjectors::patchNucleation::placeSites
(
    const labelList& patchIDs
)
{
    // Local triangles (fan of each face), then gathered.
    DynamicList<point> a, b, c;
    for (const label patchi : patchIDs)
    {
        const polyPatch& pp = mesh_.boundaryMesh()[patchi];
        const pointField& pts = pp.points();
        for (const face& f : pp)
        {
            for (label k = 1; k + 1 < f.size(); ++k)
            {
                a.append(pts[f[0]]);
                b.append(pts[f[k]]);
                c.append(pts[f[k + 1]]);
            }
        }
    }
    List<pointField> A(Pstream::nProcs()), B(Pstream::nProcs()), C(Pstream::nProcs());
    A[Pstream::myProcNo()] = a;
    B[Pstream::myProcNo()] = b;
    C[Pstream::myProcNo()] = c;
    Pstream::gatherList(A); Pstream::scatterList(A);
    Pstream::gatherList(B); Pstream::scatterList(B);
    Pstream::gatherList(C); Pstream::scatterList(C);
    pointField allA, allB, allC;
    forAll(A, proci)
    {
        allA.append(A[proci]);
        allB.append(B[proci]);
        allC.append(C[proci]);
    }

    // A decomposition-independent order: by triangle centre, lexicographic.
    const label nTri = allA.size();
    labelList order(identity(nTri));
    pointField centres((allA + allB + allC)/3.0);
    std::sort
    (
        order.begin(), order.end(),
        [&](label i, label j)
        {
            const point& p = centres[i];
            const point& q = centres[j];
            if (p.x() != q.x()) return p.x() < q.x();
            if (p.y() != q.y()) return p.y() < q.y();
            return p.z() < q.z();
        }
    );

    scalarField cumArea(nTri + 1, 0);
    forAll(order, k)
    {
        const label i = order[k];
        cumArea[k + 1] =
            cumArea[k] + triPointRef(allA[i], allB[i], allC[i]).mag();
    }
    const scalar area = cumArea[nTri];
    const label nSites = label(std::round(siteDensity_*area));
    if (nTri == 0 || area <= 0)
    {
        badEntry("patches", "the patches have no area");
    }

    sites_.setSize(nSites);
    normals_.setSize(nSites);
    for (label s = 0; s < nSites; ++s)
    {
        reseed(-1 - s);
        const scalar u = rnd_.sample01<scalar>()*area;
        const label k = min
        (
            label(std::upper_bound(cumArea.begin(), cumArea.end(), u)
          - cumArea.begin()) - 1,
            nTri - 1
        );
        const label i = order[max(k, 0)];
        // Uniform point in the triangle.
        scalar r1 = rnd_.sample01<scalar>();
        scalar r2 = rnd_.sample01<scalar>();
        if (r1 + r2 > 1)
        {
            r1 = 1 - r1;
            r2 = 1 - r2;
        }
        sites_[s] = allA[i] + r1*(allB[i] - allA[i]) + r2*(allC[i] - allA[i]);
        // Boundary faces point out of the domain; bubbles go in.
        normals_[s] = -triPointRef(allA[i], allB[i], allC[i]).unitNormal();
    }
    wet_.setSize(nSites, true);
}


void Foam::bubbleInjectors::patchNucleation::updateWet
(
    const volScalarField& alpha
)
{
    // A site is wet if the cell just inside it holds liquid.
    if (siteCells_.size() != sites_.size() || mesh_.changing())
    {
        siteCells_.setSize(sites_.size());
        forAll(sites_, s)
        {
            const point p =
                sites_[s] + 1e-6*mesh_.bounds().mag()*normals_[s];
            siteCells_[s] = mesh_.findCell(p);
        }
    }
    wet_ = false;
    forAll(sites_, s)
    {
        const label celli = siteCells_[s];
        if (celli >= 0 && alpha[celli] > 0.5)
        {
            wet_[s] = true;
        }
    }
    Pstream::listCombineGather(wet_, orEqOp<bool>());
    Pstream::listCombineScatter(wet_);
}


Foam::bubbleInjectors::patchNucleation::patchNucleation
(
    const word& name,
    const fvMesh& mesh,
    const dictionary& dict,
    const label seed
)
:
    bubbleInjector(name, mesh, dict, seed),
    siteDensity_(dict.get<scalar>("siteDensity")),
    ratePerSite_(dict.get<scalar>("ratePerSite")),
    onlyInLiquid_(dict.getOrDefault<bool>("onlyInLiquid", true))
{
    if (siteDensity_ <= 0)
    {
        badEntry("siteDensity", "must be > 0 sites per square metre, not "
          + Foam::name(siteDensity_));
    }
    if (ratePerSite_ < 0)
    {
        badEntry("ratePerSite", "must be >= 0 bubbles per second, not "
          + Foam::name(ratePerSite_));
    }
    const wordRes patchNames(dict.get<wordRes>("patches"));
    const labelList patchIDs
    (
        mesh.boundaryMesh().patchSet(patchNames, false, true).sortedToc()
    );
    if (patchIDs.empty())
    {
        badEntry
        (
            "patches",
            "matches no patch of the mesh (see the boundary file)"
        );
    }
    placeSites(patchIDs);
}


void Foam::bubbleInjectors::patchNucleation::inject
(
    const scalar t0In,
    const scalar t1In,
    const volScalarField* alpha,
    const volVectorField*,
    DynamicList<newBubble>& bubbles
)
{
    scalar t0 = t0In, t1 = t1In;
    if (!activeInterval(t0, t1))
    {
        return;
    }
    if (onlyInLiquid_ && alpha)
    {
        updateWet(*alpha);
    }
    // Sites emit in phase-shifted trains so that they do not all fire at once.
    forAll(sites_, s)
    {
        if (!wet_[s])
        {
            continue;
        }
        reseed(-1 - s);
        const scalar phase = rnd_.sample01<scalar>();
        const label n0 = label(std::floor(ratePerSite_*(t0 - start_) + phase));
        const label n1 = label(std::floor(ratePerSite_*(t1 - start_) + phase));
        for (label n = n0; n < n1; ++n)
        {
            reseed(s, n + 1);
            newBubble b;
            b.d = sampleDiameter();
            // Sitting on the glass it grew on, its ball half a radius into
            // it (psi = r/2: the contact patch of a bubble grown on a wetted
            // wall): the foam counts it as having touched a solid, and solid
            // adhesion, where configured, holds it there (its hold is
            // largest near psi = r/2; doc/parameters.md). The centre stays
            // inside the fluid.
            b.x = sites_[s] + (0.25*b.d)*normals_[s];
            b.U = Zero;
            bubbles.append(b);
        }
    }
}


// ************************************************************************* //
