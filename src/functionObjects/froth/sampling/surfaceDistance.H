/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
Class
    Foam::frothSampling::surfaceDistance

Description
    Signed distance to a triangulated surface that every processor knows in
    full (the local pieces are gathered), so a bubble near a processor
    boundary sees the surface on the other side. Each triangle carries a
    normal pointing to the positive side; the sign of a sample is the side of
    its nearest triangle.

    Used for phi (the alpha = 0.5 surface, positive in the gas) and psi (the
    wall patches, positive in the fluid).

    Nearest triangles come from one of two searches:
    - grid: a uniform grid of buckets, searched in shells of buckets around
      the sample until no nearer triangle can remain. For the liquid
      surface, rebuilt every fluid step: filling a grid is linear in the
      triangles, where an octree cost more to build than all the queries of
      the step together.
    - octree: OpenFOAM's triSurfaceSearch, for the walls: built once (each
      step only if the mesh moves), and it skips the empty inside of a
      container where a grid visits bucket after bucket.

SourceFiles
    surfaceDistance.C

\*---------------------------------------------------------------------------*/

#ifndef frothSampling_surfaceDistance_H
#define frothSampling_surfaceDistance_H

#include "pointField.H"
#include "triFaceList.H"
#include "boundBox.H"
#include "labelVector.H"
#include "triSurfaceSearch.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace frothSampling
{

/*---------------------------------------------------------------------------*\
                       Class surfaceDistance Declaration
\*---------------------------------------------------------------------------*/

class surfaceDistance
{
public:

    //- How nearest triangles are found
    enum class searchType { grid, octree };


private:

    // Private Data

        searchType type_;

        pointField points_;

        List<triFace> triangles_;

        //- Unit normal of each triangle, pointing to the positive side
        vectorField normals_;

        //- The grid: origin, bucket size, buckets per direction
        point origin_;
        scalar bucket_;
        labelVector nBuckets_;

        //- Triangles of bucket b: bucketTriangles_[bucketStart_[b] ..
        //- bucketStart_[b+1])
        labelList bucketStart_;
        labelList bucketTriangles_;

        //- The octree search (searchType::octree)
        autoPtr<triSurface> surface_;
        autoPtr<triSurfaceSearch> search_;


    // Private Member Functions

        //- Bucket index of a (clamped) cell of the grid
        label bucketIndex(const label i, const label j, const label k) const
        {
            return i + nBuckets_.x()*(j + nBuckets_.y()*k);
        }

        //- Fill the grid from the triangles
        void buildGrid();

        //- Nearest triangle within sqrt(maxDistSqr): its index (-1: none)
        //- and the nearest point
        label nearest
        (
            const point& p,
            const scalar maxDistSqr,
            point& nearestPoint
        ) const;


public:

    // Constructors

        //- Construct empty, with the given search
        explicit surfaceDistance(const searchType type = searchType::grid);


    // Member Functions

        //- Replace the surface by the union over processors of the local
        //- triangles; localNormals orient each local triangle
        void reset
        (
            const pointField& localPoints,
            const List<triFace>& localTriangles,
            const vectorField& localNormals
        );

        //- Number of triangles (all processors)
        label size() const
        {
            return triangles_.size();
        }

        //- Signed distance and its gradient (the unit vector from the
        //- nearest surface point, times the side) at each sample. Samples
        //- with no surface within maxDistance get found = false and are
        //- left untouched.
        void sample
        (
            const UList<point>& samples,
            const scalar maxDistance,
            scalarField& distance,
            vectorField& gradient,
            boolList& found
        ) const;

        //- As sample, but samples farther than maxDistance get
        //- distance = maxDistance and a zero gradient
        void sampleCapped
        (
            const UList<point>& samples,
            const scalar maxDistance,
            scalarField& distance,
            vectorField& gradient
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace frothSampling
} // End namespace Foam

#endif
