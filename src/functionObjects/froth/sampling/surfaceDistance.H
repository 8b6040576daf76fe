/*---------------------------------------------------------------------------*\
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

SourceFiles
    surfaceDistance.C

\*---------------------------------------------------------------------------*/

#ifndef frothSampling_surfaceDistance_H
#define frothSampling_surfaceDistance_H

#include "triSurface.H"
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
    // Private Data

        autoPtr<triSurface> surface_;

        autoPtr<triSurfaceSearch> search_;

        //- Unit normal of each triangle, pointing to the positive side
        vectorField normals_;


public:

    // Constructors

        //- Construct empty
        surfaceDistance() = default;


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
            return surface_.valid() ? surface_->size() : 0;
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
