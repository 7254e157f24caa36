/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "wallErosion.H"
#include "calculatedFvPatchFields.H"
#include "checkedDictionary.H"

using namespace Foam;

namespace
{

//- A time within this relative round-off below rateWindowStart reaches it
constexpr scalar windowStartRoundOff = 1e-12;

} // End anonymous namespace


const std::vector<wallErosion::fieldSpec>& wallErosion::fieldSpecs()
{
    using acc = erosion::ErosionAccumulator;
    const dimensionSet rate(dimMass/dimArea/dimTime);
    static const std::vector<fieldSpec> specs
    {
        {"shearImpactEnergy", dimEnergy, false,
            [](const acc& a, int w, scalar) { return a.shearImpactEnergy(w); }},
        {"erosionVolumeSIEM", dimVolume, false,
            [](const acc& a, int w, scalar) { return a.erosionVolumeSIEM(w); }},
        {"erosionDepthSIEM", dimLength, false,
            [](const acc& a, int w, scalar) { return a.erosionDepthSIEM(w); }},
        {"erosionVolumeFinnie", dimVolume, false,
            [](const acc& a, int w, scalar) { return a.erosionVolumeFinnie(w); }},
        {"erosionDepthFinnie", dimLength, false,
            [](const acc& a, int w, scalar) { return a.erosionDepthFinnie(w); }},
        {"wallImpacts", dimless, false,
            [](const acc& a, int w, scalar) { return a.wallImpacts(w); }},
        {"erosionRateSIEM", rate, true,
            [](const acc& a, int w, scalar t) { return a.erosionRateSIEM(w, t); }},
        {"erosionRateFinnie", rate, true,
            [](const acc& a, int w, scalar t) { return a.erosionRateFinnie(w, t); }}
    };
    return specs;
}


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

wallErosion::wallErosion
(
    const fvMesh& mesh,
    const demSettings& settings,
    const demWalls& walls,
    dem::Engine& engine
)
:
    mesh_(mesh),
    walls_(walls),
    rateWindowStart_(settings.erosionSettings().rateWindowStart)
{
    const demSettings::erosion& es = settings.erosionSettings();
    if (!es.any())
    {
        return;   // no erosion asked for: no observer, no fields
    }

    const label nP = settings.particleMaterials().size();
    std::vector<erosion::PatchSpec> patches;
    erosion::FrictionTable mu(int(nP), int(walls.size()), 0.0);
    for (label wi = 0; wi < walls.size(); ++wi)
    {
        const demSettings::wall& w = walls.wall(wi);
        patches.push_back
        (
            erosion::PatchSpec
            {
                walls.name(wi), walls.faceAreas(wi), int(w.wallMaterial)
            }
        );
        for (label pm = 0; pm < nP; ++pm)
        {
            mu.set(int(pm), int(wi), settings.friction(pm, w.engineMaterial));
        }
    }
    accumulator_.reset
    (
        new erosion::ErosionAccumulator
        (
            patches, settings.wallErosion(), mu,
            es.models
        )
    );
    const auto& matIndex = engine.materialIndex();
    accumulator_->setParticleMaterial
    (
        [&matIndex](const dem::WallContact& c)
        {
            return int(matIndex[c.particle]);
        }
    );
    engine.addObserver(accumulator_.get());

    const dictionary& ed = settings.dict().subDict("erosion");
    if (ed.found("statistics"))
    {
        statistics_.reset
        (
            new erosionStatistics
            (
                checkedDictionary::subDict(ed, "statistics"), mesh, walls,
                *accumulator_, settings.wallErosion()
            )
        );
    }

    const std::vector<fieldSpec>& specs = fieldSpecs();
    fields_.setSize(label(specs.size()));
    forAll(fields_, i)
    {
        fields_.set
        (
            i,
            new volScalarField
            (
                IOobject
                (
                    specs[i].name,
                    mesh.time().timeName(),
                    mesh,
                    IOobject::NO_READ,
                    IOobject::AUTO_WRITE
                ),
                mesh,
                dimensionedScalar(specs[i].dims, Zero),
                calculatedFvPatchScalarField::typeName
            )
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

erosion::PatchTotals wallErosion::totals(label wi) const
{
    return accumulator_->totals(int(wi));
}


void wallErosion::updateFields(scalar t, const processorHalo* halo)
{
    if (!accumulator_)
    {
        return;
    }
    // vals[field][wall patch]: this processor's faces, then the neighbours'
    // faces held here; the rates are zero until the window has begun
    const std::vector<fieldSpec>& specs = fieldSpecs();
    const bool inWindow =
        accumulator_->rateWindowStarted()
     && t > accumulator_->rateWindowStart();
    List<std::vector<std::vector<double>>> vals(fields_.size());
    forAll(fields_, fi)
    {
        vals[fi].resize(walls_.size());
        for (label wi = 0; wi < walls_.size(); ++wi)
        {
            vals[fi][wi] =
                specs[fi].rate && !inWindow
              ? std::vector<double>(accumulator_->nFaces(int(wi)), 0.0)
              : specs[fi].values(*accumulator_, int(wi), t);
        }
    }
    if (halo)
    {
        walls_.addRemote(vals, *halo);
    }
    forAll(fields_, fi)
    {
        volScalarField& f = fields_[fi];
        f.primitiveFieldRef() = Zero;
        volScalarField::Boundary& bf = f.boundaryFieldRef();
        forAll(bf, patchi)
        {
            bf[patchi] = Zero;
        }
        for (label wi = 0; wi < walls_.size(); ++wi)
        {
            fvPatchScalarField& pf = bf[walls_.patches()[wi]];
            forAll(pf, facei)
            {
                pf[facei] = vals[fi][wi][facei];
            }
        }
    }
}


void wallErosion::startRateWindowIfDue(scalar t, const processorHalo* halo)
{
    // The baseline of the rates is the erosion at the window's start: taken
    // at the first time t >= rateWindowStart (the end of the CFD step that
    // reaches it), which is then the window's start
    if
    (
        accumulator_
     && !accumulator_->rateWindowStarted()
     && t >= rateWindowStart_*(1 - windowStartRoundOff)
    )
    {
        accumulator_->startRateWindow(t);
        Info<< "demCloud: erosion rates averaged from t = " << t << " s on"
            << endl;
        if (statistics_)
        {
            statistics_->begin(t, mesh_.time().deltaTValue(), halo);
        }
    }
}


bool wallErosion::updateStatistics(scalar t, const processorHalo* halo)
{
    if (!statistics_ || !accumulator_->rateWindowStarted())
    {
        return false;
    }
    if (!statistics_->begun())
    {
        // a restart from a state without them
        statistics_->begin(t, mesh_.time().deltaTValue(), halo);
        return false;
    }
    return statistics_->update(t, halo);
}


void wallErosion::reportStatistics() const
{
    if (statistics_)
    {
        statistics_->report();
    }
}


void wallErosion::writeState(std::ostream& os) const
{
    if (accumulator_)
    {
        accumulator_->writeState(os);
        if (statistics_)
        {
            statistics_->writeState(os);
        }
    }
}


void wallErosion::readState(std::istream& is)
{
    if (accumulator_)
    {
        accumulator_->readState(is);
        if (statistics_)
        {
            statistics_->readState(is);
        }
    }
}


// ************************************************************************* //
