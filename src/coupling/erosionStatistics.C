/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "erosionStatistics.H"
#include "checkedDictionary.H"
#include "wordRes.H"
#include "IOmanip.H"

#include <cmath>
#include <istream>
#include <ostream>

using namespace Foam;
namespace cd = Foam::checkedDictionary;

namespace
{

const char* const quantityNames[3] = {"SIEM", "Finnie", "impacts"};

//- Sum-reduce a list over the processors (every processor gets the sums)
void sumAll(List<scalar>& l)
{
    if (Pstream::parRun())
    {
        Pstream::listCombineGather(l, plusEqOp<scalar>());
        Pstream::listCombineScatter(l);
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

erosionStatistics::erosionStatistics
(
    const dictionary& dict,
    const fvMesh& mesh,
    const demWalls& walls,
    const erosion::ErosionAccumulator& acc,
    const std::vector<erosion::WallMaterial>& wallMaterials
)
:
    mesh_(mesh),
    walls_(walls),
    acc_(acc),
    minBatches_(10),
    confidence_(0.95),
    batchLength_(0),
    nChannels_(0)
{
    cd::checkKeywords
    (
        dict, {"batches", "confidence", "batchLength", "regions", "stopAt"}
    );
    minBatches_ =
        dict.found("batches") ? cd::getLabel(dict, "batches", 2, 1000) : 10;
    confidence_ =
        cd::getScalar(dict, "confidence", cd::open(0, 1), 0.95);
    batchLength_ = cd::getScalar(dict, "batchLength", cd::positive(), 0);

    const label nW = walls.size();
    for (label wi = 0; wi < nW; ++wi)
    {
        density_.push_back(wallMaterials[walls.wall(wi).wallMaterial].density);
        double a = 0;
        for (label f = 0; f < walls.nLocalFaces(wi); ++f)
        {
            a += walls.faceAreas(wi)[f];
        }
        patchArea_.push_back(returnReduce(a, sumOp<scalar>()));
    }
    nChannels_ = 3*std::size_t(nW);

    wordList names;
    for (label wi = 0; wi < nW; ++wi)
    {
        names.append(walls.name(wi));
    }
    if (dict.found("regions"))
    {
        const dictionary& rd = cd::subDict(dict, "regions");
        for (const entry& e : rd)
        {
            if (!e.isDict())
            {
                FatalIOErrorInFunction(rd)
                    << "erosion/statistics/regions: '" << e.keyword()
                    << "' must be a dictionary with type peak or faceZone"
                    << exit(FatalIOError);
            }
            const dictionary& d = e.dict();
            region r;
            r.name = e.keyword();
            if (names.found(r.name))
            {
                FatalIOErrorInFunction(d)
                    << "erosion/statistics/regions: '" << r.name
                    << "' is the name of a wall patch; give the region"
                    << " another name" << exit(FatalIOError);
            }
            const word type = cd::getChoice(d, "type", {"peak", "faceZone"});
            r.peak = type == "peak";
            if (r.peak)
            {
                cd::checkKeywords(d, {"type", "patches", "share", "model"});
                r.share = cd::getScalar(d, "share", cd::openClosed(0, 1));
                r.model =
                    cd::getChoice(d, "model", {"SIEM", "Finnie"}, "SIEM")
                 == "SIEM" ? 0 : 1;
                const wordRes patches(d.get<wordRes>("patches"));
                r.channel = nChannels_;
                for (label wi = 0; wi < nW; ++wi)
                {
                    if (!patches.match(walls.name(wi)))
                    {
                        continue;
                    }
                    for (label f = 0; f < walls.nLocalFaces(wi); ++f)
                    {
                        r.faces.emplace_back(wi, f);
                    }
                }
                if (returnReduce(label(r.faces.size()), sumOp<label>()) == 0)
                {
                    FatalIOErrorInFunction(d)
                        << "erosion/statistics/regions/" << r.name
                        << "/patches: no DEM wall patch matches "
                        << patches << "; the DEM walls are " << names
                        << exit(FatalIOError);
                }
                nChannels_ += 3*r.faces.size();
            }
            else
            {
                cd::checkKeywords(d, {"type", "zone"});
                const word zone(d.get<word>("zone"));
                const label zi = mesh.faceZones().findZoneID(zone);
                if (zi < 0)
                {
                    FatalIOErrorInFunction(d)
                        << "erosion/statistics/regions/" << r.name
                        << "/zone: no faceZone '" << zone << "' in the mesh;"
                        << " its faceZones are " << mesh.faceZones().names()
                        << exit(FatalIOError);
                }
                const polyBoundaryMesh& bm = mesh.boundaryMesh();
                for (const label f : mesh.faceZones()[zi])
                {
                    const label patchi = bm.whichPatch(f);
                    const label wi = patchi < 0 ? -1 : walls.engineOf(patchi);
                    if (wi >= 0)
                    {
                        r.faces.emplace_back(wi, f - bm[patchi].start());
                    }
                }
                if (returnReduce(label(r.faces.size()), sumOp<label>()) == 0)
                {
                    FatalIOErrorInFunction(d)
                        << "erosion/statistics/regions/" << r.name
                        << ": the faceZone '" << zone << "' holds no face of"
                        << " a DEM wall patch " << names << exit(FatalIOError);
                }
                r.channel = nChannels_;
                nChannels_ += 3;
            }
            regions_.push_back(r);
        }
    }

    if (dict.found("stopAt"))
    {
        const dictionary& sd = cd::subDict(dict, "stopAt");
        cd::checkKeywords(sd, {"quantity", "relativeHalfWidth"});
        wordList allowed;
        for (const word& n : names)
        {
            for (const char* q : quantityNames) allowed.append(n + "." + q);
        }
        for (const region& r : regions_)
        {
            for (const char* q : quantityNames) allowed.append(r.name + "." + q);
        }
        stopQuantity_ = cd::getChoice(sd, "quantity", allowed);
        stopRelative_ =
            cd::getScalar(sd, "relativeHalfWidth", cd::open(0, 1));
        stopRule_ = true;
    }
}


erosionStatistics::~erosionStatistics() = default;


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::vector<double> erosionStatistics::sample(const processorHalo* halo) const
{
    const label nW = walls_.size();
    List<std::vector<std::vector<double>>> vals(3);
    for (label q = 0; q < 3; ++q)
    {
        vals[q].resize(nW);
    }
    for (label wi = 0; wi < nW; ++wi)
    {
        vals[0][wi] = acc_.erosionVolumeSIEM(int(wi));
        vals[1][wi] = acc_.erosionVolumeFinnie(int(wi));
        vals[2][wi] = acc_.wallImpacts(int(wi));
    }
    if (halo)
    {
        walls_.addRemote(vals, *halo);
    }
    std::vector<double> ch(nChannels_, 0.0);
    for (label wi = 0; wi < nW; ++wi)
    {
        for (label q = 0; q < 3; ++q)
        {
            double s = 0;
            for (label f = 0; f < walls_.nLocalFaces(wi); ++f)
            {
                s += vals[q][wi][f];
            }
            ch[3*wi + q] = s;
        }
    }
    for (const region& r : regions_)
    {
        for (std::size_t k = 0; k < r.faces.size(); ++k)
        {
            const auto& [wi, f] = r.faces[k];
            for (label q = 0; q < 3; ++q)
            {
                if (r.peak)
                {
                    ch[r.channel + 3*k + q] = vals[q][wi][f];
                }
                else
                {
                    // a zone's erosion as mass: it may span wall materials
                    ch[r.channel + q] += (q < 2 ? density_[wi] : 1.0)*vals[q][wi][f];
                }
            }
        }
    }
    return ch;
}


void erosionStatistics::openFile()
{
    if (!Pstream::master() || file_.valid())
    {
        return;
    }
    // named by the run's start time, as OpenFOAM's function objects do
    const Time& rt = mesh_.time();
    const fileName dir
    (
        rt.globalPath()/"postProcessing"/"erosionStatistics"
       /rt.timeName(rt.startTime().value())
    );
    mkDir(dir);
    file_.reset(new OFstream(dir/"erosionStatistics.dat"));
    OFstream& os = file_();
    os.precision(10);
    os  << "# Erosion rates by batch means (doc/physics.md 3.5), "
        << 100*confidence_ << " % intervals: mean and half-width;" << nl
        << "# SIEM and Finnie in kg/m2/s (over the area), impacts in 1/s"
        << nl << "# Time batches batchLength";
    for (label wi = 0; wi < walls_.size(); ++wi)
    {
        for (const char* q : quantityNames)
        {
            os << ' ' << walls_.name(wi) << '.' << q << ' '
               << walls_.name(wi) << '.' << q << ".halfWidth";
        }
    }
    for (const region& r : regions_)
    {
        for (const char* q : quantityNames)
        {
            os << ' ' << r.name << '.' << q << ' ' << r.name << '.' << q
               << ".halfWidth";
        }
        if (r.peak)
        {
            os << ' ' << r.name << ".area";
        }
    }
    os << endl;
}


void erosionStatistics::begin
(
    scalar t, scalar dtCfd, const processorHalo* halo
)
{
    const scalar length = batchLength_ > 0 ? batchLength_ : dtCfd;
    series_.reset
    (
        new erosion::BatchSeries(t, length, int(minBatches_), nChannels_)
    );
    series_->setBaseline(sample(halo));
    Info<< "demCloud: erosion statistics from t = " << t << " s on, batches"
        << " of " << length << " s at first, " << minBatches_ << " to "
        << 2*minBatches_ << " of them" << endl;
}


std::vector<erosionStatistics::result> erosionStatistics::results() const
{
    std::vector<result> out;
    const erosion::BatchSeries& s = *series_;
    const std::vector<double> dt = s.durations();
    const std::size_t nB = dt.size();
    const label nW = walls_.size();

    // The batch increments of every quantity, this processor's share, in one
    // list for one reduction: per patch, then per region, 3 quantities each
    std::vector<std::pair<std::string, label>> names;   // name, quantity
    for (label wi = 0; wi < nW; ++wi)
    {
        for (label q = 0; q < 3; ++q) names.emplace_back(walls_.name(wi), q);
    }
    for (const region& r : regions_)
    {
        for (label q = 0; q < 3; ++q) names.emplace_back(r.name, q);
    }
    List<scalar> inc(label(names.size()*nB), Zero);
    List<scalar> area(label(regions_.size()), Zero);
    auto put = [&](std::size_t qi, const std::vector<double>& v)
    {
        for (std::size_t b = 0; b < nB; ++b) inc[label(qi*nB + b)] += v[b];
    };
    for (label wi = 0; wi < nW; ++wi)
    {
        for (label q = 0; q < 3; ++q)
        {
            put(3*wi + q, s.increments({std::size_t(3*wi + q)}, {1.0}));
        }
    }

    // The peak regions' faces: those at least share of the highest face's
    // erosion [kg/m2] over the window
    std::vector<std::vector<char>> inPeak(regions_.size());
    for (std::size_t ri = 0; ri < regions_.size(); ++ri)
    {
        const region& r = regions_[ri];
        if (!r.peak) continue;
        std::vector<double> e(r.faces.size());
        scalar top = 0;
        for (std::size_t k = 0; k < r.faces.size(); ++k)
        {
            const auto& [wi, f] = r.faces[k];
            e[k] = density_[wi]*s.total(r.channel + 3*k + r.model)
                  /walls_.faceAreas(wi)[f];
            top = max(top, e[k]);
        }
        reduce(top, maxOp<scalar>());
        inPeak[ri].assign(r.faces.size(), 0);
        for (std::size_t k = 0; k < r.faces.size(); ++k)
        {
            inPeak[ri][k] = top > 0 && e[k] >= r.share*top;
        }
    }
    for (std::size_t ri = 0; ri < regions_.size(); ++ri)
    {
        const region& r = regions_[ri];
        for (std::size_t k = 0; k < r.faces.size(); ++k)
        {
            if (r.peak && !inPeak[ri][k]) continue;
            const auto& [wi, f] = r.faces[k];
            area[label(ri)] += walls_.faceAreas(wi)[f];
        }
        if (!r.peak)
        {
            // a zone's faces are fixed: its 3 channels, the erosion as mass
            for (label q = 0; q < 3; ++q)
            {
                put(3*(nW + ri) + q, s.increments({r.channel + q}, {1.0}));
            }
            continue;
        }
        for (label q = 0; q < 3; ++q)
        {
            std::vector<std::size_t> ch;
            std::vector<double> w;
            for (std::size_t k = 0; k < r.faces.size(); ++k)
            {
                if (!inPeak[ri][k]) continue;
                ch.push_back(r.channel + 3*k + q);
                w.push_back(q < 2 ? density_[r.faces[k].first] : 1.0);
            }
            put(3*(nW + ri) + q, s.increments(ch, w));
        }
    }
    sumAll(inc);
    sumAll(area);

    for (std::size_t qi = 0; qi < names.size(); ++qi)
    {
        const label q = names[qi].second;
        const bool onPatch = qi < std::size_t(3*nW);
        double scale = 1;   // mass/area for the erosion, the count for impacts
        if (q < 2)
        {
            const double a =
                onPatch ? patchArea_[qi/3] : area[label(qi/3 - nW)];
            scale = (onPatch ? density_[qi/3] : 1.0)/(a > 0 ? a : 1.0);
        }
        std::vector<double> v(nB);
        for (std::size_t b = 0; b < nB; ++b) v[b] = scale*inc[label(qi*nB + b)];
        out.push_back
        (
            result
            {
                names[qi].first + "." + quantityNames[q],
                q < 2 ? "kg/m2/s" : "1/s",
                erosion::batchMeans(v, dt, confidence_)
            }
        );
    }
    // the peak regions' areas, for the file
    for (std::size_t ri = 0; ri < regions_.size(); ++ri)
    {
        if (regions_[ri].peak)
        {
            erosion::RateInterval a;
            a.mean = area[label(ri)];
            a.halfWidth = 0;
            out.push_back(result{regions_[ri].name + ".area", "m2", a});
        }
    }
    return out;
}


bool erosionStatistics::update(scalar t, const processorHalo* halo)
{
    if (!series_ || !series_->due(t))
    {
        return false;
    }
    series_->add(t, sample(halo));
    const std::vector<result> res = results();

    openFile();
    if (file_.valid())
    {
        OFstream& os = file_();
        os  << t << ' ' << series_->nBatches() << ' '
            << series_->batchLength();
        // in the header's order: per quantity mean and half-width; a peak
        // region's area after its three quantities
        std::size_t areaAt = 3*std::size_t(walls_.size()) + 3*regions_.size();
        std::size_t ri = 0;
        for (std::size_t i = 0; i < 3*std::size_t(walls_.size()); ++i)
        {
            os << ' ' << res[i].interval.mean << ' ' << res[i].interval.halfWidth;
        }
        for (const region& r : regions_)
        {
            for (std::size_t q = 0; q < 3; ++q)
            {
                const result& x = res[3*(walls_.size() + ri) + q];
                os << ' ' << x.interval.mean << ' ' << x.interval.halfWidth;
            }
            if (r.peak)
            {
                os << ' ' << res[areaAt++].interval.mean;
            }
            ++ri;
        }
        os << endl;
    }

    if (!stopRule_ || series_->nBatches() < minBatches_)
    {
        return false;
    }
    for (const result& r : res)
    {
        if (r.name == stopQuantity_)
        {
            const scalar rel = r.interval.relativeHalfWidth();
            if (rel <= stopRelative_)
            {
                Info<< "demCloud: erosion/statistics/stopAt: " << r.name
                    << " = " << r.interval.mean << " +- "
                    << r.interval.halfWidth << " " << r.unit.c_str() << " ("
                    << 100*confidence_ << " %), relative half-width " << rel
                    << " <= " << stopRelative_ << " after "
                    << t - series_->start() << " s: the run ends at t = "
                    << t << " s" << endl;
                return true;
            }
        }
    }
    return false;
}


void erosionStatistics::report() const
{
    if (!series_ || series_->nBatches() < 1)
    {
        return;
    }
    const std::vector<result> res = results();
    Info<< "demCloud: erosion statistics, t = " << series_->start() << " to "
        << series_->times().back() << " s, " << series_->nBatches()
        << " batches, " << 100*confidence_ << " % intervals:" << nl;
    for (const result& r : res)
    {
        if (r.unit == "m2")
        {
            Info<< "    " << r.name.c_str() << " " << r.interval.mean << " m2"
                << nl;
            continue;
        }
        Info<< "    " << r.name.c_str() << " " << r.interval.mean << " +- "
            << r.interval.halfWidth << " " << r.unit.c_str() << " ("
            << 100*r.interval.relativeHalfWidth() << " %)" << nl;
    }
    Info<< endl;
}


bool erosionStatistics::regionOnPatch(const std::string& name, label wi) const
{
    for (const region& r : regions_)
    {
        if (name.rfind(r.name + ".", 0) != 0)
        {
            continue;
        }
        // a region on several patches counts for each (the faces are
        // those of this processor: all processors agree once reduced)
        bool on = false;
        for (const auto& f : r.faces)
        {
            on = on || f.first == wi;
        }
        return returnReduce(on, orOp<bool>());
    }
    return false;
}


void erosionStatistics::writeState(std::ostream& os) const
{
    os << "erosionStatistics " << (series_ ? 1 : 0) << '\n';
    if (series_)
    {
        series_->writeState(os);
    }
}


void erosionStatistics::readState(std::istream& is)
{
    // A state written without statistics (they were switched on for the
    // restart): they begin afresh at the restart time
    const std::streampos at = is.tellg();
    std::string tag;
    int has = 0;
    if (!(is >> tag >> has) || tag != "erosionStatistics")
    {
        is.clear();
        is.seekg(at);
        Info<< "demCloud: the restart state holds no erosion statistics: they"
            << " begin afresh" << endl;
        return;
    }
    if (has)
    {
        series_.reset
        (
            new erosion::BatchSeries(0, 1, int(minBatches_), nChannels_)
        );
        series_->readState(is);
    }
}


// ************************************************************************* //
