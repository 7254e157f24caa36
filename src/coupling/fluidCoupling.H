/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Class
    Foam::fluidCoupling

Description
    What the gas and the particles exchange (doc/physics.md, section 4):
      - the fluid force on every particle at every DEM sub-step: drag at the
        interpolated gas velocity (plus the turbulent fluctuation of
        turbulentDispersion, when on), integrated exactly over the sub-step at
        frozen drag coefficient and forces (physics 4.3), with the pressure
        gradient force (model A) or buoyancy (model B), handed to the engine
        as an external force,
      - the gas's momentum source, averaged over the sub-steps of a CFD step
        and semi-implicit in U (Ksum U - KU, Ksum implicit),
      - the void fraction of every cell, binned or smoothed over a length,
      - each cell's Sauter mean diameter (drag laws with a polydisperse
        correction).

\*---------------------------------------------------------------------------*/

#ifndef fluidCoupling_H
#define fluidCoupling_H

#include "fvCFD.H"

#include "demSettings.H"
#include "particleCells.H"
#include "turbulentDispersion.H"
#include "dragModel.H"
#include "dem/Engine.hpp"

namespace Foam
{

class fluidCoupling
{
    const fvMesh& mesh_;
    const volVectorField& U_;
    const volScalarField& p_;          //!< kinematic [m2/s2]
    volScalarField& alphac_;
    const vector g_;
    const scalar rhoF_;                //!< carrier density [kg/m3]
    const scalar muF_;                 //!< carrier dynamic viscosity [Pa s]
    const demSettings::coupling& settings_;
    autoPtr<dragModel> drag_;
    //- The turbulent fluctuation the particles see (nullptr: none)
    turbulentDispersion* dispersion_;

    //- Sum of drag coefficients per unit volume / rho_f [1/s] (implicit)
    volScalarField Ksum_;
    //- Explicit part of the drag source / rho_f [m/s2]
    volVectorField KU_;
    //- Sauter mean diameter of each cell's particles [m] (0: none); empty
    //  with drag laws that do not need it
    scalarField dSauter_;

    // The CFD step under way

        autoPtr<volVectorField> gradp_;
        scalarField KsumStep_;
        vectorField KUStep_;
        //- Sum over the step of f K (U_c - U_p) of each cell, U_p the
        //  interpolated gas velocity (cellPoint, coupled: the cell's offset)
        vectorField offsetStep_;
        //- Sum over the step of the particle mass of each cell (the same)
        scalarField massStep_;
        //- Each cell's correction lambda <U_c - U_p> of this sub-step, from
        //  the sums of the step's completed sub-steps (cellMeanVelocity),
        //  and the sub-step it was computed for (-1: not yet)
        mutable vectorField meanOffset_;
        mutable labelList meanOffsetSubStep_;
        vector dragSum_;
        label nSubSteps_;

        //- What one particle's force over its step adds to the gas source
        struct exchange
        {
            label cell;
            scalar fK;        //!< f K
            vector KU;        //!< f K (U_c - U_f + v) + (1 - f) F_other
            vector offset;    //!< f K (U_c - U_p) (cellMean)
            scalar mass;
            vector drag;      //!< D
        };
        //- The due particles' exchanges of a multirate fine step, by index
        std::vector<exchange> pending_;

    //- Integral of the gas momentum source over the mesh [N] (last step)
    vector gasSource_;
    //- Drag on all particles, averaged over the last step's sub-steps [N]
    vector particleDrag_;

    //- Solid volume fraction of each cell, smoothed over smoothingLength
    void smooth(scalarField& solid) const;

    //- What every particle's force of one pass needs
    struct forceContext
    {
        const volVectorField& gradp;
        const scalarField& V;
        vector g;
        bool modelB, meanDiameter, cellMean, multirate;
    };
    forceContext context(const dem::Engine& engine) const;

    //- The fluid force on owned particle i for a step of h (the engine's
    //  external force), and what it adds to the gas source
    inline exchange particleForce
    (
        const forceContext& ctx,
        dem::Engine& engine,
        particleCells& cells,
        std::size_t i,
        scalar h,
        bool frozen
    ) const;

    //- Add an exchange, weighted by the fine steps of its step
    void deposit(const exchange& e, scalar weight);

    //- Coupled with cellPoint interpolation: the particles' gas velocity
    //  is corrected towards their cell's mean (cellMeanVelocity)
    bool cellMean() const;

    //- The gas velocity a particle of cell c sees: its interpolated Up
    //  plus lambda (from the cell's mass loading) times its cell's mean
    //  offset U_c - U_p over the step's completed sub-steps (in the first
    //  sub-step: over the particles before it)
    vector cellMeanVelocity
    (
        const label c,
        const vector& Up,
        const scalar Vc
    ) const;

public:

    fluidCoupling
    (
        const volVectorField& U,
        const volScalarField& p,
        volScalarField& alphac,
        const dimensionedVector& g,
        scalar rhoF,
        scalar muF,
        const demSettings::coupling& settings,
        turbulentDispersion* dispersion
    );

    const word& dragName() const { return drag_->type(); }

    //- The gas velocity field
    const volVectorField& U() const { return U_; }

    //- Start a CFD step: the pressure gradient of the frozen gas, zero sums
    void beginStep();

    //- The fluid force on every owned particle (the engine's external
    //  forces) for the engine's next step of engine.timeStep(), its drag
    //  integrated over that step with the particle's velocity, gravity and
    //  contact force of now; adds the drag to the sums of the gas source.
    //  frozen (nullptr: none): frozen[i] != 0: particle i keeps the gas
    //  velocity last interpolated
    void forces
    (
        dem::Engine& engine,
        particleCells& cells,
        const char* frozen
    );

    //- Multirate: the fluid force on the due particles (indices) for their
    //  own steps of engine.multirateSteps(i) fine steps (called again for
    //  those whose step was shortened); their limits of a long step: how far
    //  (interpolationUpdate of the cell) and how long (a twentieth of the
    //  drag response time)
    void multirateForces
    (
        dem::Engine& engine,
        particleCells& cells,
        const char* frozen,
        const std::vector<std::int32_t>& indices
    );

    //- Multirate, at the start of a block: every particle's limits of a
    //  long step from its cell (the gas velocity of the cell for the drag
    //  response time), so that its first step respects them too
    void multirateLimits(dem::Engine& engine, const particleCells& cells) const;
    //- The bound of the acceleration of a particle out of contact [m/s^2]
    //  at slips up to slip [m/s], the particles that may appear counted at
    //  diameter dNew (0: none)
    scalar accelerationBound
    (
        const dem::Engine& engine,
        const particleCells& cells,
        scalar slip,
        scalar dNew
    ) const;

    //- Multirate: the end of a fine step, after the due particles' forces
    //  are final: their exchanges enter the sums, weighted by their steps
    void multirateSubStep
    (
        const dem::Engine& engine,
        const std::vector<std::int32_t>& moved
    );

    //- Particles that count in the cells of another processor than their
    //  own (a decomposed run's strays): the diameters of the neighbours'
    //  ones that count in cells here, the owned ones that count elsewhere
    //  (ascending indices)
    struct strayCount
    {
        std::vector<std::pair<label, scalar>> held;
        std::vector<std::int32_t> away;
    };

    //- End a CFD step: the averaged source, the void fraction and the mean
    //  diameters of the particles now present
    void endStep
    (
        const dem::Engine& engine,
        const particleCells& cells,
        const strayCount& strays = strayCount()
    );

    //- Void fraction from the particle volumes in each cell
    void updateVoidFraction
    (
        const dem::Engine& engine,
        const particleCells& cells,
        const strayCount& strays = strayCount()
    );

    //- Sauter mean diameter of each cell's particles (when the drag law needs it)
    void updateMeanDiameter
    (
        const dem::Engine& engine,
        const particleCells& cells,
        const strayCount& strays = strayCount()
    );

    //- The momentum source of the gas, semi-implicit in U (kinematic)
    tmp<fvVectorMatrix> SU(volVectorField& U) const;

    const vector& gasSource() const { return gasSource_; }
    const vector& particleDrag() const { return particleDrag_; }
};

} // End namespace Foam

#endif
