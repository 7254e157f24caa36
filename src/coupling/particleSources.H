/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Class
    Foam::particleSources

Description
    The injectors of the 'injection' dictionary and the insertion of the
    particles they deliver into the engine. A new particle must not touch a
    DEM wall: the wall faces of its cell and of the cells around it are
    checked before it is accepted.

    A new particle must not touch a DEM wall: the wall faces within its
    radius (of every cell it reaches, also for particles larger than their
    cell) are checked before it is accepted. Nor may it overlap a particle
    already there or placed before it in the same step by more than
    injectionOverlap of the smaller radius: an overlap is elastic energy
    that the contact gives back as speed at the first step (5 % of R between
    two stiff spheres, E = 5 GPa, sends both off at 3 m/s; beyond the
    engine's maxOverlap the first step stops). A patch injector draws
    another place; the refused draws are counted and reported in the
    summary. A positions file with such a particle stops the run, naming
    it and what it touches.

\*---------------------------------------------------------------------------*/

#ifndef particleSources_H
#define particleSources_H

#include "fvMesh.H"

#include "demSettings.H"
#include "demWalls.H"
#include "particleInjector.H"
#include "dem/Engine.hpp"

#include <functional>

namespace Foam
{

class particleSources
{
public:

    //- Called for every particle inserted: its engine index, its place
    using insertedFunction =
        std::function<void(std::size_t, const particleInjector::newParticle&)>;

private:

    const fvMesh& mesh_;
    PtrList<particleInjector> injectors_;

    //- Where the injectors place particles, grown by the largest diameter
    //  (the existing particles a new one may touch are inside)
    treeBoundBox region_;
    scalar dMax_;

    //- Places refused: touching a wall, overlapping a particle
    label nRefusedWall_;
    label nRefusedParticle_;
    //- Places refused within reach of a coasting particle's step (multirate)
    label nRefusedPath_;

public:

    //- Largest overlap of a new particle with one already there (over the
    //  smaller radius) or with a wall (over its radius): resting contacts of
    //  a packing, round-off
    static constexpr scalar injectionOverlap = 1e-3;

    particleSources(const fvMesh& mesh, const demSettings& settings);

    PtrList<particleInjector>& injectors() { return injectors_; }
    label size() const { return injectors_.size(); }

    //- The particles of positions files get the ids 0, 1, ... in file order;
    //  returns the first id after them
    label numberPositions();

    //- Largest and smallest diameter the injectors will ever deliver, over
    //  all processors (the smallest is the largest when none is known)
    std::pair<scalar, scalar> diameterRange() const;

    //- Fastest speed of the particles still to come [m/s], over all
    //  processors (collective)
    scalar maxSpeedToCome(const volVectorField& U) const;

    //- Per engine material: the smallest radius still to come (0: none)
    std::vector<double> minRadiusToCome(label nMaterials) const;

    //- Places refused over the run (summed over the processors)
    void summary() const;

    //- Insert the particles the injectors deliver over [t, t + dt]
    void inject
    (
        scalar t,
        scalar dt,
        const volVectorField& U,
        const demWalls& walls,
        dem::Engine& engine,
        const insertedFunction& inserted
    );
};

} // End namespace Foam

#endif
