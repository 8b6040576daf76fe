/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
    froth: records of complete cloud writes.
\*---------------------------------------------------------------------------*/

#include "cloudRecord.H"
#include "OSspecific.H"
#include "DynamicList.H"

#include <cstdint>
#include <fstream>
#include <iomanip>
#include <sstream>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{
    // Size and FNV-1a checksum of a file's bytes: "size:checksum" (hex),
    // empty if it cannot be read. Not cryptographic: it tells a truncated or
    // rewritten file from the one written.
    std::string sizeAndChecksum(const Foam::fileName& file)
    {
        std::ifstream is(file.c_str(), std::ios::binary);
        if (!is)
        {
            return std::string();
        }
        std::uint64_t h = 14695981039346656037ull;
        std::uint64_t size = 0;
        char buf[65536];
        while (is)
        {
            is.read(buf, sizeof(buf));
            const std::streamsize n = is.gcount();
            for (std::streamsize i = 0; i < n; ++i)
            {
                h ^= std::uint64_t(static_cast<unsigned char>(buf[i]));
                h *= 1099511628211ull;
            }
            size += std::uint64_t(n);
        }
        std::ostringstream os;
        os << size << ':' << std::hex << std::setw(16) << std::setfill('0') << h;
        return os.str();
    }

    std::string sizeOf(const std::string& record)
    {
        return record.substr(0, record.find(':'));
    }
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::dictionary Foam::frothRestart::fileRecord(const fileName& dir)
{
    dictionary record;
    if (!isDir(dir))
    {
        return record;
    }
    for (const fileName& f : readDir(dir, fileName::FILE))
    {
        record.add(word(f), string(sizeAndChecksum(dir/f)));
    }
    return record;
}


Foam::stringList Foam::frothRestart::incompleteFiles
(
    const fileName& dir,
    const dictionary& record
)
{
    DynamicList<string> out;
    const dictionary found(fileRecord(dir));
    for (const word& f : record.sortedToc())
    {
        const std::string written(record.get<string>(f));
        const std::string now(found.getOrDefault<string>(f, string()));
        if (now.empty())
        {
            out.append(f + ": missing (" + sizeOf(written) + " bytes written)");
        }
        else if (now != written)
        {
            out.append
            (
                f + ": " + sizeOf(now) + " bytes, " + sizeOf(written)
              + " written" + (sizeOf(now) == sizeOf(written) ? ", other content" : "")
            );
        }
    }
    for (const word& f : found.sortedToc())
    {
        if (!record.found(f))
        {
            out.append(f + ": not in the record of the write");
        }
    }
    return stringList(out);
}


// ************************************************************************* //
