/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Class
    Foam::cloudState

Description
    The restart state of the cloud, <time>/uniform/demCloud/state (each
    processor's own in a decomposed run): the engine (particles with their
    contact histories), the mass book-keeping, the cell of every particle (a
    restart locates them exactly as the uninterrupted run did: a point on a
    face belongs to either cell), the injectors' state, the erosion sums and,
    with turbulent dispersion, each particle's eddy (a state without them,
    written by a run without dispersion, gives every particle a new eddy).

\*---------------------------------------------------------------------------*/

#ifndef cloudState_H
#define cloudState_H

#include "fvMesh.H"

#include "cloudReport.H"
#include "particleCells.H"
#include "particleInjector.H"
#include "wallErosion.H"
#include "turbulentDispersion.H"
#include "dem/Engine.hpp"

namespace Foam
{

class cloudState
{
    const fvMesh& mesh_;

public:

    //- What the state holds
    struct parts
    {
        dem::Engine& engine;
        cloudReport::massTotals& totals;
        particleCells& cells;
        PtrList<particleInjector>& injectors;
        wallErosion& erosion;
        //- The eddies of the particles (nullptr: no dispersion)
        turbulentDispersion* dispersion;
    };

    explicit cloudState(const fvMesh& mesh) : mesh_(mesh) {}

    //- The state file of a time
    fileName file(const word& timeName) const;

    //- A state to restart from at the current time
    bool found() const { return isFile(file(mesh_.time().timeName())); }

    //- Read the state of the current time
    void read(const parts& p) const;

    //- Write the state of the current time
    void write(const parts& p) const;
};

} // End namespace Foam

#endif
