// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
/*---------------------------------------------------------------------------*\
Description
    One named data array through a vtk::formatter, as the froth function
    object's VTK files (bubbles, films, surfaces) write them: labels as
    labels, the rest as floats (the vtk:: formatters write doubles as
    floats).

\*---------------------------------------------------------------------------*/

#ifndef frothVtk_H
#define frothVtk_H

#include "foamVtkFormatter.H"
#include "foamVtkOutput.H"
#include "pTraits.H"
#include "UList.H"

#include <type_traits>

namespace Foam
{
namespace frothVtk
{

//- Write values as the data array called name (a word or a vtk attribute)
template<class Name, class Type>
void writeArray(vtk::formatter& fmt, const Name& name, const UList<Type>& values)
{
    constexpr direction nCmpt = pTraits<Type>::nComponents;
    if constexpr (std::is_same<typename pTraits<Type>::cmptType, label>::value)
    {
        fmt.beginDataArray<label, nCmpt>(name);
        fmt.writeSize(vtk::sizeofData<label, nCmpt>(values.size()));
    }
    else
    {
        fmt.beginDataArray<float, nCmpt>(name);
        fmt.writeSize(vtk::sizeofData<float, nCmpt>(values.size()));
    }
    vtk::writeList(fmt, values);
    fmt.flush();
    fmt.endDataArray();
}

} // End namespace frothVtk
} // End namespace Foam

#endif
