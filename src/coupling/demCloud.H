/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Class
    Foam::demCloud

Description
    The embedded DEM particle cloud of demErosionFoam and its coupling to the
    carrier gas (doc/physics.md, section 4), read from constant/demProperties.

    One call of evolve() per CFD step:
      - locks the fluid fields (U, grad p, void fraction) of the step,
      - runs n = ceil(dt_CFD/dt_DEM) DEM sub-steps; at each, every particle's
        fluid force (drag at the interpolated gas velocity, pressure gradient)
        is evaluated and handed to the engine as an external force, particles
        are injected and those that left through a non-wall patch removed,
      - averages the momentum exchange over the sub-steps into a semi-implicit
        source for the gas (Ksum U - KU: Ksum implicit) and recomputes the void
        fraction.
    Every wall patch of the mesh is a DEM wall; the SIEM and Finnie erosion of
    every wall face is accumulated from the engine's wall-contact records and
    written as boundary fields at every write time.

    Decomposed runs: each processor owns the particles in its cells. A
    particle that leaves them for a neighbour's cell moves there, with its
    state and contact histories, at the end of the sub-step; the particles
    within the halo width of a neighbour are copies (ghosts) there, moved at
    every sub-step by their owner, so that contacts across a processor
    boundary are computed as in a serial run. The moves and the ghost lists
    are renewed together (refresh()) when any processor needs it: a particle
    changed processor, a ghost's owner removed it, a particle was injected
    near a boundary, or one moved half the Verlet skin since the last
    renewal. Each processor also holds the wall faces of its neighbours
    within the halo width; the erosion they collect is added to the owner's
    faces when the fields are written. Messages go to neighbours only.

\*---------------------------------------------------------------------------*/

#ifndef demCloud_H
#define demCloud_H

#include "fvCFD.H"
#include "meshSearch.H"
#include "interpolation.H"
#include "interpolationCellPoint.H"
#include "OFstream.H"

#include "dem/Engine.hpp"
#include "erosion/ErosionAccumulator.hpp"
#include "fluidForces/DragLaws.hpp"

#include "dragModel.H"
#include "particleInjector.H"
#include "processorHalo.H"

#include <array>
#include <memory>

namespace Foam
{

class demCloud
{
public:

    //- How the particles and the gas act on each other
    enum class couplingMode { oneWay, twoWay, fourWay };

    //- Where the pressure gradient acts (doc/physics.md, section 4.1):
    //  A: alpha grad(p) on the gas, -V_p grad(p) on the particles;
    //  B: grad(p) on the gas, drag/alpha and buoyancy on the particles
    enum class couplingFormulation { A, B };

private:

    // References to the carrier

        const fvMesh& mesh_;
        const volVectorField& U_;
        const volScalarField& p_;          //!< kinematic [m2/s2]
        volScalarField& alphac_;
        const dimensionedVector g_;
        const scalar rhoF_;               //!< carrier density [kg/m3]
        const scalar muF_;                //!< carrier dynamic viscosity [Pa s]

    // Settings (constant/demProperties)

        IOdictionary dict_;
        couplingMode coupling_;
        couplingFormulation formulation_;
        bool collisions_;
        autoPtr<dragModel> drag_;
        bool pressureGradientForce_;
        scalar alphaMin_;
        word interpScheme_;
        //- Re-interpolate the gas velocity after this fraction of a cell size
        scalar interpUpdate_;
        //- Length over which the void fraction is smoothed [m] (0: off)
        scalar smoothingLength_;
        //- Cube root of the cell volumes [m]
        scalarField cellSize_;
        scalar dtDemRequested_;           //!< <= 0: automatic
        scalar dtSafety_;
        label logInterval_;

    // Particles

        dem::Engine engine_;
        wordList particleMaterialNames_;
        //- Wall patches: mesh patch index of engine patch i
        labelList wallPatches_;
        //- Engine patch of each mesh patch (-1 if not a wall)
        labelList engineOfPatch_;

        //- Cell of each engine particle (kept in the engine's order)
        std::vector<label> cell_;
        //- Gas velocity interpolated at the particle, and where it was
        std::vector<vector> Uf_;
        std::vector<point> xInterp_;
        //- Where each particle was last located, and how far it may move
        //  from there before it is located again
        std::vector<point> xLocated_;
        std::vector<scalar> safe_;
        //- Tetrahedron of the cell decomposition last found to hold each
        //  particle (cellPoint interpolation; -1: none yet)
        std::vector<label> tetFace_;
        std::vector<label> tetPt_;
        meshSearch search_;

        PtrList<particleInjector> injectors_;

    // Decomposed runs

        autoPtr<processorHalo> halo_;
        //- Owned particles sent to each neighbour as ghosts
        std::vector<std::vector<std::int32_t>> sendList_;
        //- Ghosts received from each neighbour
        std::vector<label> recvCount_;
        //- Per owned particle: a ghost somewhere; position at the last refresh
        std::vector<char> sent_;
        std::vector<point> xRefresh_;
        //- Per owned particle: in a neighbour's cell, waiting for the next
        //  refresh (with particle collisions, strays move at the refreshes the
        //  neighbour lists need anyway, or at the end of the CFD step; they
        //  stay within half the skin of this subdomain, keep the gas velocity
        //  of their last cell here and feed its source)
        std::vector<char> stray_;
        //- Number of strays
        label nStrays_;
        bool refreshWanted_;
        bool ghostsValid_;
        scalar skin_;
        //- Per engine wall patch: local faces, then (neighbour, face) of the
        //  neighbours' faces held here
        labelList nLocalWallFaces_;
        std::vector<std::vector<std::pair<label, label>>> remoteWallFaces_;
        std::vector<char> nbrScratch_;
        std::vector<processorHalo::buffer> ghostSend_, ghostRecv_;
        std::vector<dem::Vec3> ghostX_, ghostV_, ghostW_;
        label nMigrated_;
        label nRefreshes_;
        label nSubStepsAll_;
        label nWallMoves_;
        scalar timeHalo_;
        scalar timeRefresh_;
        scalar timeWait_;

    // Erosion

        std::unique_ptr<erosion::ErosionAccumulator> erosion_;
        scalar rateWindowStart_;
        PtrList<volScalarField> erosionFields_;

    // Coupling fields

        //- Sum of drag coefficients per unit volume / rho_f [1/s] (implicit part)
        volScalarField Ksum_;
        //- Explicit part of the drag source / rho_f [m/s2]
        volVectorField KU_;

        //- Sauter mean diameter of the particles in each cell [m] (0: none),
        //  for Beetstra's polydisperse correction; empty with other laws
        scalarField dSauter_;

    // Book-keeping

        scalar massInjected_;
        scalar massLeft_;
        label nInjected_;
        label nLeft_;
        //- Mass that left through each patch
        scalarList massLeftPatch_;
        scalar maxOverlapRatio_;
        label nSubSteps_;
        //- Integral of the gas momentum source over the mesh [N] (last step)
        vector gasSource_;
        //- Drag on all particles, averaged over the last step's sub-steps [N]
        vector particleDrag_;
        //- Wall-clock time [s] of the parts of the sub-steps, and their work
        scalar timeForces_;
        scalar timeEngine_;
        scalar timeLocate_;
        scalar particleSteps_;
        autoPtr<OFstream> totalsFile_;

    // Private Member Functions

        void readMaterials();
        void createWalls();
        void createErosion();
        void readInjectors();
        void createErosionFields();

        //- Halo width and Verlet skin from the particle sizes to come, and
        //  the processor halo (decomposed runs)
        void createHalo(const labelList& wallPatches);

        //- Move strays to their neighbours and renew the ghosts (collective)
        void refresh();

        //- The ghosts' motion from their owners (the engine's beforeForces)
        void exchangeGhostMotion();

        //- Remove owned particles from the engine and the per-particle arrays
        void removeOwned(const std::vector<std::int32_t>& gone);

        //- Append the per-particle entries of a new owned particle in celli
        void appendOwned(const point& x, label celli);

        //- Count owned particle i as gone out of the domain at xi (through
        //  the nearest patch); stops the run when that is a processor patch
        void leaveDomain(std::size_t i, const point& xi);

        //- Add the neighbours' erosion of this processor's faces to vals
        void addRemoteErosion(List<std::vector<std::vector<double>>>& vals) const;

        //- Per-processor particles and halo sizes (log)
        void reportBalance() const;

        //- Locate particle i starting from cell hint; -1 when outside the mesh
        label locate(const point& x, label hint) const;

        //- Distance from x within which a point stays in cell celli
        scalar safeDistance(const point& x, label celli) const;

        //- Locate every particle; remove those outside the mesh (counted at
        //  the patch nearest to them)
        void relocate();

        //- Add the particles the injectors deliver over [t, t + dt]
        void inject(scalar t, scalar dt);

        //- Fluid forces on every particle (drag + pressure gradient); adds
        //  the drag to the sub-step sums of the gas source when coupled
        void fluidForces
        (
            const interpolation<vector>& UInterp,
            const volVectorField& gradp,
            scalarField& KsumStep,
            vectorField& KUStep,
            vector& dragSum
        );

        //- cellPoint interpolation of U at particle i in celli, starting
        //  from the tetrahedron that held it last
        vector interpolateCellPoint
        (
            const interpolationCellPoint<vector>& UInterp,
            const point& x,
            label celli,
            std::size_t i
        );

        //- Void fraction from the particle volumes in each cell
        void updateVoidFraction();

        //- Sauter mean diameter of each cell's particles (drag Beetstra)
        void updateMeanDiameter();

        //- The DEM step for this CFD step
        scalar demTimeStep() const;

        //- Restart state file of a time
        fileName stateFile(const word& timeName) const;
        void readState();

        void writeTotals();

        //- The sub-steps of evolve() (exceptions of the engine propagate)
        void evolveSteps();

        //- The particles in OpenFOAM's lagrangian format
        void writeParticles() const;

public:

    //- Construct from the carrier's fields and properties
    demCloud
    (
        const volVectorField& U,
        const volScalarField& p,
        volScalarField& alphac,
        const dimensionedVector& g,
        scalar rhoF,
        scalar muF
    );

    ~demCloud() = default;

    // Access

        couplingMode coupling() const { return coupling_; }
        couplingFormulation formulation() const { return formulation_; }
        const dem::Engine& engine() const { return engine_; }
        label nParticles() const { return label(engine_.ownedCount()); }

        //- Implicit momentum source coefficient of the gas [1/s]
        const volScalarField& Ksum() const { return Ksum_; }

        //- Explicit momentum source of the gas [m/s2]
        const volVectorField& KU() const { return KU_; }

    // Evolution

        //- Advance the particles over the CFD step that ends at runTime's time
        void evolve();

        //- The momentum source of the gas, semi-implicit in U (kinematic)
        tmp<fvVectorMatrix> SU(volVectorField& U) const;

    // Output

        //- Write the erosion fields' values, the particles and the restart
        //  state (call before runTime.write() at write times)
        void write();

        //- Summary at the end of the run
        void summary() const;
};

} // End namespace Foam

#endif
