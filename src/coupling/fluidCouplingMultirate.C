/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/
// fluidCoupling: what a block of multirate steps needs from the fluid forces
// (physics 1.7): the limits of each particle's long steps and the bound of
// the acceleration of a particle out of contact.

#include "fluidCoupling.H"
#include "dem/Sphere.hpp"
#include "fluidForces/DragLaws.hpp"

using namespace Foam;

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void fluidCoupling::multirateLimits
(
    dem::Engine& engine,
    const particleCells& cells
) const
{
    const std::size_t n = engine.ownedCount();
    const auto& v = engine.velocities();
    const auto& r = engine.radii();
    const bool modelB =
        settings_.formulation == demSettings::couplingFormulation::B;
    const bool meanDiameter = dSauter_.size() > 0;
    const scalar update = max(settings_.interpolationUpdate, 0.01);
    for (std::size_t i = 0; i < n; ++i)
    {
        const label c = cells.cell(i);
        if (c < 0)
        {
            continue;
        }
        const vector vi(v[i].x(), v[i].y(), v[i].z());
        const fluid::DragInput in
        {
            2*r[i], alphac_[c], rhoF_, muF_, mag(U_[c] - vi)
        };
        scalar K = drag_->K(in, meanDiameter ? dSauter_[c] : 0);
        if (modelB)
        {
            K /= alphac_[c];
        }
        scalar maxTime = K > 0 ? 0.05*engine.mass(i)/K : GREAT;
        if (dispersion_)
        {
            maxTime = min(maxTime, dispersion_->timeLimit(i, c, U_[c], vi, 0));
        }
        engine.setMultirateLimits(i, update*cells.cellSize(c), maxTime);
    }
}


scalar fluidCoupling::accelerationBound
(
    const dem::Engine& engine,
    const particleCells& cells,
    const scalar slip,
    const scalar dNew
) const
{
    // Out of contact a particle accelerates by its drag, the fluid's other
    // force and gravity. The drag is at most K |U - v| with |U - v| <= slip
    // (the caller's: the gas seen and the particle's speed), K the drag
    // law's at that slip in the lowest void fraction of the mesh (the
    // laws' K grows with the slip and as the void fraction falls, and the
    // gas is frozen over the block); the other force V_p rho_f |grad p|
    // (model B: the buoyancy of the hydrostatic pressure). The particles
    // that may appear during the block are counted at the smallest
    // diameter dNew of the injection and the lightest material.
    const bool modelB =
        settings_.formulation == demSettings::couplingFormulation::B;
    const bool meanDiameter = dSauter_.size() > 0;
    const scalar alphaMin = max(gMin(alphac_.primitiveField()), SMALL);
    scalar gradMax = 0;
    if (settings_.pressureGradientForce)
    {
        gradMax = modelB ? mag(g_) : gMax(mag(gradp_().primitiveField()));
    }
    const auto bound = [&](const scalar d, const scalar rhoP, const scalar dMean)
    {
        scalar K = drag_->K(fluid::DragInput{d, alphaMin, rhoF_, muF_, slip}, dMean);
        if (modelB)
        {
            K /= alphaMin;
        }
        const scalar m = rhoP*dem::Sphere::volume(0.5*d);
        return (K*slip + dem::Sphere::volume(0.5*d)*rhoF_*gradMax)/m;
    };
    scalar aMax = 0;
    const auto& r = engine.radii();
    for (std::size_t i = 0; i < engine.ownedCount(); ++i)
    {
        const label c = cells.cell(i);
        const scalar m = engine.mass(i);
        const scalar rhoP = m/dem::Sphere::volume(r[i]);
        aMax = max(aMax, bound(2*r[i], rhoP, meanDiameter && c >= 0 ? dSauter_[c] : 0));
    }
    if (dNew > 0)
    {
        const dem::MaterialTable& mats = engine.materials();
        for (int k = 0; k < mats.size(); ++k)
        {
            aMax = max(aMax, bound(dNew, mats[k].density, 0));
        }
    }
    reduce(aMax, maxOp<scalar>());
    return aMax + engine.gravity().norm();
}


// ************************************************************************* //
