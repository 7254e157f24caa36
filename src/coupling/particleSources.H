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

public:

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
