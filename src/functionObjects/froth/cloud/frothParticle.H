/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
Class
    Foam::frothParticle

Description
    One bubble of the foam, as written to (and read from)
    <time>/lagrangian/<cloud>/. The foam core moves the bubbles; OpenFOAM never
    tracks these particles, so there is no trackingData and no move().

    Fields besides the particle's own (coordinates, origProc, origId):
    \table
        Field        | Meaning
        d            | diameter [m]
        U            | velocity [m/s]
        age          | time since the bubble left the liquid [s]
        type         | 0 liquid, 1 surface, 2 air bubble
        V0           | target volume [m^3]
        volume       | measured volume (ball within power cell) [m^3]
        nContacts    | number of contacting bubbles
        touchedSolid | 1 once the bubble has touched a solid, else 0
        dv           | last velocity change (solver warm start) [m/s]
    \endtable
    origId is the bubble's unique id, kept through restarts and parallel runs.

SourceFiles
    frothParticle.C

\*---------------------------------------------------------------------------*/

#ifndef frothParticle_H
#define frothParticle_H

#include "particle.H"
#include "IOstream.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class frothParticle;
Ostream& operator<<(Ostream&, const frothParticle&);

/*---------------------------------------------------------------------------*\
                        Class frothParticle Declaration
\*---------------------------------------------------------------------------*/

class frothParticle
:
    public particle
{
public:

    //- The per-bubble data besides the particle's own
    struct bubbleData
    {
        scalar d = 0;
        vector U = Zero;
        scalar age = 0;
        label type = 0;
        scalar V0 = 0;
        scalar volume = 0;
        label nContacts = 0;
        label touchedSolid = 0;
        //- Last velocity change: the PCG warm start of the next step
        vector dv = Zero;
    };

private:

    bubbleData data_;

public:

    friend class Cloud<frothParticle>;

    //- Size in bytes of the fields, for binary streaming
    static const std::size_t sizeofFields;


    // Constructors

        //- Construct at a position in a cell
        frothParticle
        (
            const polyMesh& mesh,
            const vector& position,
            const label celli,
            const bubbleData& data
        )
        :
            particle(mesh, position, celli),
            data_(data)
        {}

        //- Construct from Istream
        frothParticle
        (
            const polyMesh& mesh,
            Istream& is,
            bool readFields = true,
            bool newFormat = true
        );

        //- Construct and return a clone
        virtual autoPtr<particle> clone() const
        {
            return autoPtr<particle>(new frothParticle(*this));
        }

        //- Factory class to read-construct particles used for parallel transfer
        class iNew
        {
            const polyMesh& mesh_;

        public:

            iNew(const polyMesh& mesh)
            :
                mesh_(mesh)
            {}

            autoPtr<frothParticle> operator()(Istream& is) const
            {
                return autoPtr<frothParticle>::New(mesh_, is, true);
            }
        };


    // Member Functions

        const bubbleData& data() const { return data_; }

        bubbleData& data() { return data_; }


    // I-O

        static void readFields(Cloud<frothParticle>& c);

        static void writeFields(const Cloud<frothParticle>& c);

        //- Write the fields into an objectRegistry (vtkCloud, cloudInfo)
        static void writeObjects
        (
            const Cloud<frothParticle>& c,
            objectRegistry& obr
        );

        friend Ostream& operator<<(Ostream&, const frothParticle&);
};


//- Streaming of the bubble data (gathering over processors at a restart)
Ostream& operator<<(Ostream& os, const frothParticle::bubbleData& b);
Istream& operator>>(Istream& is, frothParticle::bubbleData& b);

inline bool operator!=
(
    const frothParticle::bubbleData& a,
    const frothParticle::bubbleData& b
)
{
    return
        a.d != b.d || a.U != b.U || a.age != b.age || a.type != b.type
     || a.V0 != b.V0 || a.volume != b.volume || a.nContacts != b.nContacts
     || a.touchedSolid != b.touchedSolid || a.dv != b.dv;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif
