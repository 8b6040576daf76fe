/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
\*---------------------------------------------------------------------------*/

#include "frothSurfaces.H"
#include "frothKeywords.H"

#include "OSspecific.H"
#include "pointField.H"
#include "foamVtkFormatter.H"
#include "foamVtkOutput.H"
#include "foamVtkSeriesWriter.H"

#include "froth/Bubbles.h"
#include <froth/FoamSurface.h>
#include <froth/PowerDiagram.h>

#include <fstream>

#include "frothVtk.H"

// * * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * //

const Foam::Enum<Foam::functionObjects::frothSurfaces::formatType>
Foam::functionObjects::frothSurfaces::formatTypeNames
({
    { formatType::vtk, "vtk" },
    { formatType::ply, "ply" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::frothSurfaces::frothSurfaces()
:
    write_(false),
    vtk_(false),
    ply_(false),
    resolution_(2)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::functionObjects::frothSurfaces::read
(
    const dictionary& frothDict,
    const std::string& where
)
{
    write_ = false;
    const dictionary* sdPtr = frothDict.findDict("surfaces");
    if (!sdPtr)
    {
        return;
    }
    const dictionary& sd = *sdPtr;
    checkFrothKeywords
    (
        sd,
        {"write", "format", "resolution"},
        where + " surfaces"
    );
    write_ = sd.getOrDefault<bool>("write", false);
    const wordList formats
    (
        sd.getOrDefault<wordList>("format", wordList({"vtk"}))
    );
    vtk_ = ply_ = false;
    for (const word& f : formats)
    {
        if (!formatTypeNames.found(f))
        {
            FatalIOErrorInFunction(sd)
                << where.c_str() << " surfaces: unknown format '" << f
                << "' in keyword 'format'; known formats: "
                << formatTypeNames << nl
                << exit(FatalIOError);
        }
        (formatTypeNames[f] == formatType::vtk ? vtk_ : ply_) = true;
    }
    if (write_ && !vtk_ && !ply_)
    {
        FatalIOErrorInFunction(sd)
            << where.c_str() << " surfaces: keyword 'format' lists no format"
            << " (vtk, ply)" << nl
            << exit(FatalIOError);
    }
    resolution_ = sd.getOrDefault<label>("resolution", 2);
    if (resolution_ < 0 || resolution_ > 6)
    {
        FatalIOErrorInFunction(sd)
            << where.c_str() << " surfaces: keyword 'resolution' is "
            << resolution_ << "; it must be 0 .. 6 (20 x 4^resolution"
            << " triangles a bubble)" << nl
            << exit(FatalIOError);
    }
}


Foam::label Foam::functionObjects::frothSurfaces::write
(
    const ::froth::Bubbles& b,
    const ::froth::PowerDiagram& pd,
    const fileName& dir,
    const instant& time
) const
{
    if (!write_ || b.empty())
    {
        return 0;
    }
    ::froth::SurfaceOptions opt;
    opt.level = int(resolution_);
    const ::froth::FoamSurface s = ::froth::foamSurface(pd, b.x, b.r, opt);
    const label nFaces = label(s.numFaces());

    mkDir(dir);
    const word stem("surfaces_" + time.name());
    if (vtk_)
    {
        const label nPts = label(s.numPoints());
        pointField points(nPts);
        forAll(points, p)
        {
            points[p] = point(s.xyz[3*p], s.xyz[3*p + 1], s.xyz[3*p + 2]);
        }
        const labelList connectivity(s.index.begin(), s.index.end());
        labelList offsets(nFaces), bubble(nFaces), other(nFaces), film(nFaces);
        forAll(offsets, k)
        {
            offsets[k] = label(s.offsets[k + 1]);
            bubble[k] = label(b.id[s.bubble[k]]);
            other[k] = s.isFilm(k) ? label(b.id[s.other[k]]) : -1;
            film[k] = s.isFilm(k) ? 1 : 0;
        }

        // By the formatter, not vtk::surfaceWriter: v1912's writes a wrong
        // size header for the XML connectivity.
        std::ofstream os((dir/stem + ".vtp").c_str());
        autoPtr<vtk::formatter> format =
            vtk::newFormatter(os, vtk::formatType::INLINE_BASE64);
        format()
            .xmlHeader()
            .xmlComment("surfaces time='" + time.name() + "'")
            .beginVTKFile<vtk::fileTag::POLY_DATA>();
        format()
            .beginFieldData()
            .writeTimeValue(time.value())
            .endFieldData();
        format().tag
        (
            vtk::fileTag::PIECE,
            vtk::fileAttr::NUMBER_OF_POINTS, nPts,
            vtk::fileAttr::NUMBER_OF_POLYS, nFaces
        );
        format().tag(vtk::fileTag::POINTS)
            .beginDataArray<float, 3>(vtk::dataArrayAttr::POINTS);
        format().writeSize(vtk::sizeofData<float, 3>(nPts));
        vtk::writeList(format(), points);
        format().flush();
        format().endDataArray();
        format().endTag(vtk::fileTag::POINTS);

        format().tag(vtk::fileTag::POLYS);
        Foam::frothVtk::writeArray(format(), vtk::dataArrayAttr::CONNECTIVITY, connectivity);
        Foam::frothVtk::writeArray(format(), vtk::dataArrayAttr::OFFSETS, offsets);
        format().endTag(vtk::fileTag::POLYS);

        format().beginCellData();
        Foam::frothVtk::writeArray(format(), "bubble", bubble);
        Foam::frothVtk::writeArray(format(), "other", other);
        Foam::frothVtk::writeArray(format(), "film", film);
        format().endCellData();
        format().endPiece();
        format().endTag(vtk::fileTag::POLY_DATA).endVTKFile();
        os.close();
        if (!os)
        {
            FatalErrorInFunction
                << "cannot write " << (dir/stem + ".vtp") << nl
                << exit(FatalError);
        }

        // The series ParaView opens as one dataset: the entries there, less
        // any from this time on (a restart from an earlier time), and this.
        vtk::seriesWriter series;
        series.load(dir/"surfaces.vtp", true, time.value());
        series.append(time.value(), stem + ".vtp");
        series.sort();
        series.write(dir/"surfaces.vtp");
    }
    if (ply_)
    {
        std::vector<std::int64_t> ids(b.id.begin(), b.id.end());
        std::ofstream os((dir/stem + ".ply").c_str(), std::ios::binary);
        ::froth::writePly(os, s, ids);
        if (!os)
        {
            FatalErrorInFunction
                << "cannot write " << (dir/stem + ".ply") << nl
                << exit(FatalError);
        }
    }
    return nFaces;
}


// ************************************************************************* //
