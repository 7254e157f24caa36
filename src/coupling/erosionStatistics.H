/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Class
    Foam::erosionStatistics

Description
    Confidence intervals of the erosion rates by batch means (doc/physics.md
    3.5), from erosion/statistics in constant/demProperties: the averaging
    window of the rates (from erosion/rateWindowStart) is cut into batches
    (between n and 2n of them, doubling in length as the window grows), and
    the batch rates give each quantity's mean and its confidence interval:

        <patch or region>.SIEM, .Finnie   erosion rate over the area [kg/m2/s]
        <patch or region>.impacts         impacts per second [1/s]

    for every DEM wall patch and every region: a faceZone, or the faces of
    some patches whose erosion (of one model, over the window so far) is at
    least a share of the highest face's ("peak" regions, chosen anew at each
    evaluation from the same data, so that their rate leans high by the
    selection: a faceZone has no such bias). One line per batch goes to
    postProcessing/erosionStatistics/<startTime>/erosionStatistics.dat; the
    log gets the table at every write time. The optional stop rule ends the
    run (writing the time) once a quantity's relative half-width falls below
    a given fraction, with at least n batches.

    In a decomposed run every processor keeps its own faces (with the
    erosion that its neighbours collected on them) and the sums are reduced;
    every processor reaches the same decision.

\*---------------------------------------------------------------------------*/

#ifndef erosionStatistics_H
#define erosionStatistics_H

#include "fvMesh.H"
#include "OFstream.H"

#include "demWalls.H"
#include "processorHalo.H"
#include "erosion/BatchMeans.hpp"
#include "erosion/ErosionAccumulator.hpp"
#include "erosion/WallMaterial.hpp"

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace Foam
{

class erosionStatistics
{
public:

    //- One reported quantity's interval
    struct result
    {
        std::string name;
        std::string unit;
        erosion::RateInterval interval;
    };

private:

    //- A region's faces: (engine patch, local face) and, for a peak region,
    //  the first of its per-face channels
    struct region
    {
        word name;
        bool peak = false;
        //- peak: the model its faces are ranked by (0 SIEM, 1 Finnie)
        label model = 0;
        scalar share = 1;
        std::vector<std::pair<label, label>> faces;
        //- zone: its 3 channels; peak: 3 per face from here
        std::size_t channel = 0;
    };

    const fvMesh& mesh_;
    const demWalls& walls_;
    const erosion::ErosionAccumulator& acc_;

    label minBatches_;
    scalar confidence_;
    scalar batchLength_;
    //- Wall density of each engine patch [kg/m3]
    std::vector<double> density_;
    //- Global area of each engine patch [m2]
    std::vector<double> patchArea_;
    std::vector<region> regions_;
    std::size_t nChannels_;

    bool stopRule_ = false;
    word stopQuantity_;
    scalar stopRelative_ = 0;

    std::unique_ptr<erosion::BatchSeries> series_;
    autoPtr<OFstream> file_;

    //- The cumulative channels of this processor now (collective: the
    //  neighbours' erosion on our faces is added)
    std::vector<double> sample(const processorHalo* halo) const;

    void openFile();

public:

    //- From erosion/statistics (dict), for the accumulator's patches
    erosionStatistics
    (
        const dictionary& dict,
        const fvMesh& mesh,
        const demWalls& walls,
        const erosion::ErosionAccumulator& acc,
        const std::vector<erosion::WallMaterial>& wallMaterials
    );

    ~erosionStatistics();

    //- The window begins at time t: the baseline (collective)
    void begin(scalar t, scalar dtCfd, const processorHalo* halo);

    //- At the end of a CFD step at time t, once begun: close a batch when
    //  one is due, write its line. Returns true when the stop rule is met
    //  (collective, the same on every processor)
    bool update(scalar t, const processorHalo* halo);

    //- Every quantity's interval now (collective)
    std::vector<result> results() const;

    //- The table in the log (collective)
    void report() const;

    bool begun() const { return bool(series_); }

    //- Whether quantity name ("<region>.<quantity>") is of a peak region
    //  on engine patch wi
    bool regionOnPatch(const std::string& name, label wi) const;

    //- Restart state
    void writeState(std::ostream& os) const;
    void readState(std::istream& is);
};

} // End namespace Foam

#endif
