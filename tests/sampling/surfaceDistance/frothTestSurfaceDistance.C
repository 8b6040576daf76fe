/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
Application
    frothTestSurfaceDistance

Description
    The nearest searches of froth's surfaceDistance (bucket grid and
    octree) against brute force: wavy sheets of triangles with loose triangles scattered around,
    random samples inside and far outside the grid, random search radii.
    Distances must agree to round-off and the found/not-found verdicts
    exactly. Exits non-zero on any mismatch.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Random.H"
#include "surfaceDistance.H"
#include "triPointRef.H"

using namespace Foam;

int main(int argc, char* argv[])
{
    argList::noParallel();
    argList::noBanner();
    argList args(argc, argv, false, false, false);

    Random rnd(7);
    label mismatches = 0;
    label nFound = 0;
    label nSamples = 0;
    for (label trial = 0; trial < 20; ++trial)
    {
        DynamicList<point> P;
        DynamicList<triFace> T;
        DynamicList<vector> N;
        const label n = 30;
        const scalar h = 0.1/n;
        const scalar amp = 0.02*rnd.sample01<scalar>();
        auto z = [amp](const scalar x, const scalar y)
        {
            return amp*std::sin(20*x)*std::cos(13*y);
        };
        for (label i = 0; i < n; ++i)
        {
            for (label j = 0; j < n; ++j)
            {
                const label s = P.size();
                P.append(point(i*h, j*h, z(i*h, j*h)));
                P.append(point((i + 1)*h, j*h, z((i + 1)*h, j*h)));
                P.append(point((i + 1)*h, (j + 1)*h, z((i + 1)*h, (j + 1)*h)));
                P.append(point(i*h, (j + 1)*h, z(i*h, (j + 1)*h)));
                T.append(triFace(s, s + 1, s + 2));
                T.append(triFace(s, s + 2, s + 3));
                N.append(vector(0, 0, 1));
                N.append(vector(0, 0, 1));
            }
        }
        // Loose triangles of other sizes: uneven buckets.
        for (label k = 0; k < 50*trial; ++k)
        {
            const point a = 0.12*rnd.sample01<vector>() - vector::uniform(0.01);
            const label s = P.size();
            P.append(a);
            P.append(a + 0.005*rnd.sample01<vector>());
            P.append(a + 0.02*rnd.sample01<scalar>()*rnd.sample01<vector>());
            T.append(triFace(s, s + 1, s + 2));
            N.append(vector(0, 0, 1));
        }
        const pointField points(P);
        const List<triFace> triangles(T);

        const bool grid = trial % 2 == 0;
        frothSampling::surfaceDistance surface
        (
            grid
          ? frothSampling::surfaceDistance::searchType::grid
          : frothSampling::surfaceDistance::searchType::octree
        );
        surface.reset(points, triangles, vectorField(N));

        pointField samples(1000);
        for (point& p : samples)
        {
            p = 0.3*rnd.sample01<vector>() - vector(0.1, 0.1, 0.15);
        }
        const scalar maxDistance = 0.005 + 0.05*rnd.sample01<scalar>();
        scalarField distance(samples.size());
        vectorField gradient(samples.size());
        boolList found;
        surface.sample(samples, maxDistance, distance, gradient, found);

        forAll(samples, i)
        {
            scalar best = GREAT;
            for (const triFace& t : triangles)
            {
                const point hit =
                    triPointRef(points[t[0]], points[t[1]], points[t[2]])
                   .nearestPoint(samples[i]).rawPoint();
                best = min(best, mag(hit - samples[i]));
            }
            ++nSamples;
            nFound += found[i];
            if
            (
                (best < maxDistance) != found[i]
             || (found[i] && mag(mag(distance[i]) - best) > 1e-12)
            )
            {
                if (++mismatches < 10)
                {
                    Info<< "mismatch (" << (grid ? "grid" : "octree")
                        << "): sample " << samples[i]
                        << " brute force " << best << " grid "
                        << (found[i] ? mag(distance[i]) : -1) << nl;
                }
            }
        }
    }
    Info<< (mismatches ? "FAIL" : "PASS") << " surfaceDistance: "
        << nSamples << " samples (" << nFound << " within reach), "
        << mismatches << " differ from brute force" << endl;
    return mismatches ? 1 : 0;
}


// ************************************************************************* //
