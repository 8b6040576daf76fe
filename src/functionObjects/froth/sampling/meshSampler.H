/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
Class
    Foam::frothSampling::meshSampler

Description
    What the foam core sees of an OpenFOAM case, at the bubbles only:
    - the cell of each bubble, by walking from its previous cell, with a tree
      search as fallback (meshSearch), redone when the mesh moves;
    - u, the liquid velocity, by cellPoint interpolation;
    - phi, the signed distance to the alpha = 0.5 surface (negative in the
      liquid) and its gradient: the surface is extracted only in the cells
      within a band of some bubble (interfaceSurface.H), gathered over
      processors, and searched for the nearest point;
    - psi, the signed distance to the solid wall patches (positive in the
      fluid) and its gradient;
    - the distance to the containing boundary (walls plus empty, wedge and
      symmetry patches, which act as frictionless walls).

SourceFiles
    meshSampler.C

\*---------------------------------------------------------------------------*/

#ifndef frothSampling_meshSampler_H
#define frothSampling_meshSampler_H

#include "fvMesh.H"
#include "volFields.H"
#include "meshSearch.H"
#include "interpolationCellPoint.H"
#include "surfaceDistance.H"
#include "interfaceSurface.H"
#include "HashSet.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace frothSampling
{

/*---------------------------------------------------------------------------*\
                         Class meshSampler Declaration
\*---------------------------------------------------------------------------*/

class meshSampler
{
    // Private Data

        const fvMesh& mesh_;

        //- Patches that are solids (adhesion, attraction)
        labelHashSet solidPatches_;

        //- Patches that contain the bubbles (solids, empty, wedge, symmetry)
        labelHashSet containingPatches_;

        autoPtr<meshSearch> search_;

        //- This processor's mesh bounds, slightly inflated
        boundBox localBounds_;

        surfaceDistance liquidSurface_;

        surfaceDistance solids_;

        surfaceDistance container_;

        autoPtr<interpolationCellPoint<vector>> UInterp_;

        const volScalarField* alphaPtr_;

        //- Half-width of the band around the bubbles where phi is exact [m]
        scalar band_;


    // Private Member Functions

        //- Triangulated faces of the patches, normals into the fluid
        void patchTriangles
        (
            const labelHashSet& patches,
            pointField& points,
            List<triFace>& triangles,
            vectorField& normals
        ) const;


public:

    // Constructors

        //- Construct for the given solid patches
        meshSampler(const fvMesh& mesh, const labelHashSet& solidPatches);


    // Member Functions

        //- The mesh moved or changed: rebuild searches and wall surfaces
        void moveMesh();

        //- Also hold the bubbles by these patches (and, if solid, count
        //- them as solids), from now on
        void addContainingPatches(const labelHashSet& patches, const bool solid);

        //- The patches that hold the bubbles in
        const labelHashSet& containingPatches() const
        {
            return containingPatches_;
        }

        //- New fluid fields. bubbles: the centres of all bubbles (all
        //- processors); band: how far from the bubbles phi must be exact
        void updateFields
        (
            const volScalarField* alpha,
            const volVectorField* U,
            const UList<point>& bubbles,
            const scalar band
        );

        //- Cell containing p, walking from seed, by a tree search where the
        //- walk gives up or seed is -1.
        //- -1 if p is not in this processor's mesh.
        label locate(const point& p, const label seed) const;

        //- Liquid velocity at points in known cells
        void sampleU
        (
            const UList<point>& x,
            const labelUList& cells,
            vectorField& u
        ) const;

        //- Liquid volume fraction at points in known cells
        void sampleAlpha
        (
            const UList<point>& x,
            const labelUList& cells,
            scalarField& alpha
        ) const;

        //- phi and grad(phi). cells may be -1 (sphere samples): then a
        //- point beyond the band gets the sign of the nearest bubble's side,
        //- given by fallbackSign (-1 liquid, +1 gas). maxDistance (default:
        //- the band) bounds the search: smaller is faster.
        void samplePhi
        (
            const UList<point>& x,
            const labelUList& cells,
            const scalarField& fallbackSign,
            scalarField& phi,
            vectorField& gradPhi,
            const scalar maxDistance = -1
        ) const;

        //- Half-width of the band where phi is exact [m]
        scalar band() const
        {
            return band_;
        }

        //- psi and grad(psi), the distance to the solids (positive in the
        //- fluid). Points farther than maxDistance get psi = maxDistance.
        void samplePsi
        (
            const UList<point>& x,
            const scalar maxDistance,
            scalarField& psi,
            vectorField& gradPsi
        ) const;

        //- Distance to the containing boundary (positive inside) and its
        //- gradient; as samplePsi
        void sampleContainer
        (
            const UList<point>& x,
            const scalar maxDistance,
            scalarField& dist,
            vectorField& gradDist
        ) const;

        //- Whether the containing patches are exactly the solid patches
        bool containerIsSolid() const
        {
            return containingPatches_ == solidPatches_;
        }

        //- Number of triangles of the liquid surface (all processors)
        label nSurfaceTriangles() const
        {
            return liquidSurface_.size();
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace frothSampling
} // End namespace Foam

#endif
