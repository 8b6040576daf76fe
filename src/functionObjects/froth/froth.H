/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::frothFunctionObject

Group
    grpLagrangianFunctionObjects

Description
    Adds a Lagrangian bubble foam to a VOF (interFoam) case: bubbles that
    cluster, stack, stick to walls, float on the surface, burst and merge,
    on a weighted Voronoi (power) diagram (doc/method.md). One-way coupled:
    the liquid moves the bubbles, the bubbles never change the liquid.

    After every fluid time step the function object
    - finds each bubble's cell (walking from its previous cell, tree search
      as fallback) and samples the velocity (cellPoint interpolation);
    - builds phi, the signed distance to the alpha = 0.5 surface (negative in
      the liquid), in a band around the bubbles only, and psi, the distance
      to the walls (wall patches, and empty, wedge and symmetry patches,
      which act as frictionless walls; a patch of type patch whose
      condition on U lets no fluid through, such as noSlip or
      movingWallVelocity, is a wall too), where the mesh is now;
    - injects the bubbles its injectors give;
    - advances the foam core to the fluid time (sub-cycling its own step, or
      super-cycling over several fluid steps with minInterval) and removes,
      counted, bubbles that left the domain or entered a kill zone.
    At write times it writes <time>/lagrangian/<cloud>/ (OpenFOAM's cloud
    format, read by ParaView, reconstructPar -lagrangian, cloudInfo and
    vtkCloud), a VTK series of the bubbles, and a row per foam step to
    postProcessing/<name>/<startTime>/froth.dat.

    Restart: the cloud of the start time is read back with the foam's state
    (ids, ages, target volumes, velocities, counters, the step counter that
    keys the random numbers); the foam continues exactly. The state records
    the size and checksum of every file of the cloud, and is written after
    it: a restart reads the cloud only if its files match, and otherwise
    (a run killed while writing that time) stops naming the incomplete
    files.

    Moving meshes and adaptive refinement: the foam holds the bubbles as
    points in space; after a topology change the cloud's cells are found
    again, and the walls and searches are rebuilt where the mesh moved.
    Periodic (cyclic) patches stop the run at read time: the foam is not
    periodic.
    In the solver's MRF zones (constant/MRFProperties) the bubbles move with
    the velocity relative to the rotating frame, in which the mesh stands
    still; the frame's forces on them are not modelled.

    Parallel: every processor holds and steps the whole foam (the foam is
    small next to the fluid); samples come from the processor that holds a
    bubble. Round-off makes the copies drift apart, so after each advance
    every processor takes the master's state (one broadcast of the bubbles
    as the cloud holds them). Each processor writes the bubbles in its
    subdomain.

Usage
    Example of function object specification in system/controlDict:
    \verbatim
    functions
    {
        froth
        {
            type        froth;
            libs        ("libfroth.so");
            alpha       alpha.water;
            preset      beer;
            injectors
            {
                nozzle
                {
                    type        pointSource;
                    position    (0.05 0.05 0.01);
                    rate        200;
                    sizeDistribution
                    {
                        type    uniform;
                        uniformDistribution { minValue 1e-3; maxValue 2e-3; }
                    }
                }
            }
        }
    }
    \endverbatim

    Where the entries comprise:
    \table
        Property          | Description                             | Required | Default
        type              | Type name: froth                        | yes      |
        libs              | Library name: libfroth.so               | yes      |
        alpha             | Liquid phase-fraction field name        | yes      |
        U                 | Velocity field name                     | no       | U
        cloud             | Name of the bubble cloud                | no       | froth
        preset            | coke, beer, soap or pouringWater        | no       | none: physical defaults
        physicalProperties | sigma, rhoLiquid, rhoGas, muGas, muLiquid, g, filmThickness, bubbleRadius, liquidFraction, referenceStep | no | from transportProperties and constant/g, else water and air
        forces            | Force models to evaluate (frothForce.H) | no       | those of the preset
        maxDeltaT         | Largest foam step [s]                   | no       | preset (0.02, coke 1/30)
        minDeltaT         | Smallest foam step after retries [s]    | no       | preset (1e-6)
        maxDisplacement   | Largest relative move per step, in radii | no      | preset (0.5, coke 1)
        minInterval       | Least fluid time between foam advances [s] | no    | 0 (every fluid step)
        timeInterpolation | Blend fields between old and new fluid time | no   | false
        walls             | No bubble centre crosses a wall         | no       | true
        solidPatches      | Patches that are solids (wordRes)       | no       | all wall patches
        surfaceBand       | Half-width of the band where phi is exact [m] | no | 4 x largest bubble diameter
        solver            | preconditioner, tolerance, maxIterations, warmStart, loneBubbles, multirate | no | preset
        mass              | addedMass, filmMassFraction             | no       | preset
        volumeCorrection  | method (newton, relaxation), gamma, passes, passShare, damping, solidFactor, measure | no | preset
        bursting          | law (hazard, paper), rate, referenceStep, coalesce, wallFactor, wallDistance, hangingTime | no | preset
        classification    | samples, sphereSampling (classification of surface bubbles) | no | preset (32), tangentPlane
        seed              | Seed of all random numbers              | no       | 1
        injectors         | Injectors (bubbleInjector.H)            | no       | none
        maxBubbles        | Most bubbles alive; injection stops there | no     | 1000000
        killZones         | Boxes whose bubbles are removed: name { box (min max); } | no | none
        writeVTK          | Write a VTK series to postProcessing/<name>/VTK | no | true
        writeFilms        | Also the film polygons (films_<time>.vtp) | no     | false
        filmTolerance     | Largest sagitta of a film's arc chords [m] | no    | 0.05 x mean radius
        surfaces          | Foam surfaces for rendering (frothSurfaces.H): write, format, resolution | no | none
    \endtable

    Sub-dictionary keywords:
    \table
        Property                          | Description                  | Default
        physicalProperties.sigma          | surface tension [N/m]        | transportProperties, else 0.072
        physicalProperties.rhoLiquid      | liquid density [kg/m^3]      | transportProperties, else 998
        physicalProperties.rhoGas         | gas density [kg/m^3]         | transportProperties, else 1.2
        physicalProperties.muGas          | gas viscosity [Pa s]         | 1.8e-5
        physicalProperties.muLiquid       | liquid viscosity [Pa s] (the film friction without a preset; the drag laws' Reynolds number, with a preset too) | transportProperties (nu rho of the liquid), else 1e-3
        physicalProperties.g              | gravity [m/s^2]              | constant/g (none: an error)
        physicalProperties.filmThickness  | thickness of a draining film [m] (film friction) | 1e-6
        physicalProperties.bubbleRadius   | reference radius [m]         | 1e-3
        physicalProperties.liquidFraction | liquid fraction of the foam  | 0.05
        physicalProperties.referenceStep  | step of the paper's laws [s] | 0.01
        solver.preconditioner             | jacobi, blockJacobi, incompleteCholesky | preset
        solver.tolerance                  | PCG relative residual        | preset
        solver.maxIterations              | PCG iteration cap            | preset
        solver.warmStart                  | start PCG from the last step | preset
        solver.loneBubbles                | bubbles nothing can reach take their own steps, outside the power diagram | true
        solver.multirate                  | where the limits of a few bubbles would cut the step of all, those take shorter steps of their own over it | true
        mass.addedMass                    | C_m of the submerged part    | preset (0.5)
        mass.filmMassFraction             | film liquid per gas volume   | preset
        volumeCorrection.method           | newton (one Newton step on all the power weights) or relaxation (the paper's per-bubble relaxation of the radii) | newton
        volumeCorrection.gamma            | correction rate [1/s]        | preset
        volumeCorrection.passes           | passes per step              | preset
        volumeCorrection.passShare        | the most of the volume error one pass takes (gamma h clamped to it) | preset (1, coke 0.5)
        volumeCorrection.damping          | Marquardt damping of the Newton pass: the Jacobian's diagonal and the right-hand side times 1 + damping | preset (0, coke 0.3)
        volumeCorrection.solidFactor      | volume factor at a solid     | preset (1)
        volumeCorrection.measure          | froth.dat's volume error after the last pass (one more geometry per step) instead of before it | false
        bursting.law                      | hazard or paper              | hazard
        bursting.rate                     | tau [1/(m s)]; 0: no bursting | preset
        bursting.referenceStep            | h at which hazard == paper [s] | preset
        bursting.coalesce                 | inner bubbles merge          | preset
        bursting.wallFactor               | rate factor near a solid (psi < r + wallDistance) | preset (1)
        bursting.wallDistance             | reach of wallFactor beyond touching [m] | preset (0)
        bursting.hangingTime              | an air bubble that nothing holds up (its contacts reach neither the liquid nor a solid it sticks to) bursts at the rate 1/hangingTime [s]; 0: never | preset (0 without one)
        classification.samples            | sphere samples per bubble    | preset
        classification.sphereSampling     | phi on the sphere: tangentPlane (from the centre's phi and grad phi) or field (a surface query per sample) | tangentPlane
        killZones.<name>.box              | (min max) of a kill zone [m] | required
        surfaces.write                    | write the foam surfaces at write times (postProcessing/<name>/surfaces) | false
        surfaces.format                   | list of vtk (surfaces_<time>.vtp and a .series), ply (surfaces_<time>.ply) | (vtk)
        surfaces.resolution               | icosphere level of a bubble, 20 x 4^level triangles (0 .. 6) | 2
    \endtable

    The inherited entries (region, enabled, log, timeStart, timeEnd,
    executeControl, writeControl, ...) are those of every function object.

    The function object's type is froth (TypeName); its class is
    frothFunctionObject, so that it does not hide the core's namespace froth.

SourceFiles
    froth.C         the lifecycle: construct, read, execute, write
    frothIO.C       reading and checking the dictionary
    frothState.C    the foam's state: restart, parallel broadcast, cloud
    frothOutput.C   froth.dat and the VTK series
    frothMesh.C     the mesh's walls and changes (closed patches, refinement)
    frothRestart.C  the record of a complete cloud write, checked at restart

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_froth_H
#define functionObjects_froth_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "volFieldsFwd.H"
#include "PtrList.H"
#include "boundBox.H"
#include "HashSet.H"
#include "Enum.H"
#include "clockValue.H"
#include "cpuTime.H"

#include <memory>
#include "froth/Parameters.h"
#include "frothSurfaces.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace froth
{
    class BubbleFoam;
    class PowerDiagram;
    struct StepStats;
}

namespace Foam
{

class frothCloud;
class bubbleInjector;

namespace frothSampling
{
    class meshSampler;
}

namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                     Class frothFunctionObject Declaration
\*---------------------------------------------------------------------------*/

class frothFunctionObject
:
    public fvMeshFunctionObject,
    public writeFile
{
public:

    // Static Data

        //- Names of the solver's preconditioners
        static const Enum<froth::Preconditioner> preconditionerNames;

        //- Names of the volume correction methods
        static const Enum<froth::VolumeMethod> volumeMethodNames;

        //- Names of the bursting laws
        static const Enum<froth::BurstLaw> burstLawNames;

        //- Names of the ways phi is sampled on a bubble's sphere
        static const Enum<froth::SphereSampling> sphereSamplingNames;


private:

    // Private Data

        //- Name of the liquid phase-fraction field
        word alphaName_;

        //- Name of the velocity field
        word UName_;

        //- Name of the cloud
        word cloudName_;

        //- The parameters before the forces list (preset or physical)
        froth::Parameters defaults_;

        //- The parameters of the foam
        froth::Parameters params_;

        //- The foam core
        std::unique_ptr<froth::BubbleFoam> foam_;

        //- The diagram of the bubbles of the current write (writtenDiagram)
        mutable std::unique_ptr<froth::PowerDiagram> writtenDiagram_;

        //- Sampling of the current and (time interpolation) previous fields
        autoPtr<frothSampling::meshSampler> sampler_;
        autoPtr<frothSampling::meshSampler> previousSampler_;

        PtrList<bubbleInjector> injectors_;

        autoPtr<frothCloud> cloud_;

        label maxBubbles_;
        //- Bubbles the injectors gave that maxBubbles refused
        label notInjected_;
        List<boundBox> killZones_;
        scalar minInterval_;
        bool timeInterpolation_;
        scalar surfaceBand_;
        bool writeVTK_;
        bool writeFilms_;
        scalar filmTolerance_;

        //- The foam surfaces for rendering
        frothSurfaces surfaces_;

        //- Largest bubble diameter the injectors can give [m]
        scalar maxInjectedDiameter_;

        //- Time the injectors were last asked up to
        scalar injectedTo_;

        //- CPU time of this process since construction (the share of the run)
        cpuTime runCpu_;

        //- CPU seconds spent in this function object
        scalar cpuSeconds_;

        //- The froth dictionary (for error messages)
        dictionary dict_;

        //- Whether the solid patches are the default (every wall patch)
        bool defaultSolids_;

        //- Whether the velocity conditions were searched for closed patches
        bool closedPatchesFound_;

        //- The mesh moved or changed topology since the last advance
        bool meshChanged_;

        //- The velocity relative to the MRF zones' rotating frames, now and
        //- at the old time (relativeVelocity); kept until the next advance
        autoPtr<volVectorField> URelative_;
        autoPtr<volVectorField> URelativeOld_;

        //- The MRF zones were reported in the log
        bool MRFReported_;


    // Private Member Functions

        // Lifecycle (froth.C)

            //- The named field, or a FatalIOError that names field and keyword
            template<class FieldType>
            const FieldType* lookupField
            (
                const word& fieldName,
                const word& keyword
            ) const;

            //- Inject the bubbles born up to time t
            void inject
            (
                const scalar t,
                const volScalarField* alpha,
                const volVectorField* U
            );

            //- Remove bubbles outside the domain or in kill zones (counted),
            //- refilling the cloud with the others
            void removeLost();


        // Dictionary (frothIO.C)

            //- The top-level keywords (checked), field names and controls
            void readControls(const dictionary& dict);

            //- Parameters from the dictionary (preset, physics, sub-dicts)
            void readParameters(const dictionary& dict);

            //- Injectors, kill zones, limits
            void readInjection(const dictionary& dict);

            //- The solid patches: those named, else every wall patch
            labelHashSet readSolidPatches(const dictionary& dict) const;

            //- Stop on unknown keywords in dict (typos)
            void checkKeywords
            (
                const dictionary& dict,
                const wordList& known,
                const word& context
            ) const;

            //- Log the models, samples and solver the foam runs with
            void logModels() const;


        // The foam's state (frothState.C)

            //- Restore the foam from the cloud of the start time, if any
            void readRestart();

            //- Write the foam's state (besides the cloud) to the properties
            void writeState();


        // Restart records (frothRestart.C)

            //- Stop, naming the files, if the cloud or state of the start
            //- time is not the one froth wrote completely (a killed run)
            void checkRestartComplete();

            //- Record the files of the cloud just written in the state
            void recordCloudWrite();


        // The mesh (frothMesh.C)

            //- Patches of type patch that the velocity conditions close
            //- (noSlip, movingWallVelocity, ...): walls to the bubbles
            void addClosedPatches(const volVectorField& U);

            //- U relative to the rotating frames of the solver's active MRF
            //- zones (constant/MRFProperties), kept in store; U itself
            //- where there are none
            const volVectorField* relativeVelocity
            (
                const volVectorField& U,
                autoPtr<volVectorField>& store
            );

            //- Parallel: every processor takes the master's foam after an
            //- advance (bit for bit; hints stay per processor)
            void syncReplicas();

            //- Refill the registered cloud from the foam (this processor's
            //- part: owner == this processor, not lost), cells as located
            void updateCloud
            (
                const pointField& x,
                const labelList& cells,
                const labelList& owner,
                const boolList& lost
            );


        // Output (frothOutput.C)

            //- Write the header of froth.dat
            void writeFileHeader(Ostream& os);

            //- Log a foam advance and write its row of froth.dat
            void writeStats
            (
                const froth::StepStats& s,
                const scalar foSeconds,
                const scalar foCpuSeconds
            );

            //- Write the VTK file of the bubbles and the series (master)
            void writeVTK() const;

            //- Write the film polygons of the bubbles to a VTK file
            void writeFilmsVTK(const fileName& file) const;

            //- The power diagram of the bubbles as written, with contacts:
            //- built once a write time for the films and the surfaces
            const froth::PowerDiagram& writtenDiagram() const;


        //- No copy construct
        frothFunctionObject(const frothFunctionObject&) = delete;

        //- No copy assignment
        void operator=(const frothFunctionObject&) = delete;


public:

    //- Runtime type information
    TypeName("froth");


    // Constructors

        //- Construct from Time and dictionary
        frothFunctionObject
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~frothFunctionObject();


    // Member Functions

        //- Read the froth dictionary
        virtual bool read(const dictionary& dict);

        //- Advance the foam to the current fluid time
        virtual bool execute();

        //- Write the foam at write times
        virtual bool write();

        //- The mesh changed topology (adaptive refinement): the foam keeps
        //- the bubbles, the cell indices of the cloud are rebuilt
        virtual void updateMesh(const mapPolyMesh& mpm);

        //- The mesh moved
        virtual void movePoints(const polyMesh& mesh);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif
