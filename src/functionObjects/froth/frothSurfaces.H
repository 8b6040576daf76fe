/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::frothSurfaces

Description
    The foam as a surface mesh, for rendering (froth/FoamSurface.h): each
    bubble's outer surface (its sphere clipped by its power cell) and the
    films (the power faces inside the lenses). Every face carries its
    bubble's id, for a film also the other bubble's, and whether it is a
    film. Written by the froth function object at its write times into
    postProcessing/<name>/surfaces/:
    - surfaces_<time>.vtp and the series surfaces.vtp.series (ParaView),
      cell data bubble, other (-1 on an outer surface) and film (0 or 1);
    - surfaces_<time>.ply (Blender, MeshLab, ParaView), binary, with the
      same face properties.

    The writer takes the power diagram of the written bubbles (built once a
    write time, for the films and the surfaces both: the foam's own geometry
    is of the state before its last move); what a frame
    costs at 16K and 100K bubbles is in doc/functionObject.md (measured with
    frothBench --phase surface).

Usage
    In the froth dictionary (keywords in the Usage table of froth.H):
    \verbatim
    surfaces
    {
        write       yes;
        format      (vtk ply);
        resolution  2;
    }
    \endverbatim

SourceFiles
    frothSurfaces.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_frothSurfaces_H
#define functionObjects_frothSurfaces_H

#include "dictionary.H"
#include "fileName.H"
#include "Enum.H"
#include "instant.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace froth
{
    struct Bubbles;
    class PowerDiagram;
}

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                        Class frothSurfaces Declaration
\*---------------------------------------------------------------------------*/

class frothSurfaces
{
public:

        //- Output formats
        enum class formatType { vtk, ply };

        static const Enum<formatType> formatTypeNames;


private:

    // Private Data

        bool write_;
        bool vtk_;
        bool ply_;
        label resolution_;


public:

    // Constructors

        //- Off until read
        frothSurfaces();


    // Member Functions

        //- Read the optional surfaces sub-dictionary of the froth dictionary;
        //- where names the function object in error messages
        void read(const dictionary& frothDict, const std::string& where);

        //- Anything to write
        bool active() const
        {
            return write_;
        }

        //- Write the surfaces of the bubbles at this time into dir (call
        //- on the master only); returns the number of faces
        label write
        (
            const ::froth::Bubbles& b,
            const ::froth::PowerDiagram& pd,
            const fileName& dir,
            const instant& time
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif
