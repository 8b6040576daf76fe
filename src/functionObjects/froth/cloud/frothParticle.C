/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
    froth: one bubble as an OpenFOAM particle, for cloud I/O.
\*---------------------------------------------------------------------------*/

#include "frothParticle.H"
#include "Cloud.H"
#include "IOField.H"
#include "IOstreams.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const std::size_t Foam::frothParticle::sizeofFields
(
    sizeof(frothParticle::bubbleData)
);


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::frothParticle::frothParticle
(
    const polyMesh& mesh,
    Istream& is,
    bool readFields,
    bool newFormat
)
:
    particle(mesh, is, readFields, newFormat),
    data_()
{
    if (readFields)
    {
        // Parallel transfer only (same binary on both sides); files are
        // read field by field in readFields().
        if (is.format() == IOstream::ASCII)
        {
            is  >> data_.d >> data_.U >> data_.age >> data_.type
                >> data_.V0 >> data_.volume >> data_.nContacts
                >> data_.touchedSolid >> data_.dv;
        }
        else
        {
            is.read(reinterpret_cast<char*>(&data_), sizeofFields);
        }
    }

    is.check(FUNCTION_NAME);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

namespace Foam
{
    // Read one field of the cloud into the particles' data.
    template<class Type, class Setter>
    static void readBubbleField
    (
        Cloud<frothParticle>& c,
        const word& fieldName,
        const bool valid,
        const Setter& set
    )
    {
        IOField<Type> f(c.fieldIOobject(fieldName, IOobject::MUST_READ), valid);
        c.checkFieldIOobject(c, f);
        label i = 0;
        for (frothParticle& p : c)
        {
            set(p.data(), f[i++]);
        }
    }

    // Write one field of the particles' data.
    template<class Type, class Getter>
    static void writeBubbleField
    (
        const Cloud<frothParticle>& c,
        const word& fieldName,
        const Getter& get
    )
    {
        const label np = c.size();
        IOField<Type> f(c.fieldIOobject(fieldName, IOobject::NO_READ), np);
        label i = 0;
        for (const frothParticle& p : c)
        {
            f[i++] = get(p.data());
        }
        f.write(np > 0);
    }

    // Copy one field of the particles' data into an objectRegistry.
    template<class Type, class Getter>
    static void storeBubbleField
    (
        const Cloud<frothParticle>& c,
        objectRegistry& obr,
        const word& fieldName,
        const Getter& get
    )
    {
        auto& f = cloud::createIOField<Type>(fieldName, c.size(), obr);
        label i = 0;
        for (const frothParticle& p : c)
        {
            f[i++] = get(p.data());
        }
    }
}

// The one list of bubble fields, used by read, write and writeObjects.
#define FOR_ALL_BUBBLE_FIELDS(APPLY)                                          \
    APPLY(scalar, d)                                                          \
    APPLY(vector, U)                                                          \
    APPLY(scalar, age)                                                        \
    APPLY(label,  type)                                                       \
    APPLY(scalar, V0)                                                         \
    APPLY(scalar, volume)                                                     \
    APPLY(label,  nContacts)                                                  \
    APPLY(label,  touchedSolid)                                               \
    APPLY(vector, dv)


void Foam::frothParticle::readFields(Cloud<frothParticle>& c)
{
    const bool valid = c.size();
    particle::readFields(c);

    #define READ_FIELD(Type, name)                                            \
        readBubbleField<Type>                                                 \
        (                                                                     \
            c, #name, valid,                                                  \
            [](bubbleData& b, const Type& v) { b.name = v; }                  \
        );
    FOR_ALL_BUBBLE_FIELDS(READ_FIELD)
    #undef READ_FIELD
}


void Foam::frothParticle::writeFields(const Cloud<frothParticle>& c)
{
    particle::writeFields(c);

    #define WRITE_FIELD(Type, name)                                           \
        writeBubbleField<Type>                                                \
        (                                                                     \
            c, #name, [](const bubbleData& b) { return b.name; }              \
        );
    FOR_ALL_BUBBLE_FIELDS(WRITE_FIELD)
    #undef WRITE_FIELD
}


void Foam::frothParticle::writeObjects
(
    const Cloud<frothParticle>& c,
    objectRegistry& obr
)
{
    particle::writeObjects(c, obr);

    #define STORE_FIELD(Type, name)                                           \
        storeBubbleField<Type>                                                \
        (                                                                     \
            c, obr, #name, [](const bubbleData& b) { return b.name; }         \
        );
    FOR_ALL_BUBBLE_FIELDS(STORE_FIELD)
    #undef STORE_FIELD
}


// * * * * * * * * * * * * * * * IOstream Operators  * * * * * * * * * * * * //

Foam::Ostream& Foam::operator<<
(
    Ostream& os,
    const frothParticle::bubbleData& b
)
{
    os  << token::BEGIN_LIST << b.d << token::SPACE << b.U << token::SPACE
        << b.age << token::SPACE << b.type << token::SPACE << b.V0
        << token::SPACE << b.volume << token::SPACE << b.nContacts
        << token::SPACE << b.touchedSolid << token::SPACE << b.dv
        << token::END_LIST;
    return os;
}


Foam::Istream& Foam::operator>>(Istream& is, frothParticle::bubbleData& b)
{
    is.readBegin("bubbleData");
    is  >> b.d >> b.U >> b.age >> b.type >> b.V0 >> b.volume >> b.nContacts
        >> b.touchedSolid >> b.dv;
    is.readEnd("bubbleData");
    is.check(FUNCTION_NAME);
    return is;
}


Foam::Ostream& Foam::operator<<(Ostream& os, const frothParticle& p)
{
    const frothParticle::bubbleData& b = p.data();
    if (os.format() == IOstream::ASCII)
    {
        os  << static_cast<const particle&>(p)
            << token::SPACE << b.d << token::SPACE << b.U
            << token::SPACE << b.age << token::SPACE << b.type
            << token::SPACE << b.V0 << token::SPACE << b.volume
            << token::SPACE << b.nContacts << token::SPACE << b.touchedSolid
            << token::SPACE << b.dv;
    }
    else
    {
        os  << static_cast<const particle&>(p);
        os.write(reinterpret_cast<const char*>(&b), frothParticle::sizeofFields);
    }

    os.check(FUNCTION_NAME);
    return os;
}


// ************************************************************************* //
