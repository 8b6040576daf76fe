/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
    froth: the output besides the cloud: the log and froth.dat rows of each
    advance, and the VTK series of the bubbles and films (vtk::formatter
    and vtk::seriesWriter, XML with inline base64 binary data).
\*---------------------------------------------------------------------------*/

#include "froth.H"
#include "frothCoreAdaptor.H"
#include "fvMesh.H"
#include "OFstream.H"
#include "foamVtkOutput.H"
#include "foamVtkSeriesWriter.H"

#include "froth/BubbleFoam.h"
#include "froth/PowerDiagram.h"

#include <fstream>
#include "frothVtk.H"

using namespace Foam::frothCore;

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::frothFunctionObject::writeFileHeader(Ostream& os)
{
    writeHeader(os, "froth: one row per foam advance");
    writeCommented(os, "Time");
    for
    (
        const char* c :
        {
            "alive", "liquid", "surface", "air",
            "injected", "burst", "merged", "left", "killed",
            "contacts", "hidden", "maxVolErr", "meanVolErr",
            "pcgIter", "pcgMaxIter", "substeps", "retries", "maxSpeed",
            "s_geometry", "s_sampling", "s_classification", "s_forces",
            "s_assembly", "s_solve", "s_walls", "s_volume", "s_topology",
            "s_core", "s_functionObject", "cpuShare", "cpuRatioToFluid"
        }
    )
    {
        writeTabbed(os, c);
    }
    os << endl;
}


void Foam::functionObjects::frothFunctionObject::writeStats
(
    const froth::StepStats& s,
    const scalar foSeconds,
    const scalar foCpuSeconds
)
{
    // The share of the run in CPU time of this process: wall-clock shares
    // mean little on a loaded machine.
    cpuSeconds_ += foCpuSeconds;
    const scalar cpuTotal = max(runCpu_.elapsedCpuTime(), SMALL);
    const scalar share = cpuSeconds_/cpuTotal;
    // Against interFoam's own time (everything but froth).
    const scalar ratio = cpuSeconds_/max(cpuTotal - cpuSeconds_, SMALL);

    Log << type() << " " << name() << ": t = " << mesh_.time().timeName()
        << ", bubbles " << s.alive << " (liquid " << s.liquid << ", surface "
        << s.surface << ", air " << s.air << "), injected " << s.total.injected
        << ", burst " << s.total.burst << ", merged " << s.total.merged
        << ", left " << s.total.left << ", killed " << s.total.killed
        << ", contacts " << s.contacts << ", substeps " << s.substeps
        << ", pcg " << s.pcgIterations << ", " << foSeconds << " s ("
        << 100*share << "% of the run's CPU time, " << 100*ratio
        << "% of the fluid's)" << endl;

    if (!Pstream::master() || !writeToFile())
    {
        return;
    }
    OFstream& os = file();
    writeCurrentTime(os);
    os  << tab << s.alive << tab << s.liquid << tab << s.surface << tab << s.air
        << tab << label(s.total.injected) << tab << label(s.total.burst)
        << tab << label(s.total.merged) << tab << label(s.total.left)
        << tab << label(s.total.killed)
        << tab << s.contacts << tab << s.hidden
        << tab << s.maxVolumeError << tab << s.meanVolumeError
        << tab << s.pcgIterations << tab << s.pcgMaxIterations
        << tab << s.substeps << tab << s.retries << tab << s.maxSpeed
        << tab << s.seconds.geometry << tab << s.seconds.sampling
        << tab << s.seconds.classification << tab << s.seconds.forces
        << tab << s.seconds.assembly << tab << s.seconds.solve
        << tab << s.seconds.walls << tab << s.seconds.volume
        << tab << s.seconds.topology << tab << s.seconds.total
        << tab << foSeconds << tab << share << tab << ratio << endl;
}


void Foam::functionObjects::frothFunctionObject::writeVTK() const
{
    if (!Pstream::master())
    {
        return;
    }
    // Every processor holds the whole foam: the master writes it all.
    const froth::Bubbles& b = foam_->bubbles();
    const fileName dir
    (
        mesh_.time().globalPath()/functionObject::outputPrefix/name()/"VTK"
    );
    mkDir(dir);
    const word timeName(mesh_.time().timeName());

    const label n = b.size();
    pointField x(n);
    scalarField radius(n), age(n);
    labelList type(n), id(n);
    vectorField U(n);
    for (label i = 0; i < n; ++i)
    {
        x[i] = toVector(b.x[i]);
        radius[i] = b.r[i];
        type[i] = label(b.cls[i]);
        age[i] = b.age[i];
        id[i] = label(b.id[i]);
        U[i] = toVector(b.v[i]);
    }

    // The bubbles as points with one vertex cell each, their data as point
    // data (glyphs scale by radius).
    {
        std::ofstream os(dir/(cloudName_ + "_" + timeName + ".vtp"));
        autoPtr<vtk::formatter> format =
            vtk::newFormatter(os, vtk::formatType::INLINE_BASE64);
        format()
            .xmlHeader()
            .xmlComment("cloud='" + cloudName_ + "' time='" + timeName + "'")
            .beginVTKFile<vtk::fileTag::POLY_DATA>();
        format()
            .beginFieldData()
            .writeTimeValue(mesh_.time().value())
            .endFieldData();
        format().tag
        (
            vtk::fileTag::PIECE,
            vtk::fileAttr::NUMBER_OF_POINTS, n,
            vtk::fileAttr::NUMBER_OF_VERTS, n
        );

        format().tag(vtk::fileTag::POINTS)
            .beginDataArray<float, 3>(vtk::dataArrayAttr::POINTS);
        format().writeSize(vtk::sizeofData<float, 3>(n));
        vtk::writeList(format(), x);
        format().flush();
        format().endDataArray();
        format().endTag(vtk::fileTag::POINTS);

        format().tag(vtk::fileTag::VERTS);
        format().beginDataArray<label>(vtk::dataArrayAttr::CONNECTIVITY);
        format().writeSize(vtk::sizeofData<label>(n));
        vtk::writeIdentity(format(), n);
        format().flush();
        format().endDataArray();
        format().beginDataArray<label>(vtk::dataArrayAttr::OFFSETS);
        format().writeSize(vtk::sizeofData<label>(n));
        vtk::writeIdentity(format(), n, 1);
        format().flush();
        format().endDataArray();
        format().endTag(vtk::fileTag::VERTS);

        format().beginPointData();
        Foam::frothVtk::writeArray(format(), "radius", radius);
        Foam::frothVtk::writeArray(format(), "type", type);
        Foam::frothVtk::writeArray(format(), "age", age);
        Foam::frothVtk::writeArray(format(), "id", id);
        Foam::frothVtk::writeArray(format(), "U", U);
        format().endPointData();

        format().endPiece();
        format().endTag(vtk::fileTag::POLY_DATA).endVTKFile();
    }

    if (writeFilms_ && n > 1)
    {
        writeFilmsVTK(dir/("films_" + timeName + ".vtp"));
    }

    // The series file ParaView opens as one time-dependent dataset, made
    // from the files there (so restarts extend it).
    vtk::seriesWriter series;
    for (const fileName& f : readDir(dir, fileName::FILE))
    {
        scalar ft;
        if
        (
            f.hasExt("vtp") && f.startsWith(cloudName_ + "_")
         && readScalar(f.lessExt().substr(cloudName_.size() + 1), ft)
        )
        {
            series.append(ft, f);
        }
    }
    series.sort();
    series.write(dir/cloudName_ + ".vtp");
}


const froth::PowerDiagram&
Foam::functionObjects::frothFunctionObject::writtenDiagram() const
{
    if (!writtenDiagram_)
    {
        const froth::Bubbles& b = foam_->bubbles();
        writtenDiagram_.reset(new froth::PowerDiagram());
        writtenDiagram_->build(b.x, b.r);
        writtenDiagram_->computeContacts();
    }
    return *writtenDiagram_;
}


void Foam::functionObjects::frothFunctionObject::writeFilmsVTK
(
    const fileName& file
) const
{
    // The films: power faces within the lenses of contacting bubbles.
    const froth::Bubbles& b = foam_->bubbles();
    const froth::PowerDiagram& pd = writtenDiagram();
    scalar meanR = 0;
    for (const scalar r : b.r)
    {
        meanR += r;
    }
    meanR /= max(b.size(), std::size_t(1));
    const scalar tol = (filmTolerance_ > 0) ? filmTolerance_ : 0.05*meanR;
    const froth::FilmPolygons films = pd.filmPolygons(tol);
    const label nPoly = films.offsets.empty() ? 0 : films.offsets.size() - 1;
    const label nPts = films.xyz.size()/3;

    pointField points(nPts);
    for (label k = 0; k < nPts; ++k)
    {
        points[k] = point(films.xyz[3*k], films.xyz[3*k + 1], films.xyz[3*k + 2]);
    }
    labelList offsets(nPoly), bubbleA(nPoly), bubbleB(nPoly);
    for (label k = 0; k < nPoly; ++k)
    {
        offsets[k] = films.offsets[k + 1];
        bubbleA[k] = label(b.id[pd.contacts()[k].i]);
        bubbleB[k] = label(b.id[pd.contacts()[k].j]);
    }

    // By the formatter, as the bubbles (v1912's vtk::surfaceWriter writes a
    // wrong size header for the XML connectivity). A film's points are its
    // own, in order: the connectivity is the identity.
    std::ofstream os(file);
    autoPtr<vtk::formatter> format =
        vtk::newFormatter(os, vtk::formatType::INLINE_BASE64);
    format()
        .xmlHeader()
        .xmlComment("films time='" + mesh_.time().timeName() + "'")
        .beginVTKFile<vtk::fileTag::POLY_DATA>();
    format().tag
    (
        vtk::fileTag::PIECE,
        vtk::fileAttr::NUMBER_OF_POINTS, nPts,
        vtk::fileAttr::NUMBER_OF_POLYS, nPoly
    );

    format().tag(vtk::fileTag::POINTS)
        .beginDataArray<float, 3>(vtk::dataArrayAttr::POINTS);
    format().writeSize(vtk::sizeofData<float, 3>(nPts));
    vtk::writeList(format(), points);
    format().flush();
    format().endDataArray();
    format().endTag(vtk::fileTag::POINTS);

    format().tag(vtk::fileTag::POLYS);
    format().beginDataArray<label>(vtk::dataArrayAttr::CONNECTIVITY);
    format().writeSize(vtk::sizeofData<label>(nPts));
    vtk::writeIdentity(format(), nPts);
    format().flush();
    format().endDataArray();
    Foam::frothVtk::writeArray(format(), "offsets", offsets);
    format().endTag(vtk::fileTag::POLYS);

    format().beginCellData();
    Foam::frothVtk::writeArray(format(), "bubbleA", bubbleA);
    Foam::frothVtk::writeArray(format(), "bubbleB", bubbleB);
    format().endCellData();

    format().endPiece();
    format().endTag(vtk::fileTag::POLY_DATA).endVTKFile();
}


// ************************************************************************* //
