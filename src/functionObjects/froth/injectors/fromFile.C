/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
    froth: bubbles listed in a file.
\*---------------------------------------------------------------------------*/

#include "fromFile.H"
#include "addToRunTimeSelectionTable.H"
#include "Time.H"
#include <fstream>
#include <sstream>

namespace Foam
{
namespace bubbleInjectors
{
    defineTypeNameAndDebug(fromFile, 0);
    addToRunTimeSelectionTable(bubbleInjector, fromFile, dictionary);
}
}


Foam::bubbleInjectors::fromFile::fromFile
(
    const word& name,
    const fvMesh& mesh,
    const dictionary& dict,
    const label seed
)
:
    bubbleInjector(name, mesh, dict, seed, false),
    file_(dict.get<fileName>("file").expand())
{
    if (!file_.isAbsolute())
    {
        file_ = mesh.time().globalPath()/file_;
    }
    std::ifstream is(file_.c_str());
    if (!is.good())
    {
        badEntry("file", "cannot open '" + file_ + "'");
    }
    DynamicList<scalar> times;
    DynamicList<newBubble> bubbles;
    std::string line;
    label lineNo = 0;
    while (std::getline(is, line))
    {
        ++lineNo;
        const auto first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#')
        {
            continue;
        }
        std::istringstream ls(line);
        scalar t;
        newBubble b;
        std::string rest;
        if
        (
            !(ls >> t >> b.x.x() >> b.x.y() >> b.x.z()
                 >> b.U.x() >> b.U.y() >> b.U.z() >> b.d)
         || (ls >> rest)
        )
        {
            badEntry
            (
                "file",
                "'" + file_ + "' line " + Foam::name(lineNo)
              + ": expected 8 numbers 't x y z u v w d'"
            );
        }
        if (!(b.d > 0) || !std::isfinite(b.d))
        {
            badEntry
            (
                "file",
                "'" + file_ + "' line " + Foam::name(lineNo)
              + ": diameter must be positive"
            );
        }
        if (!mesh.bounds().contains(b.x))
        {
            badEntry
            (
                "file",
                "'" + file_ + "' line " + Foam::name(lineNo)
              + ": position is outside the mesh bounds"
            );
        }
        times.append(t);
        bubbles.append(b);
    }
    times_.transfer(times);
    bubbles_.transfer(bubbles);
}


void Foam::bubbleInjectors::fromFile::inject
(
    const scalar t0In,
    const scalar t1In,
    const volScalarField*,
    const volVectorField*,
    DynamicList<newBubble>& bubbles
)
{
    scalar t0 = t0In, t1 = t1In;
    if (!activeInterval(t0, t1))
    {
        return;
    }
    forAll(times_, i)
    {
        if (times_[i] > t0 && times_[i] <= t1)
        {
            bubbles.append(bubbles_[i]);
        }
    }
}


// ************************************************************************* //
