/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
    froth: signed distance to a gathered triangulated surface.
\*---------------------------------------------------------------------------*/

#include "surfaceDistance.H"
#include "Pstream.H"
#include "triPointRef.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::frothSampling::surfaceDistance::buildGrid()
{
    bucketStart_.clear();
    bucketTriangles_.clear();
    if (triangles_.empty())
    {
        return;
    }

    // Buckets about the size of a triangle, so a query near the surface
    // looks at a few triangles; at most about two buckets per triangle, so
    // a large, sparse surface (walls) stays small.
    boundBox bb(points_, false);
    scalar extent = 0;
    for (const triFace& t : triangles_)
    {
        const point& a = points_[t[0]];
        const point& b = points_[t[1]];
        const point& c = points_[t[2]];
        extent += max(max(mag(b - a), mag(c - b)), mag(a - c));
    }
    extent /= triangles_.size();
    const vector span = bb.span();
    const scalar spanMax = max(cmptMax(span), VSMALL);
    bucket_ = max(extent, 1e-6*spanMax);
    const scalar maxBuckets = 2.0*triangles_.size() + 64;
    for (label iter = 0; iter < 64; ++iter)
    {
        scalar n = 1;
        for (direction d = 0; d < 3; ++d)
        {
            n *= std::floor(span[d]/bucket_) + 1;
        }
        if (n <= maxBuckets)
        {
            break;
        }
        bucket_ *= std::cbrt(n/maxBuckets)*1.01;
    }
    origin_ = bb.min();
    for (direction d = 0; d < 3; ++d)
    {
        nBuckets_[d] = label(std::floor(span[d]/bucket_)) + 1;
    }

    // Each triangle in every bucket its bounding box touches (two passes:
    // count, then fill).
    const label nB = nBuckets_.x()*nBuckets_.y()*nBuckets_.z();
    bucketStart_.setSize(nB + 1, 0);
    auto range = [&](const triFace& t, labelVector& lo, labelVector& hi)
    {
        boundBox tb(points_, t, false);
        for (direction d = 0; d < 3; ++d)
        {
            lo[d] = min(nBuckets_[d] - 1,
                max(label(0), label((tb.min()[d] - origin_[d])/bucket_)));
            hi[d] = min(nBuckets_[d] - 1,
                max(label(0), label((tb.max()[d] - origin_[d])/bucket_)));
        }
    };
    labelVector lo, hi;
    for (label pass = 0; pass < 2; ++pass)
    {
        labelList fill;
        if (pass == 1)
        {
            for (label b = 0; b < nB; ++b)
            {
                bucketStart_[b + 1] += bucketStart_[b];
            }
            bucketTriangles_.setSize(bucketStart_[nB]);
            fill = SubList<label>(bucketStart_, nB);
        }
        forAll(triangles_, trii)
        {
            range(triangles_[trii], lo, hi);
            for (label k = lo.z(); k <= hi.z(); ++k)
            for (label j = lo.y(); j <= hi.y(); ++j)
            for (label i = lo.x(); i <= hi.x(); ++i)
            {
                const label b = bucketIndex(i, j, k);
                if (pass == 0)
                {
                    ++bucketStart_[b + 1];
                }
                else
                {
                    bucketTriangles_[fill[b]++] = trii;
                }
            }
        }
    }
}


Foam::label Foam::frothSampling::surfaceDistance::nearest
(
    const point& p,
    const scalar maxDistSqr,
    point& nearestPoint
) const
{
    if (bucketStart_.empty())
    {
        return -1;
    }
    // The grid's box: nothing nearer than the distance to it.
    const point gridMax =
        origin_ + bucket_*vector(nBuckets_.x(), nBuckets_.y(), nBuckets_.z());
    scalar boxSqr = 0;
    labelVector home;
    for (direction d = 0; d < 3; ++d)
    {
        const scalar below = origin_[d] - p[d];
        const scalar above = p[d] - gridMax[d];
        if (below > 0) boxSqr += sqr(below);
        if (above > 0) boxSqr += sqr(above);
        home[d] = min(nBuckets_[d] - 1,
            max(label(0), label(std::floor((p[d] - origin_[d])/bucket_))));
    }
    if (boxSqr > maxDistSqr)
    {
        return -1;
    }

    scalar bestSqr = maxDistSqr;
    label best = -1;
    const label maxRing = cmptMax(nBuckets_);
    for (label ring = 0; ring <= maxRing; ++ring)
    {
        // Buckets of this shell are at least (ring - 1) buckets away.
        if (ring > 0 && sqr((ring - 1)*bucket_) > bestSqr)
        {
            break;
        }
        labelVector lo, hi;
        for (direction d = 0; d < 3; ++d)
        {
            lo[d] = max(label(0), home[d] - ring);
            hi[d] = min(nBuckets_[d] - 1, home[d] + ring);
        }
        bool any = false;
        auto visit = [&](const label i, const label j, const label k)
        {
            any = true;
            // The bucket's box against the best so far.
            scalar dSqr = 0;
            const label idx[3] = {i, j, k};
            for (direction d = 0; d < 3; ++d)
            {
                const scalar lower = origin_[d] + idx[d]*bucket_;
                const scalar upper = lower + bucket_;
                if (p[d] < lower) dSqr += sqr(lower - p[d]);
                else if (p[d] > upper) dSqr += sqr(p[d] - upper);
            }
            if (dSqr > bestSqr)
            {
                return;
            }
            const label b = bucketIndex(i, j, k);
            for (label m = bucketStart_[b]; m < bucketStart_[b + 1]; ++m)
            {
                const label trii = bucketTriangles_[m];
                const triFace& t = triangles_[trii];
                const pointHit h =
                    triPointRef
                    (
                        points_[t[0]], points_[t[1]], points_[t[2]]
                    ).nearestPoint(p);
                const scalar hSqr = magSqr(h.rawPoint() - p);
                if (hSqr < bestSqr)
                {
                    bestSqr = hSqr;
                    best = trii;
                    nearestPoint = h.rawPoint();
                }
            }
        };
        // The shell: whole rows where j or k is on it, else its two ends.
        for (label k = lo.z(); k <= hi.z(); ++k)
        for (label j = lo.y(); j <= hi.y(); ++j)
        {
            if (mag(j - home.y()) == ring || mag(k - home.z()) == ring)
            {
                for (label i = lo.x(); i <= hi.x(); ++i)
                {
                    visit(i, j, k);
                }
            }
            else
            {
                if (home.x() - ring >= 0)
                {
                    visit(home.x() - ring, j, k);
                }
                if (home.x() + ring < nBuckets_.x())
                {
                    visit(home.x() + ring, j, k);
                }
            }
        }
        if (!any && ring > 0)
        {
            break;      // the shell left the grid on every side
        }
    }
    return best;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::frothSampling::surfaceDistance::surfaceDistance(const searchType type)
:
    type_(type),
    origin_(Zero),
    bucket_(1),
    nBuckets_(Zero)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::frothSampling::surfaceDistance::reset
(
    const pointField& localPoints,
    const List<triFace>& localTriangles,
    const vectorField& localNormals
)
{
    // Gather every processor's pieces onto every processor.
    List<pointField> procPoints(Pstream::nProcs());
    List<List<triFace>> procTriangles(Pstream::nProcs());
    List<vectorField> procNormals(Pstream::nProcs());
    procPoints[Pstream::myProcNo()] = localPoints;
    procTriangles[Pstream::myProcNo()] = localTriangles;
    procNormals[Pstream::myProcNo()] = localNormals;
    if (Pstream::parRun())
    {
        Pstream::gatherList(procPoints);
        Pstream::scatterList(procPoints);
        Pstream::gatherList(procTriangles);
        Pstream::scatterList(procTriangles);
        Pstream::gatherList(procNormals);
        Pstream::scatterList(procNormals);
    }

    label nPoints = 0;
    label nTriangles = 0;
    forAll(procPoints, proci)
    {
        nPoints += procPoints[proci].size();
        nTriangles += procTriangles[proci].size();
    }

    points_.setSize(nPoints);
    triangles_.setSize(nTriangles);
    normals_.setSize(nTriangles);
    label pointi = 0;
    label trii = 0;
    forAll(procPoints, proci)
    {
        const label offset = pointi;
        for (const point& p : procPoints[proci])
        {
            points_[pointi++] = p;
        }
        forAll(procTriangles[proci], i)
        {
            const triFace& t = procTriangles[proci][i];
            triangles_[trii] =
                triFace(t[0] + offset, t[1] + offset, t[2] + offset);
            normals_[trii] = procNormals[proci][i];
            ++trii;
        }
    }
    search_.clear();
    surface_.clear();
    if (type_ == searchType::grid)
    {
        buildGrid();
    }
    else if (nTriangles)
    {
        List<labelledTri> tris(nTriangles);
        forAll(triangles_, i)
        {
            const triFace& t = triangles_[i];
            tris[i] = labelledTri(t[0], t[1], t[2], 0);
        }
        surface_.reset(new triSurface(tris, points_));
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
    const scalar maxDistSqr = sqr(maxDistance);
    List<pointIndexHit> hits;
    if (search_.valid() && samples.size())
    {
        search_->findNearest
        (
            pointField(samples),
            scalarField(samples.size(), maxDistSqr),
            hits
        );
    }
    forAll(samples, i)
    {
        point hit;
        label trii = -1;
        if (type_ == searchType::grid)
        {
            trii = nearest(samples[i], maxDistSqr, hit);
        }
        else if (hits.size() && hits[i].hit())
        {
            trii = hits[i].index();
            hit = hits[i].hitPoint();
        }
        if (trii < 0)
        {
            continue;
        }
        const vector d = samples[i] - hit;
        const scalar magD = mag(d);
        const vector& n = normals_[trii];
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
