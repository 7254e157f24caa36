/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Class
    Foam::turbulentDispersion

Description
    The turbulent fluctuation of the gas velocity that each particle sees
    (coupling/dispersion in constant/demProperties; doc/physics.md, section
    4.5): the eddy interaction model of src/fluidForces/TurbulentDispersion.hpp
    with k and epsilon of the carrier's RAS model, taken from the turbulence
    model object once per CFD step.

    Per particle (an engine array, so that it follows every reordering): the
    fluctuation u' and the age of its eddy. They are part of the restart
    state and move with a particle to another processor. The random numbers
    are keyed by the seed, the particle's id and the step the eddy starts
    in (the CFD time index and the sub-step), so a restart and a decomposed
    run draw the same numbers for the same eddy.

    Off (model none, the default) the room registers nothing, looks up no
    turbulence field and draws nothing.

\*---------------------------------------------------------------------------*/

#ifndef turbulentDispersion_H
#define turbulentDispersion_H

#include "fvMesh.H"
#include "volFields.H"

#include "demSettings.H"
#include "dem/Engine.hpp"

#include <array>
#include <cstdint>
#include <iosfwd>

namespace Foam
{

class turbulentDispersion
{
public:

    //- A particle's eddy: u' [m/s] and its age [s]
    using eddy = std::array<double, 4>;

private:

    const fvMesh& mesh_;
    const bool on_;
    const std::uint64_t seed_;
    //- Per particle (nullptr when off)
    dem::ParticleArray<eddy>* eddies_;

    // The CFD step under way

        tmp<volScalarField> k_;
        tmp<volScalarField> epsilon_;
        std::uint64_t stepIndex_;

    //- Stop unless the carrier's turbulence model is a RAS model
    void checkTurbulence() const;

public:

    turbulentDispersion
    (
        const fvMesh& mesh,
        dem::Engine& engine,
        const demSettings::coupling& settings
    );

    bool on() const { return on_; }

    //- The engine's array of the eddies (nullptr when off)
    dem::ParticleArray<eddy>* eddies() const { return eddies_; }

    //- Start a CFD step: k and epsilon of the frozen gas
    void beginStep();

    //- End a CFD step: release the fields
    void endStep();

    //- The fluctuation particle id at index i in cell c sees over the step
    //  that starts now, sub-step subStep of the CFD step, with the gas
    //  velocity U and its velocity v: a new eddy when its eddy has lived its
    //  lifetime
    vector fluctuation
    (
        std::size_t i,
        std::int64_t id,
        label c,
        const vector& U,
        const vector& v,
        label subStep
    );

    //- How long particle i's next step may last so as not to outlive its
    //  eddy, after a step of h now (its eddy's estimated lifetime when the
    //  eddy expires within this step: the next draws a new one)
    scalar timeLimit
    (
        std::size_t i,
        label c,
        const vector& U,
        const vector& v,
        scalar h
    ) const;

    //- The fastest gas velocity a particle may see in this CFD step [m/s]
    //  (local to this processor): the mean gas's plus 5 sigma, or plus the
    //  largest fluctuation of the particles' eddies now (multirate's speed
    //  bound)
    scalar speedBound(const volVectorField& U, std::size_t nOwned) const;

    //- Particle i took a step of h
    void advance(std::size_t i, scalar h) const
    {
        (*eddies_)[i][3] += h;
    }

    // Restart (cloudState)

        //- The eddies of the owned particles
        void writeState(std::ostream& os, std::size_t nOwned) const;

        //- Read them back; false (eddies redrawn) when the state has none
        bool readState(std::istream& is, std::size_t nOwned);
};

} // End namespace Foam

#endif
