/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
Function
    Foam::frothSampling::interfaceSurface

Description
    The alpha = 0.5 surface in the given cells only, by marching tetrahedra
    over the decomposition of each cell into (cell centre, face centre, face
    edge) tetrahedra: the values are alpha at the cell centre, the mean of
    the point values at the face centre and the point values. Neighbouring
    cells cut a shared face identically, so the pieces join without gaps.

    OpenFOAM's isoSurfaceTopo builds a clean, merged surface of the whole
    (bounded) mesh, which cost more than everything else froth does per
    fluid step; the distance queries need only loose triangles near the
    bubbles. Each triangle's normal points to the gas (alpha < 0.5).

SourceFiles
    interfaceSurface.C

\*---------------------------------------------------------------------------*/

#ifndef frothSampling_interfaceSurface_H
#define frothSampling_interfaceSurface_H

#include "polyMesh.H"
#include "triFace.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace frothSampling
{

//- Whether the cell's values (centre and points) straddle iso
bool cutByIso
(
    const polyMesh& mesh,
    const label celli,
    const scalarField& cellValues,
    const scalarField& pointValues,
    const scalar iso
);

//- Append the iso-surface triangles of the given cells (normals toward
//- values below iso)
void interfaceSurface
(
    const polyMesh& mesh,
    const scalarField& cellValues,
    const scalarField& pointValues,
    const scalar iso,
    const labelUList& cells,
    DynamicList<point>& points,
    DynamicList<triFace>& triangles,
    DynamicList<vector>& normals
);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace frothSampling
} // End namespace Foam

#endif
