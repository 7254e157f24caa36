/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Class
    Foam::particleMigration

Description
    The particles of a decomposed run (doc/parallel.md). Each processor owns
    the particles in its cells. One that leaves them for a neighbour's cell
    (a stray) moves there, with its state and contact histories; with
    particle collisions it waits for the next refresh that the neighbour
    lists need anyway, or the next write, in its last cell here: its volume
    counts in the void fraction of the neighbour's cell that holds it
    (strayDeposits), its drag feeds the source of its last cell. The
    particles within the halo width of a neighbour are copies (ghosts)
    there, moved at every sub-step by their
    owner, so that contacts across a processor boundary are computed as in a
    serial run.

    The moves and the ghost lists are renewed together (refresh) when any
    processor needs it: a particle changed processor, a ghost's owner
    removed it, a particle was injected near a boundary, or one moved half
    the Verlet skin since the last renewal.

    Wire formats, each in one place: a moving particle is its
    dem::ParticleState, its cell on the receiver and the entry of the
    carried array (turbulent dispersion: its eddy), with the tangential
    histories of its particle contacts (by ids) and of its wall contacts (by
    place: the receiver continues them where it finds them); a ghost is its id,
    position, velocity, angular velocity, radius and material; a ghost's
    motion of a sub-step is its position, velocity and angular velocity.

\*---------------------------------------------------------------------------*/

#ifndef particleMigration_H
#define particleMigration_H

#include "fvMesh.H"

#include "processorHalo.H"
#include "particleCells.H"
#include "dem/Engine.hpp"

#include <array>
#include <functional>
#include <memory>

namespace Foam
{

class particleMigration
{
public:

    //- Count particle i at x as gone out of the domain
    using leaveFunction = std::function<void(std::size_t, const point&)>;

private:

    dem::Engine& engine_;
    const bool collisions_;
    std::unique_ptr<processorHalo> halo_;
    scalar skin_;

    // Per owned particle (engine-owned)

        //- A ghost somewhere
        dem::ParticleArray<char>& sent_;
        //- Position at the last refresh
        dem::ParticleArray<point>& xRefresh_;
        //- In a neighbour's cell, waiting for the next refresh
        dem::ParticleArray<char>& stray_;
        //- A caller's array that moves with a particle (nullptr: none)
        dem::ParticleArray<std::array<double, 4>>* carried_;

    //- Owned particles sent to each neighbour as ghosts (in the order the
    //  neighbour holds them)
    std::vector<std::vector<std::int32_t>> sendList_;
    //- Ghosts received from each neighbour
    std::vector<label> recvCount_;
    label nStrays_;
    bool refreshWanted_;
    bool ghostsValid_;

    std::vector<char> nbrScratch_;
    std::vector<processorHalo::buffer> motionSend_, motionRecv_;
    std::vector<dem::Vec3> ghostX_, ghostV_, ghostW_;

    // Book-keeping

        label nMigrated_;
        label nRefreshes_;
        label nWallMoves_;
        //- Strays counted in a neighbour's cell (strayDeposits), and in
        //  how many CFD steps
        mutable label nStraysAway_;
        mutable label nStepsStraysAway_;
        scalar timeRefresh_;
        scalar timeWait_;
        //- The ghosts' motion exchange of every sub-step, with the waiting
        //  for the neighbours [s]
        scalar timeGhostMotion_;


    // Private Member Functions

        //- Indices after a reordering of the engine's particles
        void reordered(const std::vector<std::int32_t>& oldToNew);

        //- What goes to each neighbour: states, their cells there, the
        //  contact histories
        struct outgoing
        {
            std::vector<std::vector<dem::ParticleState>> states;
            std::vector<std::vector<label>> cells;
            std::vector<std::vector<std::array<double, 4>>> carried;
            std::vector<std::vector<dem::PairHistory>> histories;
            std::vector<std::vector<dem::WallHistory>> walls;
        };

        //- The strays that go to a neighbour, removed here (the others are
        //  placed again or counted as gone)
        outgoing collectStrays(particleCells& cells, const leaveFunction& leave);

        //- Strays to the neighbours whose cells hold them (part 1 of refresh)
        void moveStrays(particleCells& cells, const leaveFunction& leave);

        //- Ghosts of the owned particles near the neighbours (part 2)
        void sendGhosts(const particleCells& cells);

        //- The ghosts' motion from their owners (the engine's beforeForces)
        void exchangeGhostMotion();

        //- Whether this processor needs a refresh after a sub-step
        bool wantRefresh() const;

public:

    //- Set up the halo of the particle sizes to come (largest diameter dMax,
    //  smallest dMin over all processors) and the wall patches
    particleMigration
    (
        const fvMesh& mesh,
        dem::Engine& engine,
        bool collisions,
        scalar dMax,
        scalar dMin,
        const labelList& wallPatches
    );

    const processorHalo& halo() const { return *halo_; }

    //- A per-particle array of the caller that moves with its particle to
    //  another processor (the same on every processor; nullptr: none)
    void carry(dem::ParticleArray<std::array<double, 4>>* a) { carried_ = a; }

    //- Particle i is a stray that waits for the next refresh
    bool isStray(std::size_t i) const { return stray_[i] != 0; }

    //- Per owned particle: a stray (the gas of its last cell here)
    const char* strays() const { return stray_.data(); }

    //- Where the strays count in the void fraction: in the neighbour's cell
    //  that holds them (collective). held: the cells here that hold a
    //  neighbour's stray, with its diameter; away: the strays here that
    //  count there (ascending; a stray back in a cell here counts in its
    //  last cell)
    void strayDeposits
    (
        std::vector<std::pair<label, scalar>>& held,
        std::vector<std::int32_t>& away
    ) const;

    //- Strays to the neighbours whose cells hold them now, where any
    //  processor has one (before the particles are written); collective
    void settleStrays(particleCells& cells, const leaveFunction& leave);

    //- Particle i at x outside this processor's cells: a stray when a
    //  neighbour's cell holds x
    bool takeStray(std::size_t i, const point& x);

    //- Particle i was inserted at x (injection)
    void added(std::size_t i, const point& x);

    //- Move strays and renew the ghosts (collective)
    void refresh(particleCells& cells, const leaveFunction& leave);

    //- Before the sub-steps of a CFD step: ghosts as they must be
    void beginStep(particleCells& cells, const leaveFunction& leave);

    //- After a sub-step: refresh when any processor needs it (collective)
    void afterSubStep(particleCells& cells, const leaveFunction& leave);

    //- Ghosts belong to the neighbours: drop them before the state is
    //  written (the next step renews them)
    void dropGhosts();

    // Report

        label nMigrated() const { return nMigrated_; }
        label nRefreshes() const { return nRefreshes_; }
        label nWallMoves() const { return nWallMoves_; }
        label nStraysAway() const { return nStraysAway_; }
        label nStepsStraysAway() const { return nStepsStraysAway_; }
        label nSent() const;
        scalar timeRefresh() const { return timeRefresh_; }
        scalar timeWait() const { return timeWait_; }
        scalar timeGhostMotion() const { return timeGhostMotion_; }
};

} // End namespace Foam

#endif
