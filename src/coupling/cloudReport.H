/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Class
    Foam::cloudReport

Description
    What the cloud tells its user: the mass book-keeping (injected, left,
    per patch), the log line of a CFD step, the erosion of every CFD step in
    postProcessing/demErosion/<startTime>/ (as OpenFOAM's function objects
    write theirs: a restart opens the folder of its own start time):

        erosionTotals.dat   particles, masses in and out, and every wall
                            patch's totals (shear impact energy, SIEM and
                            Finnie volumes, impacts)
        <patch>.dat         the patch's deepest face of each model (depth
                            and centre) and its mean and peak rates

    the per-processor balance at write times, and the summary with the
    timers at the end.

\*---------------------------------------------------------------------------*/

#ifndef cloudReport_H
#define cloudReport_H

#include "fvMesh.H"
#include "OFstream.H"

#include "demWalls.H"
#include "wallErosion.H"
#include "particleMigration.H"
#include "fluidCoupling.H"
#include "dem/Engine.hpp"

#include <array>
#include <chrono>

namespace Foam
{

class cloudReport
{
    //- Wall clock and simulated time at the first logPace (the pace's start)
    std::chrono::steady_clock::time_point paceWall0_;
    scalar paceTime0_ = -1;

public:

    //- Particles and mass in and out (kept in the restart state)
    struct massTotals
    {
        scalar massInjected = 0;
        scalar massLeft = 0;
        label nInjected = 0;
        label nLeft = 0;
        //- Mass that left through each mesh patch
        scalarList massLeftPatch;
    };

    //- The parts of a sub-step whose wall-clock time is kept
    enum class part { forces, engine, locate, halo };

private:

    const fvMesh& mesh_;
    const demWalls& walls_;
    massTotals totals_;
    std::array<scalar, 4> seconds_;
    //- Filling the erosion fields and writing their files, every CFD step
    scalar erosionSeconds_;
    //- Particle-steps and sub-steps (this processor)
    scalar particleSteps_;
    //- What one global DEM step would have taken (every owned particle at
    //  every sub-step)
    scalar globalSteps_;
    label nSubStepsAll_;
    //- Largest wall overlap over the radius in the last CFD step
    scalar maxOverlapRatio_;
    autoPtr<OFstream> totalsFile_;
    //- <patch>.dat of every DEM wall patch (master)
    PtrList<OFstream> patchFiles_;

    //- The summary's lines of a decomposed run
    void summaryMigration(const particleMigration& migration) const;

    //- Erosion volumes (SIEM, Finnie) of all patches, summed over processors
    std::pair<scalar, scalar> erodedVolumes(const wallErosion& erosion) const;

public:

    cloudReport(const fvMesh& mesh, const demWalls& walls);

    massTotals& totals() { return totals_; }
    const massTotals& totals() const { return totals_; }

    // Book-keeping

        void injected(scalar mass);
        void left(label patchi, scalar mass);
        void time(part p, scalar seconds) { seconds_[int(p)] += seconds; }
        void erosionTime(scalar seconds) { erosionSeconds_ += seconds; }
        //- A sub-step done, its wall contacts; moved: the particles that
        //  stepped (multirate; -1: all owned)
        void subStep(const dem::Engine& engine, label moved = -1);
        void beginStep() { maxOverlapRatio_ = 0; }

    // Output

        //- Open the files of postProcessing/demErosion/<startTime>/ (master)
        //  with their headers, when erosion is on
        void openErosionFiles(const wallErosion& erosion);

        //- A line of each erosion file, from the erosion fields as filled at
        //  the end of this CFD step (collective)
        void writeErosion(const dem::Engine& engine, const wallErosion& erosion);

        //- The log lines of a CFD step (collective)
        void logStep
        (
            const dem::Engine& engine,
            label nSubSteps,
            scalar h,
            const wallErosion& erosion,
            const particleMigration* migration,
            const fluidCoupling& fluid,
            bool coupled,
            scalar particleCourant
        ) const;

        //- The run's pace: simulated seconds per wall-clock second since the
        //  first call (the first CFD step), and the wall-clock time to the end
        //  at that pace (collective: the master's clock)
        void logPace(const Time& runTime);

        //- Per-processor particles and halo sizes (collective)
        void reportBalance
        (
            const dem::Engine& engine,
            const particleMigration& migration
        ) const;

        //- Summary at the end of the run (collective)
        void summary
        (
            const dem::Engine& engine,
            const wallErosion& erosion,
            const particleMigration* migration
        ) const;
};

} // End namespace Foam

#endif
