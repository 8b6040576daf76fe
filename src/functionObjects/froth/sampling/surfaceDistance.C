/*---------------------------------------------------------------------------*\
    froth: signed distance to a gathered triangulated surface.
\*---------------------------------------------------------------------------*/

#include "surfaceDistance.H"
#include "Pstream.H"
#include "ListListOps.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::frothSampling::surfaceDistance::reset
(
    const pointField& localPoints,
    const List<triFace>& localTriangles,
    const vectorField& localNormals
)
{
    search_.clear();
    surface_.clear();

    // Gather every processor's pieces onto every processor.
    List<pointField> procPoints(Pstream::nProcs());
    List<List<triFace>> procTriangles(Pstream::nProcs());
    List<vectorField> procNormals(Pstream::nProcs());
    procPoints[Pstream::myProcNo()] = localPoints;
    procTriangles[Pstream::myProcNo()] = localTriangles;
    procNormals[Pstream::myProcNo()] = localNormals;
    Pstream::gatherList(procPoints);
    Pstream::scatterList(procPoints);
    Pstream::gatherList(procTriangles);
    Pstream::scatterList(procTriangles);
    Pstream::gatherList(procNormals);
    Pstream::scatterList(procNormals);

    label nPoints = 0;
    label nTriangles = 0;
    forAll(procPoints, proci)
    {
        nPoints += procPoints[proci].size();
        nTriangles += procTriangles[proci].size();
    }

    pointField points(nPoints);
    List<labelledTri> triangles(nTriangles);
    normals_.setSize(nTriangles);
    label pointi = 0;
    label trii = 0;
    forAll(procPoints, proci)
    {
        const label offset = pointi;
        for (const point& p : procPoints[proci])
        {
            points[pointi++] = p;
        }
        forAll(procTriangles[proci], i)
        {
            const triFace& t = procTriangles[proci][i];
            triangles[trii] =
                labelledTri(t[0] + offset, t[1] + offset, t[2] + offset, 0);
            normals_[trii] = procNormals[proci][i];
            ++trii;
        }
    }

    if (nTriangles)
    {
        surface_.reset(new triSurface(triangles, points));
        search_.reset(new triSurfaceSearch(surface_()));
    }
}


void Foam::frothSampling::surfaceDistance::sample
(
    const UList<point>& samples,
    const scalar maxDistance,
    scalarField& distance,
    vectorField& gradient,
    boolList& found
) const
{
    found.setSize(samples.size());
    found = false;
    if (!search_.valid() || samples.empty())
    {
        return;
    }

    List<pointIndexHit> hits;
    search_->findNearest
    (
        pointField(samples),
        scalarField(samples.size(), sqr(maxDistance)),
        hits
    );

    forAll(samples, i)
    {
        if (!hits[i].hit())
        {
            continue;
        }
        const vector d = samples[i] - hits[i].hitPoint();
        const scalar magD = mag(d);
        const vector& n = normals_[hits[i].index()];
        const scalar side = ((d & n) >= 0) ? 1 : -1;

        found[i] = true;
        distance[i] = side*magD;
        // On the surface the direction of d is undefined: use the normal.
        gradient[i] = (magD > SMALL*maxDistance) ? side*d/magD : n;
    }
}


void Foam::frothSampling::surfaceDistance::sampleCapped
(
    const UList<point>& samples,
    const scalar maxDistance,
    scalarField& distance,
    vectorField& gradient
) const
{
    distance.setSize(samples.size());
    gradient.setSize(samples.size());
    boolList found;
    sample(samples, maxDistance, distance, gradient, found);
    forAll(samples, i)
    {
        if (!found[i])
        {
            distance[i] = maxDistance;
            gradient[i] = Zero;
        }
    }
}


// ************************************************************************* //
