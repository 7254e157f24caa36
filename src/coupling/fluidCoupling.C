/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "fluidCoupling.H"
#include "dem/Sphere.hpp"
#include "fluidForces/DragLaws.hpp"
#include "fluidForces/DragRelaxation.hpp"

using namespace Foam;

namespace
{

// f(cell, diameter) for each particle counted in a cell here: the owned ones
// but the strays that count in a neighbour's cell, and the neighbours'
// strays that count here
template<class F>
void forEachCounted
(
    const dem::Engine& engine,
    const particleCells& cells,
    const fluidCoupling::strayCount& strays,
    const F& f
)
{
    const auto& r = engine.radii();
    const std::size_t n = engine.ownedCount();
    auto away = strays.away.begin();
    for (std::size_t i = 0; i < n; ++i)
    {
        if (away != strays.away.end() && std::size_t(*away) == i)
        {
            ++away;   // in a neighbour's cell
            continue;
        }
        f(cells.cell(i), 2*r[i]);
    }
    for (const auto& h : strays.held)
    {
        f(h.first, h.second);
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

fluidCoupling::fluidCoupling
(
    const volVectorField& U,
    const volScalarField& p,
    volScalarField& alphac,
    const dimensionedVector& g,
    scalar rhoF,
    scalar muF,
    const demSettings::coupling& settings,
    turbulentDispersion* dispersion
)
:
    mesh_(U.mesh()),
    U_(U),
    p_(p),
    alphac_(alphac),
    g_(g.value()),
    rhoF_(rhoF),
    muF_(muF),
    settings_(settings),
    drag_(dragModel::New(settings.drag, settings.dict)),
    dispersion_(dispersion),
    Ksum_
    (
        IOobject("demKsum", U.mesh().time().timeName(), U.mesh()),
        U.mesh(),
        dimensionedScalar(dimless/dimTime, Zero)
    ),
    KU_
    (
        IOobject("demKU", U.mesh().time().timeName(), U.mesh()),
        U.mesh(),
        dimensionedVector(dimVelocity/dimTime, Zero)
    ),
    dragSum_(Zero),
    nSubSteps_(0),
    gasSource_(Zero),
    particleDrag_(Zero)
{}


// * * * * * * * * * * * * * * Private Functions  * * * * * * * * * * * * * //

void fluidCoupling::smooth(scalarField& solid) const
{
    // Particles that are not small against the cells spread their volume
    // over a length L: phi_s - div(L^2 grad(phi_s)) = phi (conservative:
    // zero-gradient walls keep the total solid volume). The solver's
    // settings: solvers/demSolidFractionSmooth in system/fvSolution
    volScalarField phi
    (
        IOobject("demSolidFraction", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedScalar(dimless, Zero),
        zeroGradientFvPatchScalarField::typeName
    );
    phi.primitiveFieldRef() = solid;
    phi.correctBoundaryConditions();
    volScalarField phiS("demSolidFractionSmooth", phi);
    fvScalarMatrix eq
    (
        fvm::Sp(dimensionedScalar("one", dimless, 1.0), phiS)
      - fvm::laplacian
        (
            dimensionedScalar("L2", dimArea, sqr(settings_.smoothingLength)),
            phiS,
            "laplacian(demSmoothing,demSolidFraction)"
        )
     ==
        phi
    );
    eq.solve(mesh_.solverDict(phiS.name()));
    solid = max(phiS.primitiveField(), scalar(0));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void fluidCoupling::beginStep()
{
    gradp_.reset(new volVectorField(fvc::grad(p_)));
    KsumStep_.setSize(mesh_.nCells());
    KUStep_.setSize(mesh_.nCells());
    KsumStep_ = Zero;
    KUStep_ = Zero;
    if (cellMean())
    {
        offsetStep_.setSize(mesh_.nCells());
        offsetStep_ = Zero;
        massStep_.setSize(mesh_.nCells());
        massStep_ = Zero;
        meanOffset_.setSize(mesh_.nCells());
        meanOffsetSubStep_.setSize(mesh_.nCells());
        meanOffsetSubStep_ = -1;
    }
    dragSum_ = Zero;
    nSubSteps_ = 0;
    if (dispersion_)
    {
        dispersion_->beginStep();
    }
}


fluidCoupling::forceContext fluidCoupling::context
(
    const dem::Engine& engine
) const
{
    return
    {
        gradp_(),
        mesh_.V().field(),
        vector(engine.gravity().x(), engine.gravity().y(), engine.gravity().z()),
        settings_.formulation == demSettings::couplingFormulation::B,
        dSauter_.size() > 0,
        cellMean(),
        engine.multirateActive()
    };
}


inline vector fluidCoupling::cellMeanVelocity
(
    const label c,
    const vector& Up,
    const scalar Vc
) const
{
    // The cell's mean of U_c - U_p over the drag of its particles in this
    // CFD step, weighted by lambda = L/(1 + L), L the cell's mass loading
    // (particle mass over gas mass): where the particles carry the gas of
    // their cell (L >> 1) they see its velocity on average and keep their
    // differences within it (the exchange of cell interpolation, so that the
    // gas cannot outrun them); where the gas carries them (L << 1), the
    // interpolated velocity (physics 4.2).
    //
    // From the second sub-step on, the mean is that of the completed
    // sub-steps, computed once per cell and sub-step: every particle of the
    // cell sees the same correction, whatever their order, and no particle's
    // force waits for the one before it. In the first sub-step there are no
    // completed ones, and the mean is over the cell's particles before it.
    const label s = nSubSteps_;
    if (s > 0 && meanOffsetSubStep_[c] == s)
    {
        return Up + meanOffset_[c];
    }
    const scalar Ksum = KsumStep_[c];
    vector offset(Zero);
    if (Ksum > 0)
    {
        const scalar L =
            massStep_[c]
           /(max(s, label(1))*rhoF_*max(alphac_[c], SMALL)*Vc);
        const scalar lambda = L/(1 + L);
        offset = lambda*offsetStep_[c]/Ksum;
    }
    if (s > 0)
    {
        meanOffset_[c] = offset;
        meanOffsetSubStep_[c] = s;
    }
    return Up + offset;
}


inline fluidCoupling::exchange fluidCoupling::particleForce
(
    const forceContext& ctx,
    dem::Engine& engine,
    particleCells& cells,
    const std::size_t i,
    const scalar h,
    const bool frozen
) const
{
    const auto& x = engine.positions();
    const auto& v = engine.velocities();
    const auto& r = engine.radii();
    const auto& Fc = engine.contactForces();
    const bool modelB = ctx.modelB;
    const bool meanDiameter = ctx.meanDiameter;
    const vector& g = ctx.g;

    const label c = cells.cell(i);
    const point xi(x[i].x(), x[i].y(), x[i].z());
    const vector& Up = cells.gasVelocity(i, xi, frozen);
    const vector Uf
    (
        ctx.cellMean ? cellMeanVelocity(c, Up, ctx.V[c]) : Up
    );
    const vector vi(v[i].x(), v[i].y(), v[i].z());
    // The gas velocity the particle sees over its step: with dispersion
    // the fluctuation of its eddy, a new eddy when it has expired
    // (physics 4.5)
    const vector Us
    (
        dispersion_
      ? Uf + dispersion_->fluctuation(i, engine.ids()[i], c, Uf, vi, nSubSteps_)
      : Uf
    );
    const vector slip = Us - vi;
    const scalar d = 2*r[i];
    const fluid::DragInput in{d, alphac_[c], rhoF_, muF_, mag(slip)};
    scalar K = drag_->K(in, meanDiameter ? dSauter_[c] : 0);
    if (modelB)
    {
        // The drag law's force is that of model A: model B hands the
        // particles (and the gas) drag/alpha_f, which carries the
        // dynamic part of the pressure gradient (physics 4.1)
        K /= alphac_[c];
    }
    // The non-drag force of the fluid: model B the buoyancy of the
    // hydrostatic pressure only (its reaction is the gas's full weight, g
    // instead of alpha_f g); model A -V_p rho_f grad(p), p kinematic
    // (with gravity in p: buoyancy)
    vector Fo(Zero);
    if (settings_.pressureGradientForce)
    {
        const scalar mFluid = dem::Sphere::volume(r[i])*rhoF_;
        Fo = -mFluid*(modelB ? g_ : ctx.gradp[c]);
    }
    // The drag integrated exactly over the step at frozen K, U and other
    // forces (physics 4.3): D = f K (U - v) - (1 - f) F, F the fluid's
    // other force, gravity and the contact force of the last step;
    // f = 1 - lambda/2 + ... for lambda = K h/m << 1
    const scalar m = engine.mass(i);
    const scalar f = fluid::dragRelaxationFactor(K*h/m);
    const vector Fother =
        Fo + m*g + vector(Fc[i].x(), Fc[i].y(), Fc[i].z());
    const vector Di = fluid::subStepDrag(f, K, slip, Fother);
    const vector Fi = Di + Fo;
    engine.externalForces()[i] = dem::Vec3(Fi.x(), Fi.y(), Fi.z());
    if (ctx.multirate)
    {
        // A long step samples the gas velocity once: it may go as far as
        // the particle goes before the velocity is interpolated afresh, and
        // last a twentieth of its drag response time m/K, and no longer
        // than what is left of its eddy's life after this step
        scalar maxTime = K > 0 ? 0.05*m/K : GREAT;
        if (dispersion_)
        {
            maxTime = min(maxTime, dispersion_->timeLimit(i, c, Uf, vi, h));
        }
        engine.setMultirateLimits
        (
            i,
            max(settings_.interpolationUpdate, 0.01)*cells.cellSize(c),
            maxTime
        );
    }

    // Gas source -sum D/V, D = f K (U_p - v) - (1 - f) F, written as
    // -Ksum U + KU (Ksum = sum f K) so that it is exact at the frozen field
    // and implicit in U
    return
    {
        c, f*K, f*K*(U_[c] - Us + vi) + (1 - f)*Fother, f*K*(U_[c] - Up),
        m, Di
    };
}


void fluidCoupling::deposit(const exchange& e, const scalar weight)
{
    dragSum_ += weight*e.drag;
    if (settings_.coupled())
    {
        KsumStep_[e.cell] += weight*e.fK;
        KUStep_[e.cell] += weight*e.KU;
        if (cellMean())
        {
            offsetStep_[e.cell] += weight*e.offset;
            massStep_[e.cell] += weight*e.mass;
        }
    }
}


void fluidCoupling::forces
(
    dem::Engine& engine,
    particleCells& cells,
    const char* frozen
)
{
    const std::size_t n = engine.ownedCount();
    const auto& x = engine.positions();
    const auto& v = engine.velocities();
    const auto& r = engine.radii();
    const auto& Fc = engine.contactForces();
    std::vector<dem::Vec3>& F = engine.externalForces();
    const bool coupled = settings_.coupled();
    const bool modelB =
        settings_.formulation == demSettings::couplingFormulation::B;
    const volVectorField& gradp = gradp_();
    const bool meanDiameter = dSauter_.size() > 0;
    const scalar h = engine.timeStep();
    const bool offsetCorrected = cellMean();
    const scalarField& V = mesh_.V().field();
    const vector g
    (
        engine.gravity().x(), engine.gravity().y(), engine.gravity().z()
    );
    turbulentDispersion* const dispersion = dispersion_;
    const auto& ids = engine.ids();

    // The global step's pass, written out for the speed of the dense scenes
    // (the formula of particleForce, which the multirate steps use), in
    // blocks of particles: first each particle's slip, then the drag law for
    // the whole block in one loop (its particles' transcendental functions
    // do not wait for each other), then the forces and the exchange in
    // particle order, so the sums are those of a pass particle by particle.
    // The first sub-step of the cell-mean correction goes particle by
    // particle: each particle sees the mean of those before it
    // (cellMeanVelocity)
    constexpr std::size_t maxBlock = 64;
    const std::size_t blockSize =
        offsetCorrected && nSubSteps_ == 0 ? 1 : maxBlock;
    fluid::DragInput in[maxBlock];
    scalar dMean[maxBlock];
    scalar Kb[maxBlock];
    vector Upb[maxBlock];
    vector Usb[maxBlock];
    for (std::size_t i0 = 0; i0 < n; i0 += blockSize)
    {
        const std::size_t nb = std::min(blockSize, n - i0);
        for (std::size_t q = 0; q < nb; ++q)
        {
            const std::size_t i = i0 + q;
            const label c = cells.cell(i);
            const point xi(x[i].x(), x[i].y(), x[i].z());
            const vector& Up = cells.gasVelocity(i, xi, frozen && frozen[i]);
            const vector Uf
            (
                offsetCorrected ? cellMeanVelocity(c, Up, V[c]) : Up
            );
            // With dispersion the fluctuation of the particle's eddy
            // (physics 4.5), its age advanced by the sub-step
            vector Us(Uf);
            if (dispersion)
            {
                const vector vi(v[i].x(), v[i].y(), v[i].z());
                Us += dispersion->fluctuation(i, ids[i], c, Uf, vi, nSubSteps_);
                dispersion->advance(i, h);
            }
            Upb[q] = Up;
            Usb[q] = Us;
            const vector slip(Us.x() - v[i].x(), Us.y() - v[i].y(), Us.z() - v[i].z());
            in[q] = fluid::DragInput{2*r[i], alphac_[c], rhoF_, muF_, mag(slip)};
            dMean[q] = meanDiameter ? dSauter_[c] : 0;
        }
        drag_->coefficients(in, dMean, Kb, label(nb));
        for (std::size_t q = 0; q < nb; ++q)
        {
            const std::size_t i = i0 + q;
            const label c = cells.cell(i);
            const vector vi(v[i].x(), v[i].y(), v[i].z());
            const vector slip = Usb[q] - vi;
            scalar K = Kb[q];
            if (modelB)
            {
                // The drag law's force is that of model A: model B hands the
                // particles (and the gas) drag/alpha_f, which carries the
                // dynamic part of the pressure gradient (physics 4.1)
                K /= alphac_[c];
            }
            // The non-drag force of the fluid: model B the buoyancy of the
            // hydrostatic pressure only (its reaction is the gas's full
            // weight, g instead of alpha_f g); model A -V_p rho_f grad(p), p
            // kinematic (with gravity in p: buoyancy)
            vector Fo(Zero);
            if (settings_.pressureGradientForce)
            {
                const scalar mFluid = dem::Sphere::volume(r[i])*rhoF_;
                Fo = -mFluid*(modelB ? g_ : gradp[c]);
            }
            // The drag integrated exactly over the sub-step at frozen K, U
            // and other forces (physics 4.3): D = f K (U - v) - (1 - f) F, F
            // the fluid's other force, gravity and the contact force of the
            // last step; f = 1 - lambda/2 + ... for lambda = K h/m << 1
            const scalar m = engine.mass(i);
            const scalar f = fluid::dragRelaxationFactor(K*h/m);
            const vector Fother =
                Fo + m*g + vector(Fc[i].x(), Fc[i].y(), Fc[i].z());
            const vector Di = fluid::subStepDrag(f, K, slip, Fother);
            dragSum_ += Di;
            const vector Fi = Di + Fo;
            F[i] = dem::Vec3(Fi.x(), Fi.y(), Fi.z());

            if (coupled)
            {
                // Gas source -sum D/V, D = f K (U_p - v) - (1 - f) F, written
                // as -Ksum U + KU (Ksum = sum f K) so that it is exact at the
                // frozen field and implicit in U
                KsumStep_[c] += f*K;
                KUStep_[c] += f*K*(U_[c] - Usb[q] + vi) + (1 - f)*Fother;
                if (offsetCorrected)
                {
                    offsetStep_[c] += f*K*(U_[c] - Upb[q]);
                    massStep_[c] += m;
                }
            }
        }
    }
    ++nSubSteps_;
}


void fluidCoupling::multirateForces
(
    dem::Engine& engine,
    particleCells& cells,
    const char* frozen,
    const std::vector<std::int32_t>& indices
)
{
    if (pending_.size() < engine.ownedCount())
    {
        pending_.resize(engine.ownedCount());
    }
    const scalar h = engine.timeStep();
    const forceContext ctx(context(engine));
    for (const std::int32_t i : indices)
    {
        pending_[i] = particleForce
        (
            ctx, engine, cells, std::size_t(i), engine.multirateSteps(i)*h,
            frozen && frozen[i]
        );
    }
}


void fluidCoupling::multirateSubStep
(
    const dem::Engine& engine,
    const std::vector<std::int32_t>& moved
)
{
    for (const std::int32_t i : moved)
    {
        deposit(pending_[i], engine.multirateSteps(i));
    }
    if (dispersion_)
    {
        // The eddies age by the steps the moved particles took
        const scalar h = engine.timeStep();
        for (const std::int32_t i : moved)
        {
            dispersion_->advance(std::size_t(i), engine.multirateSteps(i)*h);
        }
    }
    ++nSubSteps_;
}


bool fluidCoupling::cellMean() const
{
    return
        settings_.coupled()
     && settings_.interpolation == demSettings::interpolationScheme::cellPoint;
}


void fluidCoupling::endStep
(
    const dem::Engine& engine,
    const particleCells& cells,
    const strayCount& strays
)
{
    const label nSub = max(nSubSteps_, label(1));
    if (settings_.coupled())
    {
        const scalarField& V = mesh_.V().field();
        const scalar w = 1.0/(nSub*rhoF_);
        Ksum_.primitiveFieldRef() = KsumStep_*w/V;
        KU_.primitiveFieldRef() = KUStep_*w/V;
        Ksum_.correctBoundaryConditions();
        KU_.correctBoundaryConditions();
        updateVoidFraction(engine, cells, strays);
        updateMeanDiameter(engine, cells, strays);

        // Check of the exchange: the gas source at the frozen U of the step,
        // integrated over the mesh, is minus the drag on the particles
        // averaged over the sub-steps
        gasSource_ = rhoF_*gSum
        (
            (KU_.primitiveField() - Ksum_.primitiveField()*U_.primitiveField())*V
        );
    }
    particleDrag_ = returnReduce(dragSum_, sumOp<vector>())/scalar(nSub);
    gradp_.clear();
    if (dispersion_)
    {
        dispersion_->endStep();
    }
}


void fluidCoupling::updateVoidFraction
(
    const dem::Engine& engine,
    const particleCells& cells,
    const strayCount& strays
)
{
    scalarField solid(mesh_.nCells(), Zero);
    forEachCounted
    (
        engine, cells, strays,
        [&solid](label c, scalar d) { solid[c] += dem::Sphere::volume(0.5*d); }
    );
    solid /= mesh_.V().field();
    if (settings_.smoothingLength > 0)
    {
        smooth(solid);
    }

    label nFloored = 0;
    const scalar alphaMin = settings_.alphaMin;
    scalarField& a = alphac_.primitiveFieldRef();
    forAll(a, c)
    {
        a[c] = 1 - solid[c];
        if (a[c] < alphaMin)
        {
            a[c] = alphaMin;
            ++nFloored;
        }
    }
    alphac_.correctBoundaryConditions();
    reduce(nFloored, sumOp<label>());
    if (nFloored)
    {
        WarningInFunction
            << nFloored << " cells have a void fraction below alphaMin = "
            << alphaMin << " (set to alphaMin). Cells much smaller than a few"
            << " particle volumes make the void fraction unreliable: coarsen"
            << " the mesh there, or lower coupling/alphaMin in"
            << " constant/demProperties." << endl;
    }
}


void fluidCoupling::updateMeanDiameter
(
    const dem::Engine& engine,
    const particleCells& cells,
    const strayCount& strays
)
{
    // Like the void fraction, the mean is that of the particles present at
    // the start of the CFD step; a cell without particles has none (0)
    if (!drag_->needsMeanDiameter())
    {
        return;
    }
    std::vector<fluid::SauterMean> mean(mesh_.nCells());
    forEachCounted
    (
        engine, cells, strays,
        [&mean](label c, scalar d) { mean[c].add(d); }
    );
    dSauter_.setSize(mesh_.nCells());
    forAll(dSauter_, c)
    {
        dSauter_[c] = mean[c].value();
    }
}


tmp<fvVectorMatrix> fluidCoupling::SU(volVectorField& U) const
{
    tmp<fvVectorMatrix> tS(new fvVectorMatrix(U, dimVelocity*dimVolume/dimTime));
    if (settings_.coupled())
    {
        fvVectorMatrix& S = tS.ref();
        S -= fvm::Sp(Ksum_, U);
        S += KU_;
    }
    return tS;
}


// ************************************************************************* //
