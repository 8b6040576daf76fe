/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
    froth: bubbles entrained where the VOF interface is broken or strained.
\*---------------------------------------------------------------------------*/

#include "entrainment.H"
#include "addToRunTimeSelectionTable.H"
#include "fvcGrad.H"
#include "coupledFvPatch.H"

namespace Foam
{
namespace bubbleInjectors
{
    defineTypeNameAndDebug(entrainment, 0);
    addToRunTimeSelectionTable(bubbleInjector, entrainment, dictionary);
}
}


Foam::Tuple2<Foam::scalar, Foam::scalar>
Foam::bubbleInjectors::entrainment::readRange(const word& keyword) const
{
    const Tuple2<scalar, scalar> r(dict_.get<Tuple2<scalar, scalar>>(keyword));
    if (!(r.first() < r.second()))
    {
        badEntry
        (
            keyword,
            "expected (min max) with min < max, got ("
          + Foam::name(r.first()) + " " + Foam::name(r.second()) + ")"
        );
    }
    return r;
}


Foam::scalar Foam::bubbleInjectors::entrainment::clampPotential
(
    const scalar I,
    const Tuple2<scalar, scalar>& r
)
{
    return (min(I, r.second()) - min(I, r.first()))/(r.second() - r.first());
}


Foam::bubbleInjectors::entrainment::entrainment
(
    const word& name,
    const fvMesh& mesh,
    const dictionary& dict,
    const label seed
)
:
    bubbleInjector(name, mesh, dict, seed),
    trappedAir_(readRange("trappedAir")),
    waveCrest_(readRange("waveCrest")),
    kineticEnergy_(readRange("kineticEnergy")),
    trappedAirRate_(dict.get<scalar>("trappedAirRate")),
    waveCrestRate_(dict.get<scalar>("waveCrestRate")),
    alphaRange_
    (
        dict.getOrDefault<Tuple2<scalar, scalar>>
        (
            "alphaRange",
            Tuple2<scalar, scalar>(0.5, 0.95)
        )
    ),
    maxPerStep_(dict.getOrDefault<label>("maxPerStep", 100000)),
    nSteps_(0)
{
    if (trappedAirRate_ < 0)
    {
        badEntry("trappedAirRate", "must be >= 0");
    }
    if (waveCrestRate_ < 0)
    {
        badEntry("waveCrestRate", "must be >= 0");
    }
    if (!(alphaRange_.first() < alphaRange_.second()))
    {
        badEntry("alphaRange", "expected (min max) with min < max");
    }
    if (maxPerStep_ < 0)
    {
        badEntry("maxPerStep", "must be >= 0");
    }
}


Foam::tmp<Foam::scalarField>
Foam::bubbleInjectors::entrainment::emissionRate
(
    const volScalarField& alpha,
    const volVectorField& U
) const
{
    const label nCells = mesh_.nCells();
    const volVectorField gradAlpha(fvc::grad(alpha));
    vectorField n(nCells, Zero);
    forAll(n, i)
    {
        const scalar m = mag(gradAlpha[i]);
        if (m > VSMALL)
        {
            n[i] = -gradAlpha[i]/m;
        }
    }

    scalarField vDiff(nCells, 0);
    scalarField kappa(nCells, 0);
    // Liquid around each cell: the sum and number of face neighbours.
    scalarField alphaSum(nCells, 0);
    labelField nNeighbours(nCells, 0);


    // Contribution of neighbour j (value Uj, normal nj, centre xj, liquid
    // fraction aj) to i. Ihmsen's neighbours are liquid particles only; on
    // the mesh they include gas cells, so:
    // - trapped air weighs each neighbour by its liquid fraction: the gas
    //   beside a falling jet or a moving surface shears against the liquid
    //   without trapping anything (unweighted, an interface cell of a jet
    //   beside still air scores v_diff = |u|, all along the jet);
    // - the wave crest counts only neighbours with a normal: where
    //   grad(alpha) = 0 there is none, and 1 - n_i . 0 = 1 would count
    //   such a neighbour as a sharp crest.
    auto addPair = [&]
    (
        const label i,
        const vector& Ui, const vector& xi,
        const vector& Uj, const vector& nj, const vector& xj,
        const scalar aj
    )
    {
        alphaSum[i] += aj;
        ++nNeighbours[i];
        const vector uij = Ui - Uj;
        const vector xij = xi - xj;
        const scalar mu = mag(uij), mx = mag(xij);
        if (mu > VSMALL && mx > VSMALL)
        {
            vDiff[i] += min(max(aj, 0), 1)*mu*(1 - ((uij/mu) & (xij/mx)));
        }
        if (mx > VSMALL && ((xj - xi) & n[i]) < 0 && magSqr(nj) > 0.5)
        {
            kappa[i] += 1 - (n[i] & nj);
        }
    };

    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    const vectorField& C = mesh_.C();
    forAll(nei, facei)
    {
        const label o = own[facei], e = nei[facei];
        addPair(o, U[o], C[o], U[e], n[e], C[e], alpha[e]);
        addPair(e, U[e], C[e], U[o], n[o], C[o], alpha[o]);
    }
    // Neighbours across processor (and cyclic) boundaries.
    forAll(mesh_.boundary(), patchi)
    {
        const fvPatch& fp = mesh_.boundary()[patchi];
        if (!fp.coupled())
        {
            continue;
        }
        const vectorField Un(U.boundaryField()[patchi].patchNeighbourField());
        const vectorField gn
        (
            gradAlpha.boundaryField()[patchi].patchNeighbourField()
        );
        const scalarField an
        (
            alpha.boundaryField()[patchi].patchNeighbourField()
        );
        const vectorField Cn(fp.Cn() + fp.delta());
        const labelUList& fc = fp.faceCells();
        forAll(fc, k)
        {
            const scalar m = mag(gn[k]);
            const vector nn = (m > VSMALL) ? vector(-gn[k]/m) : vector(Zero);
            addPair(fc[k], U[fc[k]], C[fc[k]], Un[k], nn, Cn[k], an[k]);
        }
    }

    tmp<scalarField> trate(new scalarField(nCells, 0));
    scalarField& rate = trate.ref();
    forAll(rate, i)
    {
        if (alpha[i] < alphaRange_.first() || alpha[i] > alphaRange_.second())
        {
            continue;
        }
        // Only cells that are mostly surrounded by liquid: the analogue of
        // Ihmsen's rule that a diffuse particle with few liquid neighbours
        // is spray, not a bubble. A detached sheet or droplet of an
        // under-resolved splash (its neighbours gas) would give bubbles
        // that are in the air from their first step.
        if (alphaSum[i] < 0.5*nNeighbours[i])
        {
            continue;
        }
        const scalar magU = mag(U[i]);
        const bool alongNormal =
            magU > VSMALL && ((U[i]/magU) & n[i]) >= 0.6;
        const scalar Ek = 0.5*sqr(magU);
        rate[i] =
            clampPotential(Ek, kineticEnergy_)
           *(
                trappedAirRate_*clampPotential(vDiff[i], trappedAir_)
              + (alongNormal ? waveCrestRate_*clampPotential(kappa[i], waveCrest_) : 0)
            )
           *mesh_.V()[i];
    }
    return trate;
}


void Foam::bubbleInjectors::entrainment::inject
(
    const scalar t0In,
    const scalar t1In,
    const volScalarField* alpha,
    const volVectorField* U,
    DynamicList<newBubble>& bubbles
)
{
    scalar t0 = t0In, t1 = t1In;
    if (!activeInterval(t0, t1))
    {
        return;
    }
    if (!alpha || !U)
    {
        badEntry("type", "entrainment needs the alpha and U fields");
    }
    ++nSteps_;

    const scalarField rate(emissionRate(*alpha, *U));
    const vectorField& C = mesh_.C();
    // Interface normals (towards the gas), to start the bubbles on the
    // liquid side of their cell.
    const volVectorField gradAlpha(fvc::grad(*alpha));
    DynamicList<newBubble> local;
    forAll(rate, i)
    {
        if (rate[i] <= 0)
        {
            continue;
        }
        // Key by the cell centre's bits: the same cell in any decomposition.
        // Shifted unsigned: a signed shift that overflows is undefined.
        const uint64_t hx = std::hash<double>()(C[i].x());
        const uint64_t hy = std::hash<double>()(C[i].y());
        const uint64_t hz = std::hash<double>()(C[i].z());
        const int64_t key = int64_t(hx ^ (hy << 1) ^ (hz << 2));
        reseed(key, nSteps_);
        const scalar expected = rate[i]*(t1 - t0);
        label count = label(std::floor(expected));
        if (rnd_.sample01<scalar>() < expected - count)
        {
            ++count;
        }
        const boundBox cellBox(mesh_.points(), mesh_.cellPoints()[i], false);
        for (label k = 0; k < count; ++k)
        {
            newBubble b;
            b.d = sampleDiameter();
            b.x = C[i] + 0.5*cmptMultiply
            (
                2*rnd_.sample01<vector>() - vector::one,
                0.5*cellBox.span()
            );
            // A random point of an interface cell lies in the gas as often
            // as not: mirror it into the liquid across the cell's planar
            // interface, at (alpha - 1/2) Delta along n from the centre
            // (Delta: the cell's extent along n). Born in the gas, a
            // bubble would start as an air bubble in the spray.
            const scalar mg = mag(gradAlpha[i]);
            if (mg > VSMALL)
            {
                const vector ni = -gradAlpha[i]/mg;
                const vector span = cellBox.span();
                const scalar Delta =
                    mag(ni.x())*span.x() + mag(ni.y())*span.y()
                  + mag(ni.z())*span.z();
                const scalar sI = ((*alpha)[i] - 0.5)*Delta;
                const scalar sx = (b.x - C[i]) & ni;
                if (sx > sI)
                {
                    // Mirrored, kept within the cell's box (as it was).
                    b.x = max
                    (
                        min(b.x - 2*(sx - sI)*ni, cellBox.max()),
                        cellBox.min()
                    );
                }
            }
            b.U = (*U)[i];
            local.append(b);
        }
    }

    // Gather, order by position (decomposition-independent), cap.
    List<List<newBubble>> procBubbles(Pstream::nProcs());
    procBubbles[Pstream::myProcNo()] = local;
    Pstream::gatherList(procBubbles);
    Pstream::scatterList(procBubbles);
    List<newBubble> all;
    for (const List<newBubble>& pb : procBubbles)
    {
        all.append(pb);
    }
    std::stable_sort
    (
        all.begin(), all.end(),
        [](const newBubble& a, const newBubble& b)
        {
            if (a.x.x() != b.x.x()) return a.x.x() < b.x.x();
            if (a.x.y() != b.x.y()) return a.x.y() < b.x.y();
            return a.x.z() < b.x.z();
        }
    );
    // Over the cap: an evenly spread subset of the ordered list (the first
    // maxPerStep would all come from the lowest x, one side of the scene).
    const label n = min(all.size(), maxPerStep_);
    for (label k = 0; k < n; ++k)
    {
        bubbles.append(all[label((scalar(k) + 0.5)*all.size()/n)]);
    }
}


void Foam::bubbleInjectors::entrainment::writeState(dictionary& state) const
{
    state.set("nSteps", nSteps_);
}


void Foam::bubbleInjectors::entrainment::readState(const dictionary& state)
{
    nSteps_ = state.getOrDefault<label>("nSteps", nSteps_);
}


// ************************************************************************* //
