/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "cloudReport.H"
#include <iomanip>
#include <sstream>

using namespace Foam;


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

cloudReport::cloudReport(const fvMesh& mesh, const demWalls& walls)
:
    mesh_(mesh),
    walls_(walls),
    seconds_{{0, 0, 0, 0}},
    erosionSeconds_(0),
    particleSteps_(0),
    globalSteps_(0),
    nSubStepsAll_(0),
    maxOverlapRatio_(0)
{
    totals_.massLeftPatch.setSize(mesh.boundaryMesh().size(), Zero);
}


// * * * * * * * * * * * * * * Private Functions  * * * * * * * * * * * * * //

std::pair<scalar, scalar> cloudReport::erodedVolumes
(
    const wallErosion& erosion
) const
{
    scalar vS = 0, vF = 0;
    for (label wi = 0; wi < erosion.nPatches(); ++wi)
    {
        const erosion::PatchTotals t = erosion.totals(wi);
        vS += t.erosionVolumeSIEM;
        vF += t.erosionVolumeFinnie;
    }
    reduce(vS, sumOp<scalar>());
    reduce(vF, sumOp<scalar>());
    return {vS, vF};
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void cloudReport::injected(scalar mass)
{
    totals_.massInjected += mass;
    ++totals_.nInjected;
}


void cloudReport::left(label patchi, scalar mass)
{
    totals_.massLeft += mass;
    ++totals_.nLeft;
    if (patchi >= 0)
    {
        totals_.massLeftPatch[patchi] += mass;
    }
}


void cloudReport::subStep(const dem::Engine& engine, const label moved)
{
    for (const dem::WallContact& c : engine.wallContacts())
    {
        maxOverlapRatio_ = max(maxOverlapRatio_, c.overlap/c.radius);
    }
    particleSteps_ += double(moved < 0 ? label(engine.ownedCount()) : moved);
    globalSteps_ += double(engine.ownedCount());
    ++nSubStepsAll_;
}


void cloudReport::openErosionFiles(const wallErosion& erosion)
{
    if (!Pstream::master() || !erosion.active())
    {
        return;
    }
    const fileName dir(erosionOutputDir(mesh_.time()));
    totalsFile_.reset(new OFstream(dir/"erosionTotals.dat"));
    OFstream& os = totalsFile_();
    os  << "# time particles massInjected massLeft";
    for (label wi = 0; wi < erosion.nPatches(); ++wi)
    {
        const word& n = erosion.patchName(wi);
        os  << " " << n << ":shearImpactEnergy"
            << " " << n << ":erosionVolumeSIEM"
            << " " << n << ":erosionVolumeFinnie"
            << " " << n << ":wallImpacts";
    }
    os  << nl;

    patchFiles_.setSize(walls_.size());
    for (label wi = 0; wi < walls_.size(); ++wi)
    {
        patchFiles_.set(wi, new OFstream(dir/(walls_.name(wi) + ".dat")));
        OFstream& ps = patchFiles_[wi];
        ps  << "# Erosion of the wall patch " << walls_.name(wi)
            << " at the end of every CFD step (its totals: erosionTotals.dat)"
            << nl
            << "# maxDepth: the deepest face's depth [m] and x y z its centre"
            << " [m] ((0 0 0) while no face has eroded)" << nl
            << "# meanRate over the patch's area, peakRate at its fastest face"
            << " [kg/m2/s], averaged from erosion/rateWindowStart on (zero"
            << " before)" << nl
            << "# Time"
            << " maxDepthSIEM x y z maxDepthFinnie x y z"
            << " meanRateSIEM peakRateSIEM meanRateFinnie peakRateFinnie"
            << nl;
    }
}


void cloudReport::writeErosion
(
    const dem::Engine& engine,
    const wallErosion& erosion
)
{
    if (!erosion.active())
    {
        return;
    }
    List<scalarList> totals(erosion.nPatches(), scalarList(4, Zero));
    forAll(totals, wi)
    {
        const erosion::PatchTotals t = erosion.totals(wi);
        totals[wi][0] = t.shearImpactEnergy;
        totals[wi][1] = t.erosionVolumeSIEM;
        totals[wi][2] = t.erosionVolumeFinnie;
        totals[wi][3] = t.wallImpacts;
        for (scalar& x : totals[wi]) reduce(x, sumOp<scalar>());
    }
    const label nP = returnReduce(label(engine.ownedCount()), sumOp<label>());
    const scalar mIn = returnReduce(totals_.massInjected, sumOp<scalar>());
    const scalar mOut = returnReduce(totals_.massLeft, sumOp<scalar>());
    List<wallErosion::patchExtremes> ext(walls_.size());
    forAll(ext, wi)
    {
        ext[wi] = erosion.extremes(wi);
    }
    if (!Pstream::master() || !totalsFile_.valid())
    {
        return;
    }
    const scalar t = mesh_.time().value();
    OFstream& os = totalsFile_();
    os  << t << " " << nP << " " << mIn << " " << mOut;
    for (const scalarList& tw : totals)
    {
        for (const scalar x : tw) os << " " << x;
    }
    os  << nl;
    os.flush();
    forAll(ext, wi)
    {
        const wallErosion::patchExtremes& e = ext[wi];
        OFstream& ps = patchFiles_[wi];
        ps  << t;
        for (label m = 0; m < 2; ++m)
        {
            ps  << " " << e.depth[m] << " " << e.at[m].x() << " "
                << e.at[m].y() << " " << e.at[m].z();
        }
        for (label m = 0; m < 2; ++m)
        {
            ps  << " " << e.meanRate[m] << " " << e.peakRate[m];
        }
        ps  << nl;
        ps.flush();
    }
}


void cloudReport::logPace(const Time& runTime)
{
    const auto now = std::chrono::steady_clock::now();
    if (paceTime0_ < 0)
    {
        // the first step: the pace is measured from here
        paceWall0_ = now;
        paceTime0_ = runTime.value();
        return;
    }
    scalar wall = std::chrono::duration<double>(now - paceWall0_).count();
    reduce(wall, maxOp<scalar>());
    const scalar done = runTime.value() - paceTime0_;
    if (!(wall > 0) || !(done > 0))
    {
        return;
    }
    const scalar pace = done/wall;
    const scalar left = max(runTime.endTime().value() - runTime.value(), 0);
    Info<< "demCloud: pace " << pace << " s simulated per wall-clock s, end in "
        << left/pace << " s (at the pace of the run so far)" << endl;
}


void cloudReport::logStep
(
    const dem::Engine& engine,
    label nSubSteps,
    scalar h,
    const wallErosion& erosion,
    const particleMigration* migration,
    const fluidCoupling& fluid,
    bool coupled,
    scalar particleCourant
) const
{
    const label nP = returnReduce(label(engine.ownedCount()), sumOp<label>());
    const scalar mIn = returnReduce(totals_.massInjected, sumOp<scalar>());
    const scalar mOut = returnReduce(totals_.massLeft, sumOp<scalar>());
    const scalar ovl = returnReduce(maxOverlapRatio_, maxOp<scalar>());
    Info<< "demCloud: particles " << nP
        << ", sub-steps " << nSubSteps << " x " << h << " s"
        << ", max wall overlap/R " << ovl
        << ", injected " << mIn << " kg, left " << mOut << " kg";
    if (erosion.active())
    {
        const auto v = erodedVolumes(erosion);
        Info<< ", eroded SIEM " << v.first << " m3, Finnie " << v.second << " m3";
    }
    if (migration)
    {
        Info<< ", ghosts "
            << returnReduce(label(engine.ghostCount()), sumOp<label>())
            << ", moved between processors "
            << returnReduce(migration->nMigrated(), sumOp<label>());
    }
    Info<< endl;
    if (coupled)
    {
        Info<< "demCloud: momentum exchange: gas source " << fluid.gasSource()
            << " N, drag on the particles " << fluid.particleDrag() << " N"
            << ", particle Courant number " << particleCourant << endl;
    }
}


void cloudReport::reportBalance
(
    const dem::Engine& engine,
    const particleMigration& migration
) const
{
    // A few numbers per processor (not particle data)
    List<labelList> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = labelList
    ({
        label(engine.ownedCount()), label(engine.ghostCount()),
        migration.nSent(), migration.halo().procs().size(),
        migration.nMigrated(), migration.nRefreshes()
    });
    Pstream::gatherList(all);
    if (Pstream::master())
    {
        Info<< "demCloud: per processor: particles, ghosts held, ghosts sent,"
            << " neighbours, moved out, refreshes" << nl;
        forAll(all, p)
        {
            Info<< "    processor" << p << "  " << all[p][0] << " " << all[p][1]
                << " " << all[p][2] << " " << all[p][3] << " " << all[p][4]
                << " " << all[p][5] << nl;
        }
        Info<< endl;
    }
}


void cloudReport::summaryMigration(const particleMigration& migration) const
{
    auto slowest = [](scalar t) { return returnReduce(t, maxOp<scalar>()); };
    const processorHalo& halo = migration.halo();
    const scalar nSub = max(scalar(nSubStepsAll_), scalar(1));
    const scalar msgs = returnReduce(halo.messagesSent(), sumOp<scalar>());
    const scalar bytes = returnReduce(halo.bytesSent(), sumOp<scalar>());
    Info<< nl << "    processor messages       " << msgs
        << " (" << msgs/nSub << " per sub-step), bytes " << bytes
        << " (" << bytes/nSub << " per sub-step; " << nSubStepsAll_
        << " sub-steps, "
        << returnReduce(migration.nRefreshes(), maxOp<label>())
        << " refreshes)";
    Info<< nl << "    moves between processors "
        << returnReduce(migration.nMigrated(), sumOp<label>())
        << ", of them "
        << returnReduce(migration.nWallMoves(), sumOp<label>())
        << " during a wall contact (which goes on there)";
    Info<< nl << "    strays in the void fraction of a neighbour's cell "
        << returnReduce(migration.nStraysAway(), sumOp<label>())
        << " (at the ends of CFD steps, in up to "
        << returnReduce(migration.nStepsStraysAway(), sumOp<label>())
        << " steps)";
    Info<< nl << "    refreshes " << slowest(migration.timeRefresh())
        << " s, the all-reduce of the refresh decision (with the"
        << " waiting for the slowest processor) "
        << slowest(migration.timeWait()) << " s";
    Info<< nl << "    processor exchanges "
        << slowest(seconds_[int(part::halo)]) << " s (moves, ghost"
        << " lists, and the waiting for the slowest processor; the"
        << " ghosts' motion is in the engine's time)";
    Info<< nl << "    ghosts' motion exchange "
        << slowest(migration.timeGhostMotion()) << " s (every sub-step,"
        << " with the waiting for the neighbours; in the DEM engine's time)";

    // Each processor's own times: where they differ, the faster one waits
    List<scalarList> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = scalarList
    ({
        seconds_[int(part::engine)], seconds_[int(part::forces)],
        seconds_[int(part::locate)], seconds_[int(part::halo)],
        migration.timeGhostMotion(), migration.timeWait()
    });
    Pstream::gatherList(all);
    Info<< nl << "    times by processor (s): DEM engine, fluid forces, cell"
        << " search, processor exchanges, ghosts' motion exchange, all-reduce"
        << " of the refresh decision";
    forAll(all, p)
    {
        Info<< nl << "      processor" << p;
        std::ostringstream row;
        row << std::setprecision(4);
        for (const scalar t : all[p])
        {
            row << " " << t;
        }
        Info<< row.str().c_str();
    }
}


void cloudReport::summary
(
    const dem::Engine& engine,
    const wallErosion& erosion,
    const particleMigration* migration
) const
{
    const label nP = returnReduce(label(engine.ownedCount()), sumOp<label>());
    Info<< nl << "demCloud summary" << nl
        << "    particles in the domain  " << nP << nl
        << "    injected                 "
        << returnReduce(totals_.nInjected, sumOp<label>()) << " ("
        << returnReduce(totals_.massInjected, sumOp<scalar>()) << " kg)" << nl
        << "    left the domain          "
        << returnReduce(totals_.nLeft, sumOp<label>()) << " ("
        << returnReduce(totals_.massLeft, sumOp<scalar>()) << " kg)" << nl;
    forAll(totals_.massLeftPatch, patchi)
    {
        const scalar m =
            returnReduce(totals_.massLeftPatch[patchi], sumOp<scalar>());
        if (m > 0)
        {
            Info<< "        through " << mesh_.boundaryMesh()[patchi].name()
                << "  " << m << " kg" << nl;
        }
    }
    // Work summed over the processors, times of the slowest
    auto slowest = [](scalar t) { return returnReduce(t, maxOp<scalar>()); };
    const scalar steps = returnReduce(particleSteps_, sumOp<scalar>());
    const scalar tAll = slowest
    (
        seconds_[0] + seconds_[1] + seconds_[2] + seconds_[3]
    );
    if (tAll > 0)
    {
        Info<< "    particle-steps           " << steps << " in "
            << tAll << " s (" << steps/tAll << " per s): DEM engine "
            << slowest(seconds_[int(part::engine)])
            << " s, fluid forces and injection "
            << slowest(seconds_[int(part::forces)])
            << " s, cell search " << slowest(seconds_[int(part::locate)]) << " s";
        if (erosion.active())
        {
            // outside the particle-steps' time: filled and written every step
            Info<< ", erosion fields and files "
                << slowest(erosionSeconds_) << " s";
        }
        Info<< nl << "    neighbour lists          "
            << returnReduce(label(engine.neighbourListBuilds()), maxOp<label>())
            << " builds in " << slowest(engine.neighbourListSeconds())
            << " s (in the DEM engine's time)";
        if (migration)
        {
            summaryMigration(*migration);
        }
        Info<< nl;
        const scalar global = returnReduce(globalSteps_, sumOp<scalar>());
        if (global > steps)
        {
            Info<< "    multirate stepping       one global step would have taken "
                << global << " particle-steps, " << global/max(steps, scalar(1))
                << " times as many" << nl;
        }
    }
    if (erosion.active())
    {
        for (label wi = 0; wi < erosion.nPatches(); ++wi)
        {
            const erosion::PatchTotals t = erosion.totals(wi);
            Info<< "    " << erosion.patchName(wi)
                << ": shear impact energy "
                << returnReduce(t.shearImpactEnergy, sumOp<scalar>())
                << " J, erosion volume SIEM "
                << returnReduce(t.erosionVolumeSIEM, sumOp<scalar>())
                << " m3, Finnie "
                << returnReduce(t.erosionVolumeFinnie, sumOp<scalar>())
                << " m3, impacts "
                << returnReduce(t.wallImpacts, sumOp<scalar>()) << nl;
        }
    }
    Info<< endl;
}


// ************************************************************************* //
