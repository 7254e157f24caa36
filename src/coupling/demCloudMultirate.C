/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

    demCloud's multirate stepping (doc/physics.md 1.7): whether a CFD step
    takes it, the surfaces where particles appear during a block, the block.
\*---------------------------------------------------------------------------*/

#include "demCloud.H"
#include "wallClock.H"
#include "processorPolyPatch.H"

using namespace Foam;
using steadyClock = wallClock::clock;
using wallClock::seconds;


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool demCloud::useMultirate() const
{
    if (!settings_.multirate())
    {
        return false;
    }
    // Where most particles touch something every particle takes the fine
    // step anyway: the global step, without the multirate bookkeeping
    return !returnReduce(engine_.contactShare() > 1.0/3.0, orOp<bool>());
}


void demCloud::setForeignSurfaces()
{
    // Processor boundaries, where particles arrive from the neighbours, and
    // the injection patches, where the injection puts each new particle
    // only where no coasting particle can reach it within its step
    // (engine_.multirateRoomFor, particleSources::inject)
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    labelHashSet processors, injection;
    forAll(pbm, patchi)
    {
        if (isA<processorPolyPatch>(pbm[patchi]))
        {
            processors.insert(patchi);
        }
    }
    for (const particleInjector& inj : sources_.injectors())
    {
        if (inj.injectionPatch() >= 0 && !processors.found(inj.injectionPatch()))
        {
            injection.insert(inj.injectionPatch());
        }
    }
    const auto vec = [](const point& p) { return dem::Vec3(p.x(), p.y(), p.z()); };
    const auto triangles = [&](const labelHashSet& patches, std::vector<dem::Vec3>& a,
        std::vector<dem::Vec3>& b, std::vector<dem::Vec3>& c)
    {
        for (const label patchi : patches.sortedToc())
        {
            const polyPatch& pp = pbm[patchi];
            const pointField& pts = pp.points();
            for (const face& f : pp)
            {
                for (label k = 1; k + 1 < f.size(); ++k)
                {
                    a.push_back(vec(pts[f[0]]));
                    b.push_back(vec(pts[f[k]]));
                    c.push_back(vec(pts[f[k + 1]]));
                }
            }
        }
    };
    std::vector<dem::Vec3> a, b, c;
    triangles(processors, a, b, c);
    engine_.setForeignSurfaces(a, b, c);
    a.clear();
    b.clear();
    c.clear();
    triangles(injection, a, b, c);
    engine_.setInjectionSurfaces(a, b, c);
}


void demCloud::evolveMultirate(const scalar t0, const scalar h, const label nSub)
{
    const auto leave = [this](std::size_t i, const point& x) { leaveDomain(i, x); };
    particleMigration* m = migration_.get();

    // The speed bound: no particle outruns the fastest particle (its spin's
    // energy included), the gas or the injection by more than the margin
    // within the CFD step (contacts do not add energy; drag and gravity
    // change a speed by little within it)
    const auto& v = engine_.velocities();
    const auto& w = engine_.angularVelocities();
    const auto& r = engine_.radii();
    scalar vMax = 0, rMax = 0;
    for (std::size_t i = 0; i < engine_.ownedCount(); ++i)
    {
        vMax = max(vMax, sqrt(v[i].squaredNorm() + 0.4*sqr(r[i])*w[i].squaredNorm()));
        rMax = max(rMax, r[i]);
    }
    vMax = max(vMax, gMax(mag(fluid_.U().primitiveField())));
    if (dispersion_.on())
    {
        // The gas a particle sees carries its eddy's fluctuation
        vMax = max(vMax, dispersion_.speedBound(fluid_.U(), engine_.ownedCount()));
    }
    vMax = max(vMax, sources_.maxSpeedToCome(fluid_.U()));
    reduce(vMax, maxOp<scalar>());
    rMax = max(returnReduce(rMax, maxOp<scalar>()), 0.5*sources_.diameterRange().second);
    const scalar dtCfd = nSub*h;
    dem::MultirateBlock block;
    block.speedBound = 1.2*vMax + 1 + mag(engine_.gravity().norm())*dtCfd;
    block.newcomerRadius = rMax;
    // Clearances up to the larger of 8 radii and 4 long steps of the
    // interpolation limit
    const scalar update = max(settings_.couplingSettings().interpolationUpdate, 0.01);
    block.range = max(8*rMax, 4*update*gMax(cells_.cellSizes()));
    // The pair bound of the neighbours' motion relative to each other needs
    // the bound of the acceleration out of contact: at slips up to 3 V (the
    // gas seen, the cell-mean correction included, against the particle's
    // own speed)
    if (engine_.settings().particleCollisions)
    {
        block.accelBound = fluid_.accelerationBound
        (
            engine_, cells_, 3*block.speedBound, sources_.diameterRange().first
        );
    }
    engine_.beginMultirate(nSub, block);
    fluid_.multirateLimits(engine_, cells_);

    const std::vector<std::int32_t> none;
    // The clock is read in busy sub-steps alone: an idle one counts with
    // the forces of the next busy one
    auto c0 = steadyClock::now();
    for (label s = 0; s < nSub; ++s)
    {
        inject(t0 + s*h, h);
        if (engine_.multirateIdle())
        {
            engine_.multirateStep();
            fluid_.multirateSubStep(engine_, none);
            report_.subStep(engine_, 0);
        }
        else
        {
            for
            (
                auto* due = &engine_.multiratePlan();
                !due->empty();
                due = &engine_.multirateCheck()
            )
            {
                fluid_.multirateForces
                (
                    engine_, cells_, m ? m->strays() : nullptr, *due
                );
            }
            const auto c1 = steadyClock::now();
            engine_.multirateStep();
            const auto c2 = steadyClock::now();
            const std::vector<std::int32_t>& moved = engine_.multirateMoved();
            fluid_.multirateSubStep(engine_, moved);
            report_.subStep(engine_, label(moved.size()));
            relocate(&moved);
            const auto c3 = steadyClock::now();
            report_.time(cloudReport::part::forces, seconds(c0, c1));
            report_.time(cloudReport::part::engine, seconds(c1, c2));
            report_.time(cloudReport::part::locate, seconds(c2, c3));
            c0 = c3;
        }
        if (m)
        {
            const auto c3 = steadyClock::now();
            m->afterSubStep(cells_, leave);
            c0 = steadyClock::now();
            report_.time(cloudReport::part::halo, seconds(c3, c0));
        }
    }
    engine_.endMultirate();
}


// ************************************************************************* //
