/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "demCloud.H"
#include "checkedDictionary.H"
#include "contactModel.H"
#include "wallPolyPatch.H"
#include "interpolation.H"
#include "mathematicalConstants.H"
#include "IFstream.H"
#include "FlatOutput.H"
#include "passiveParticleCloud.H"
#include "interpolationCellPoint.H"
#include "tetIndices.H"
#include "IOField.H"
#include "processorPolyPatch.H"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <cstring>
#include <map>
#include <unordered_map>
#include <sstream>

using namespace Foam;
namespace cd = Foam::checkedDictionary;

namespace
{

constexpr scalar pi = constant::mathematical::pi;

//- Where a particle whose gas velocity is still to be interpolated was
//  interpolated: far enough for any distance test, small enough to square
const point notInterpolated(1e100, 1e100, 1e100);

dem::Vec3 toEigen(const vector& v)
{
    return dem::Vec3(v.x(), v.y(), v.z());
}

vector toFoam(const dem::Vec3& v)
{
    return vector(v.x(), v.y(), v.z());
}

//- Engine settings from the timeStep and coupling sub-dictionaries of
//  demProperties
dem::EngineSettings engineSettings(const dictionary& dict)
{
    dem::EngineSettings s;
    // The coupling keeps per-particle arrays aligned with the engine's
    s.sortParticles = false;
    // Particle collisions: on with four-way coupling unless switched off
    // (the keywords are checked where the coupling dictionary is read)
    if (dict.isDict("coupling"))
    {
        const dictionary& c = dict.subDict("coupling");
        const word mode = c.getOrDefault<word>("mode", "fourWay");
        s.particleCollisions =
            c.getOrDefault<bool>("particleCollisions", mode == "fourWay");
    }
    if (dict.isDict("timeStep"))
    {
        const dictionary& ts = dict.subDict("timeStep");
        cd::checkKeywords
        (
            ts,
            {
                "deltaT", "rayleighFraction", "stepsPerContact", "impactSpeed",
                "maxOverlap", "skin", "onViolation"
            }
        );
        s.timeStep.rayleighFraction =
            cd::getScalar(ts, "rayleighFraction", cd::openClosed(0, 1), 0.2);
        s.timeStep.stepsPerContact = int
        (
            ts.found("stepsPerContact")
          ? cd::getLabel(ts, "stepsPerContact", 1, 100000)
          : 20
        );
        s.timeStep.impactSpeed =
            cd::getScalar(ts, "impactSpeed", cd::nonNegative(), 0);
        s.maxOverlapRatio =
            cd::getScalar(ts, "maxOverlap", cd::open(0, 1), 0.1);
        s.skin = cd::getScalar(ts, "skin", cd::nonNegative(), 0);
        s.timeStep.warnOnly =
            cd::getChoice(ts, "onViolation", {"stop", "warn"}, "stop") == "warn";
    }
    return s;
}

//- "a-b" or "b-a" entry of the interactions dictionary
const dictionary* pairDict
(
    const dictionary& interactions, const word& a, const word& b
)
{
    const word ab = a + "-" + b;
    const word ba = b + "-" + a;
    if (interactions.isDict(ab)) return &interactions.subDict(ab);
    if (interactions.isDict(ba)) return &interactions.subDict(ba);
    return nullptr;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

demCloud::demCloud
(
    const volVectorField& U,
    const volScalarField& p,
    volScalarField& alphac,
    const dimensionedVector& g,
    scalar rhoF,
    scalar muF
)
:
    mesh_(U.mesh()),
    U_(U),
    p_(p),
    alphac_(alphac),
    g_(g),
    rhoF_(rhoF),
    muF_(muF),
    dict_
    (
        IOobject
        (
            "demProperties",
            U.mesh().time().constant(),
            U.mesh(),
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    coupling_(couplingMode::fourWay),
    formulation_(couplingFormulation::A),
    collisions_(true),
    drag_(dragModel::New("SchillerNaumann", dictionary::null)),
    pressureGradientForce_(true),
    alphaMin_(0.3),
    interpScheme_("cellPoint"),
    interpUpdate_(0.05),
    smoothingLength_(0),
    dtDemRequested_(0),
    dtSafety_(1),
    logInterval_(1),
    engine_(engineSettings(dict_)),
    search_(U.mesh()),
    rateWindowStart_(0),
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
    massInjected_(0),
    massLeft_(0),
    nInjected_(0),
    nLeft_(0),
    massLeftPatch_(U.mesh().boundaryMesh().size(), Zero),
    maxOverlapRatio_(0),
    nSubSteps_(0),
    gasSource_(Zero),
    particleDrag_(Zero),
    timeForces_(0),
    timeEngine_(0),
    timeLocate_(0),
    particleSteps_(0)
{
    refreshWanted_ = false;
    ghostsValid_ = false;
    nStrays_ = 0;
    skin_ = 0;
    nMigrated_ = 0;
    nRefreshes_ = 0;
    nSubStepsAll_ = 0;
    nWallMoves_ = 0;
    timeRefresh_ = 0;
    timeWait_ = 0;
    timeHalo_ = 0;

    cd::checkKeywords
    (
        dict_,
        {
            "particleMaterials", "wallMaterials", "walls", "interactions",
            "injection", "coupling", "erosion", "timeStep", "logInterval"
        }
    );
    collisions_ = engine_.settings().particleCollisions;
    logInterval_ =
        dict_.found("logInterval")
      ? cd::getLabel(dict_, "logInterval", 1, labelMax)
      : 1;

    // Coupling
    if (dict_.isDict("coupling"))
    {
        const dictionary& c = dict_.subDict("coupling");
        // The law first: a misspelt name is reported as such (not as an
        // unknown <name>Coeffs keyword)
        const word dragName = c.getOrDefault<word>("drag", "SchillerNaumann");
        drag_ = dragModel::New(dragName, c);
        cd::checkKeywords
        (
            c,
            {
                "mode", "formulation", "particleCollisions", "drag",
                dragName + "Coeffs",
                "pressureGradientForce", "alphaMin", "interpolation",
                "interpolationUpdate", "smoothingLength"
            }
        );
        const word mode = cd::getChoice
        (
            c, "mode", {"oneWay", "twoWay", "fourWay"}, "fourWay"
        );
        coupling_ =
            mode == "oneWay" ? couplingMode::oneWay
          : mode == "twoWay" ? couplingMode::twoWay
          : couplingMode::fourWay;
        formulation_ =
            cd::getChoice(c, "formulation", {"A", "B"}, "A") == "B"
          ? couplingFormulation::B
          : couplingFormulation::A;
        pressureGradientForce_ =
            c.getOrDefault<bool>("pressureGradientForce", true);
        alphaMin_ = cd::getScalar(c, "alphaMin", cd::open(0, 1), 0.3);
        interpScheme_ = cd::getChoice
        (
            c, "interpolation", {"cellPoint", "cell"}, "cellPoint"
        );
        interpUpdate_ =
            cd::getScalar(c, "interpolationUpdate", cd::nonNegative(), 0.05);
        smoothingLength_ =
            cd::getScalar(c, "smoothingLength", cd::nonNegative(), 0);
    }
    cellSize_ = cbrt(mesh_.V().field());

    if (dict_.isDict("timeStep"))
    {
        const dictionary& ts = dict_.subDict("timeStep");
        if (ts.found("deltaT"))
        {
            ITstream& is = ts.lookup("deltaT");
            const token t(is);
            if (!(t.isWord() && t.wordToken() == "auto"))
            {
                dtDemRequested_ = cd::getScalar(ts, "deltaT", cd::positive());
            }
        }
    }

    const dimensionedVector gDem(g);
    engine_.setGravity(toEigen(gDem.value()));
    engine_.setWarningHandler
    (
        [](const std::string& msg) { WarningInFunction << msg.c_str() << endl; }
    );

    try
    {
        readMaterials();
        readInjectors();
        createWalls();
        createErosion();
        const bool restarted = isFile(stateFile(mesh_.time().timeName()));
        readState();
        if (!restarted)
        {
            // Ids: the particles of positions files in file order, then each
            // processor's own sequence (unique over the processors)
            label first = 0;
            forAll(injectors_, i)
            {
                auto* pi = dynamic_cast<positionsInjector*>(&injectors_[i]);
                if (pi)
                {
                    pi->setFirstId(first);
                    first += pi->size();
                }
            }
            engine_.setIdSequence
            (
                first + Pstream::myProcNo(), max(Pstream::nProcs(), 1)
            );
        }
    }
    catch (const std::exception& e)
    {
        FatalIOErrorInFunction(dict_)
            << e.what() << exit(FatalIOError);
    }

    // Particles given by position are in place from the start time on, so
    // that the void fraction of the start time includes them
    inject(mesh_.time().value(), 0);

    relocate();
    if (halo_)
    {
        refresh();
    }
    if (coupling_ != couplingMode::oneWay)
    {
        updateVoidFraction();
        updateMeanDiameter();
    }

    if (Pstream::master())
    {
        mkDir(mesh_.time().globalPath()/"postProcessing"/"demCloud");
        totalsFile_.reset
        (
            new OFstream
            (
                mesh_.time().globalPath()/"postProcessing"/"demCloud"
               /("erosionTotals_" + mesh_.time().timeName() + ".dat")
            )
        );
        OFstream& os = totalsFile_();
        os  << "# time particles massInjected massLeft";
        forAll(wallPatches_, wi)
        {
            const word& n = mesh_.boundaryMesh()[wallPatches_[wi]].name();
            os  << " " << n << ":shearImpactEnergy"
                << " " << n << ":erosionVolumeSIEM"
                << " " << n << ":erosionVolumeFinnie"
                << " " << n << ":wallImpacts";
        }
        os  << nl;
    }

    Info<< "demCloud: " << nParticles() << " particles, "
        << wallPatches_.size() << " wall patches, "
        << injectors_.size() << " injectors, coupling "
        << (coupling_ == couplingMode::oneWay ? "oneWay"
          : coupling_ == couplingMode::twoWay ? "twoWay" : "fourWay")
        << ", formulation "
        << (formulation_ == couplingFormulation::B ? "B" : "A")
        << ", particle collisions " << (collisions_ ? "on" : "off")
        << ", drag " << drag_->type() << nl << endl;
}


// * * * * * * * * * * * * * * Private Functions  * * * * * * * * * * * * * //

void demCloud::readMaterials()
{
    const dictionary& pm = cd::subDict(dict_, "particleMaterials");
    const dictionary& wm = cd::subDict(dict_, "wallMaterials");

    auto addMaterial = [&](const word& name, const dictionary& d, bool wall)
    {
        if (wall)
        {
            cd::checkKeywords
            (
                d,
                {
                    "youngsModulus", "poissonRatio", "density",
                    "plasticFlowPressure", "lambda"
                }
            );
        }
        else
        {
            cd::checkKeywords(d, {"youngsModulus", "poissonRatio", "density"});
        }
        dem::Material m;
        m.name = name;
        m.youngsModulus = cd::getScalar(d, "youngsModulus", cd::positive());
        m.poissonRatio = cd::getScalar(d, "poissonRatio", cd::halfOpen(0, 0.5));
        m.density = cd::getScalar(d, "density", cd::positive());
        return engine_.addMaterial(m);
    };

    for (const entry& e : pm)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(pm)
                << "particleMaterials: '" << e.keyword()
                << "' must be a dictionary (youngsModulus, poissonRatio, density)"
                << exit(FatalIOError);
        }
        addMaterial(e.keyword(), e.dict(), false);
        particleMaterialNames_.append(e.keyword());
    }
    if (particleMaterialNames_.empty())
    {
        FatalIOErrorInFunction(pm)
            << "particleMaterials is empty: define at least one material"
            << exit(FatalIOError);
    }
    for (const entry& e : wm)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(wm)
                << "wallMaterials: '" << e.keyword() << "' must be a dictionary"
                << exit(FatalIOError);
        }
        addMaterial(e.keyword(), e.dict(), true);
    }
}


void demCloud::createWalls()
{
    const dictionary& walls = cd::subDict(dict_, "walls");
    const dictionary& wm = dict_.subDict("wallMaterials");
    const dictionary& interactions = cd::subDict(dict_, "interactions");
    const polyBoundaryMesh& bm = mesh_.boundaryMesh();
    engineOfPatch_.setSize(bm.size(), -1);
    DynamicList<label> wallMaterial;
    DynamicList<vector> wallVelocity;
    DynamicList<bool> wallMoves;

    // Particle-particle pairs: only with collisions (what is off costs nothing)
    const label nP = particleMaterialNames_.size();
    auto pairProps = [&](const dictionary& d)
    {
        const autoPtr<contactModel> law = contactModel::New
        (
            d.getOrDefault<word>("contactModel", "HertzMindlin"), d
        );
        wordList keys
        (
            {"restitution", "friction", "rollingFriction", "contactModel"}
        );
        keys.append(law->keywords());
        cd::checkKeywords(d, keys);
        dem::PairProperties pp;
        pp.restitution = cd::getScalar(d, "restitution", cd::openClosed(0, 1));
        pp.friction = cd::getScalar(d, "friction", cd::nonNegative());
        pp.rollingFriction =
            cd::getScalar(d, "rollingFriction", cd::nonNegative(), 0);
        pp.rolling =
            pp.rollingFriction > 0
          ? dem::RollingLaw::ConstantTorque : dem::RollingLaw::None;
        law->set(pp);
        return pp;
    };

    for (const entry& e : interactions)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(interactions)
                << "interactions: '" << e.keyword()
                << "' must be a dictionary named <material>-<material>"
                << exit(FatalIOError);
        }
    }

    if (collisions_)
    {
        for (label a = 0; a < nP; ++a)
        {
            for (label b = a; b < nP; ++b)
            {
                const dictionary* d = pairDict
                (
                    interactions, particleMaterialNames_[a], particleMaterialNames_[b]
                );
                if (!d)
                {
                    FatalIOErrorInFunction(interactions)
                        << "Particle collisions are on, but the interactions"
                        << " dictionary has no entry '"
                        << particleMaterialNames_[a] << "-"
                        << particleMaterialNames_[b] << "'" << nl
                        << "    add it, or set coupling { particleCollisions off; }"
                        << exit(FatalIOError);
                }
                engine_.setPairProperties(int(a), int(b), pairProps(*d));
            }
        }
    }

    // Every wall patch becomes a DEM wall; so does a patch of another type
    // that 'walls' names literally (a distributor plate: gas passes, particles
    // do not)
    forAll(bm, patchi)
    {
        const polyPatch& pp = bm[patchi];
        if
        (
            !isA<wallPolyPatch>(pp)
         && !walls.found(pp.name(), keyType::LITERAL)
        )
        {
            continue;
        }
        const entry* ePtr = walls.findEntry(pp.name(), keyType::REGEX);
        if (!ePtr || !ePtr->isDict())
        {
            FatalIOErrorInFunction(walls)
                << "Wall patch '" << pp.name() << "' has no entry in "
                << walls.name() << nl
                << "    add '" << pp.name() << " { material <wallMaterial>; }'"
                << " (patch names and regular expressions are allowed)"
                << exit(FatalIOError);
        }
        const dictionary& wd = ePtr->dict();
        cd::checkKeywords(wd, {"material", "velocity"});
        const word matName = wd.get<word>("material");
        if (!wm.isDict(matName))
        {
            FatalIOErrorInFunction(wd)
                << "Wall material '" << matName << "' of patch '" << pp.name()
                << "' is not in wallMaterials (" << flatOutput(wm.toc()) << ")"
                << exit(FatalIOError);
        }
        const label wallMat = nP + wm.toc().find(matName);
        wallMaterial.append(wallMat);
        wallVelocity.append
        (
            wd.found("velocity") ? wd.get<vector>("velocity") : vector(Zero)
        );
        wallMoves.append(wd.found("velocity"));

        // Particle-wall pairs
        for (label a = 0; a < nP; ++a)
        {
            const dictionary* d =
                pairDict(interactions, particleMaterialNames_[a], matName);
            if (!d)
            {
                FatalIOErrorInFunction(interactions)
                    << "The interactions dictionary has no entry '"
                    << particleMaterialNames_[a] << "-" << matName
                    << "' (particles of '" << particleMaterialNames_[a]
                    << "' against the wall patch '" << pp.name() << "')"
                    << exit(FatalIOError);
            }
            engine_.setPairProperties(int(a), int(wallMat), pairProps(*d));
        }

        engineOfPatch_[patchi] = wallPatches_.size();
        wallPatches_.append(patchi);
    }

    // Decomposed: the neighbours' cells and wall faces near this processor
    if (Pstream::parRun())
    {
        createHalo(wallPatches_);
    }

    // The DEM walls: this processor's faces, then the neighbours' faces
    // within the halo width (their points merged with ours where they
    // coincide, so that a sphere on the seam feels one smooth surface)
    nLocalWallFaces_.setSize(wallPatches_.size());
    remoteWallFaces_.assign(wallPatches_.size(), {});
    forAll(wallPatches_, wi)
    {
        const polyPatch& pp = bm[wallPatches_[wi]];
        std::vector<dem::Vec3> points(pp.nPoints());
        const pointField& lp = pp.localPoints();
        forAll(lp, i) points[i] = toEigen(lp[i]);
        std::vector<std::vector<int>> faces(pp.size());
        const faceList& lf = pp.localFaces();
        forAll(lf, fi)
        {
            faces[fi].assign(lf[fi].begin(), lf[fi].end());
        }
        nLocalWallFaces_[wi] = pp.size();
        if (halo_)
        {
            std::map<std::array<double, 3>, int> index;
            forAll(lp, i) index.emplace(std::array<double, 3>{lp[i].x(), lp[i].y(), lp[i].z()}, int(i));
            for (const auto& wf : halo_->remoteWalls())
            {
                if (wf.patch != wallPatches_[wi]) continue;
                std::vector<int> f;
                for (const point& x : wf.points)
                {
                    const std::array<double, 3> k{x.x(), x.y(), x.z()};
                    auto it = index.find(k);
                    if (it == index.end())
                    {
                        it = index.emplace(k, int(points.size())).first;
                        points.push_back(toEigen(x));
                    }
                    f.push_back(it->second);
                }
                faces.push_back(f);
                remoteWallFaces_[wi].push_back({wf.nbr, wf.face});
            }
        }
        const int ep = engine_.addWallPatch(pp.name(), int(wallMaterial[wi]), points, faces);
        if (wallMoves[wi])
        {
            engine_.setWallVelocity(ep, toEigen(wallVelocity[wi]));
        }
    }
}


void demCloud::createErosion()
{
    const dictionary& wm = dict_.subDict("wallMaterials");
    const dictionary& interactions = dict_.subDict("interactions");
    const label nP = particleMaterialNames_.size();

    erosion::Models models{false, false};
    if (dict_.isDict("erosion"))
    {
        const dictionary& ed = dict_.subDict("erosion");
        cd::checkKeywords(ed, {"models", "rateWindowStart"});
        const wordList names(ed.get<wordList>("models"));
        for (const word& n : names)
        {
            if (n == "SIEM") models.siem = true;
            else if (n == "Finnie") models.finnie = true;
            else
            {
                FatalIOErrorInFunction(ed)
                    << "Unknown erosion model '" << n << "' in "
                    << ed.name() << nl << "    allowed: (SIEM Finnie)"
                    << exit(FatalIOError);
            }
        }
        rateWindowStart_ =
            cd::getScalar(ed, "rateWindowStart", cd::nonNegative(), 0);
    }
    if (!models.siem && !models.finnie)
    {
        return;   // no erosion asked for: no observer, no fields
    }

    const wordList wallMatNames(wm.toc());
    std::vector<erosion::WallMaterial> materials;
    for (const word& n : wallMatNames)
    {
        const dictionary& d = wm.subDict(n);
        materials.push_back
        (
            erosion::WallMaterial
            {
                n,
                cd::getScalar(d, "plasticFlowPressure", cd::positive()),
                cd::getScalar(d, "lambda", cd::nonNegative(), 0.25),
                cd::getScalar(d, "density", cd::positive())
            }
        );
    }

    std::vector<erosion::PatchSpec> patches;
    erosion::FrictionTable mu(int(nP), int(wallPatches_.size()), 0.0);
    const dictionary& walls = dict_.subDict("walls");
    forAll(wallPatches_, wi)
    {
        const label patchi = wallPatches_[wi];
        const polyPatch& pp = mesh_.boundaryMesh()[patchi];
        const scalarField& a = mesh_.magSf().boundaryField()[patchi];
        const word matName =
            walls.findEntry(pp.name(), keyType::REGEX)->dict().get<word>("material");
        std::vector<double> areas(a.begin(), a.end());
        if (halo_)
        {
            // The neighbours' faces held here (fan of triangles)
            for (const auto& wf : halo_->remoteWalls())
            {
                if (wf.patch != patchi) continue;
                vector s(Zero);
                for (std::size_t k = 1; k + 1 < wf.points.size(); ++k)
                {
                    s += 0.5*((wf.points[k] - wf.points[0]) ^ (wf.points[k + 1] - wf.points[0]));
                }
                areas.push_back(mag(s));
            }
        }
        patches.push_back
        (
            erosion::PatchSpec
            {
                pp.name(),
                areas,
                int(wallMatNames.find(matName))
            }
        );
        for (label pm = 0; pm < nP; ++pm)
        {
            const dictionary* d =
                pairDict(interactions, particleMaterialNames_[pm], matName);
            mu.set(int(pm), int(wi), d->get<scalar>("friction"));
        }
    }

    erosion_.reset
    (
        new erosion::ErosionAccumulator(patches, materials, mu, models)
    );
    const auto& matIndex = engine_.materialIndex();
    erosion_->setParticleMaterial
    (
        [&matIndex](const dem::WallContact& c) { return int(matIndex[c.particle]); }
    );
    engine_.addObserver(erosion_.get());
    erosion_->startRateWindow(rateWindowStart_);

    createErosionFields();
}


void demCloud::createErosionFields()
{
    const wordList names
    ({
        "shearImpactEnergy", "erosionVolumeSIEM", "erosionDepthSIEM",
        "erosionVolumeFinnie", "erosionDepthFinnie", "wallImpacts",
        "erosionRateSIEM", "erosionRateFinnie"
    });
    const dimensionSet rate(dimMass/dimArea/dimTime);
    const dimensionSet* dims[] =
    {
        &dimEnergy, &dimVolume, &dimLength, &dimVolume, &dimLength, &dimless,
        &rate, &rate
    };
    erosionFields_.setSize(names.size());
    forAll(names, i)
    {
        erosionFields_.set
        (
            i,
            new volScalarField
            (
                IOobject
                (
                    names[i],
                    mesh_.time().timeName(),
                    mesh_,
                    IOobject::NO_READ,
                    IOobject::AUTO_WRITE
                ),
                mesh_,
                dimensionedScalar(*dims[i], Zero),
                calculatedFvPatchScalarField::typeName
            )
        );
    }
}


void demCloud::readInjectors()
{
    if (!dict_.isDict("injection"))
    {
        return;
    }
    const dictionary& inj = dict_.subDict("injection");
    label i = 0;
    for (const entry& e : inj)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(inj)
                << "injection: '" << e.keyword() << "' must be a dictionary"
                << exit(FatalIOError);
        }
        const dictionary& d = e.dict();
        const word mat = d.get<word>("material");
        const label mi = particleMaterialNames_.find(mat);
        if (mi < 0)
        {
            FatalIOErrorInFunction(d)
                << "Unknown particle material '" << mat << "' in "
                << d.name() << nl << "    particleMaterials: "
                << flatOutput(particleMaterialNames_) << exit(FatalIOError);
        }
        injectors_.setSize(i + 1);
        injectors_.set
        (
            i++,
            particleInjector::New
            (
                e.keyword(), d, mesh_, mi, engine_.materials()[int(mi)].density
            )
        );
    }
}


void demCloud::createHalo(const labelList& wallPatches)
{
    // The largest and smallest particles that will ever be present
    scalar dMax = 0;
    scalar dMin = GREAT;
    forAll(injectors_, i)
    {
        dMax = max(dMax, injectors_[i].maxDiameter());
        const scalar d = injectors_[i].minDiameter();
        if (d > 0) dMin = min(dMin, d);
    }
    reduce(dMax, maxOp<scalar>());
    reduce(dMin, minOp<scalar>());
    if (dMin >= GREAT) dMin = dMax;

    // Every processor the same Verlet skin; the halo width is the reach of
    // a contact that can form before the next refresh
    skin_ = engine_.settings().skin > 0 ? engine_.settings().skin : 0.25*dMin;
    if (skin_ > 0)
    {
        engine_.setSkin(skin_);
    }
    const scalar width = max((dMax + skin_)*(1 + 1e-6), SMALL);
    halo_.reset(new processorHalo(mesh_, width, wallPatches));
    const label nNbr = halo_->procs().size();
    sendList_.assign(nNbr, {});
    recvCount_.assign(nNbr, 0);
    ghostSend_.assign(nNbr, {});
    ghostRecv_.assign(nNbr, {});

    if (collisions_)
    {
        engine_.setBeforeForces([this]() { exchangeGhostMotion(); });
    }

    Info<< "demCloud: decomposed on " << Pstream::nProcs() << " processors,"
        << " halo width " << width << " m (largest diameter " << dMax
        << " m + Verlet skin " << skin_ << " m), neighbours per processor "
        << returnReduce(nNbr, minOp<label>()) << " to "
        << returnReduce(nNbr, maxOp<label>()) << endl;
}


void demCloud::refresh()
{
    const label nNbr = halo_->procs().size();
    using buf = processorHalo::buffer;
    ++nRefreshes_;

    // The ghosts go; their histories with owned particles are kept by id
    engine_.setGhosts({});
    for (auto& l : sendList_) l.clear();

    // 1. Strays move to the neighbour whose cell holds them, with their
    //    state and their contact histories
    std::vector<buf> send(nNbr), recv;
    std::vector<label> nSend(nNbr, 0);
    std::vector<std::vector<dem::ParticleState>> states(nNbr);
    std::vector<std::vector<label>> cells(nNbr);
    std::vector<std::vector<dem::PairHistory>> hist(nNbr);
    std::vector<std::int32_t> gone, left;
    std::unordered_map<std::int64_t, label> dest;
    std::vector<std::int64_t> ids;
    const auto& xp = engine_.positions();
    for (std::size_t i = 0; i < stray_.size() && nStrays_ > 0; ++i)
    {
        if (!stray_[i]) continue;
        // Where is it now?
        const point xi = toFoam(xp[i]);
        stray_[i] = 0;
        const label c = locate(xi, cell_[i]);
        if (c >= 0)
        {
            cell_[i] = c;   // back in a cell of this processor
            xLocated_[i] = xi;
            safe_[i] = safeDistance(xi, c);
            xInterp_[i] = notInterpolated;
            tetFace_[i] = -1;
            continue;
        }
        const std::pair<label, label> r = halo_->findRemote(xi);
        if (r.first < 0)
        {
            leaveDomain(i, xi);
            left.push_back(std::int32_t(i));
            continue;
        }
        states[r.first].push_back(engine_.particleState(i));
        cells[r.first].push_back(r.second);
        // Touching a wall? (the contacts are sorted by particle) Its wall
        // contact ends here and starts anew there
        const auto& wcs = engine_.wallContacts();
        const auto wc = std::lower_bound
        (
            wcs.begin(), wcs.end(), i,
            [](const dem::WallContact& c, std::size_t p)
            {
                return std::size_t(c.particle) < p;
            }
        );
        if (wc != wcs.end() && std::size_t(wc->particle) == i)
        {
            ++nWallMoves_;
        }
        gone.push_back(std::int32_t(i));
        dest[engine_.ids()[i]] = r.first;
        ids.push_back(engine_.ids()[i]);
    }
    nStrays_ = 0;
    if (collisions_ && !ids.empty())
    {
        for (const dem::PairHistory& h : engine_.pairHistoriesOf(ids))
        {
            const auto a = dest.find(h.idA), b = dest.find(h.idB);
            if (a != dest.end()) hist[a->second].push_back(h);
            if (b != dest.end() && (a == dest.end() || a->second != b->second))
            {
                hist[b->second].push_back(h);
            }
        }
    }
    nMigrated_ += label(gone.size());
    gone.insert(gone.end(), left.begin(), left.end());
    std::sort(gone.begin(), gone.end());
    if (!gone.empty())
    {
        removeOwned(gone);
    }
    for (label k = 0; k < nNbr; ++k)
    {
        buf& b = send[k];
        processorHalo::put(b, label(states[k].size()));
        for (std::size_t m = 0; m < states[k].size(); ++m)
        {
            processorHalo::put(b, states[k][m]);
            processorHalo::put(b, cells[k][m]);
        }
        processorHalo::put(b, label(hist[k].size()));
        for (const dem::PairHistory& h : hist[k]) processorHalo::put(b, h);
    }
    halo_->exchange(send, recv, 7201);
    for (label k = 0; k < nNbr; ++k)
    {
        const buf& b = recv[k];
        std::size_t pos = 0;
        const label n = processorHalo::get<label>(b, pos);
        for (label m = 0; m < n; ++m)
        {
            const dem::ParticleState st = processorHalo::get<dem::ParticleState>(b, pos);
            const label celli = processorHalo::get<label>(b, pos);
            engine_.adoptParticle(st);
            appendOwned(toFoam(st.x), celli);
        }
        const label nh = processorHalo::get<label>(b, pos);
        std::vector<dem::PairHistory> h(nh);
        for (label m = 0; m < nh; ++m)
        {
            h[m] = processorHalo::get<dem::PairHistory>(b, pos);
        }
        if (nh) engine_.addPairHistories(h);
    }

    // 2. Ghosts: every owned particle within the halo width of a
    //    neighbour's cell (only when particles collide)
    const std::size_t n = engine_.ownedCount();
    std::fill(sent_.begin(), sent_.end(), 0);
    if (collisions_)
    {
        for (auto& b : send) b.clear();
        const auto& x = engine_.positions();
        for (std::size_t i = 0; i < n; ++i)
        {
            if (!halo_->nearBoundary(cell_[i])) continue;
            halo_->targets(toFoam(x[i]), nbrScratch_);
            const dem::ParticleState g = engine_.particleState(i);
            for (label k = 0; k < nNbr; ++k)
            {
                if (!nbrScratch_[k]) continue;
                sendList_[k].push_back(std::int32_t(i));
                sent_[i] = 1;
                processorHalo::put(send[k], g.id);
                processorHalo::put(send[k], g.x);
                processorHalo::put(send[k], g.v);
                processorHalo::put(send[k], g.w);
                processorHalo::put(send[k], g.radius);
                processorHalo::put(send[k], g.material);
            }
        }
        halo_->exchange(send, recv, 7301);
        std::vector<dem::ParticleState> ghosts;
        for (label k = 0; k < nNbr; ++k)
        {
            const buf& b = recv[k];
            std::size_t pos = 0;
            label count = 0;
            while (pos < b.size())
            {
                dem::ParticleState g;
                g.id = processorHalo::get<std::int64_t>(b, pos);
                g.x = processorHalo::get<dem::Vec3>(b, pos);
                g.v = processorHalo::get<dem::Vec3>(b, pos);
                g.w = processorHalo::get<dem::Vec3>(b, pos);
                g.radius = processorHalo::get<double>(b, pos);
                g.material = processorHalo::get<int>(b, pos);
                ghosts.push_back(g);
                ++count;
            }
            recvCount_[k] = count;
        }
        engine_.setGhosts(ghosts);
    }

    const auto& x = engine_.positions();
    xRefresh_.resize(n);
    for (std::size_t i = 0; i < n; ++i) xRefresh_[i] = toFoam(x[i]);
    refreshWanted_ = false;
    ghostsValid_ = true;
}


void demCloud::exchangeGhostMotion()
{
    const label nNbr = halo_->procs().size();
    const auto& x = engine_.positions();
    const auto& v = engine_.velocities();
    const auto& w = engine_.angularVelocities();
    constexpr std::size_t per = 3*sizeof(dem::Vec3);
    for (label k = 0; k < nNbr; ++k)
    {
        processorHalo::buffer& b = ghostSend_[k];
        b.resize(sendList_[k].size()*per);
        char* p = b.data();
        for (const std::int32_t i : sendList_[k])
        {
            std::memcpy(p, static_cast<const void*>(&x[i]), sizeof(dem::Vec3));
            std::memcpy(p + sizeof(dem::Vec3), static_cast<const void*>(&v[i]), sizeof(dem::Vec3));
            std::memcpy(p + 2*sizeof(dem::Vec3), static_cast<const void*>(&w[i]), sizeof(dem::Vec3));
            p += per;
        }
        ghostRecv_[k].resize(std::size_t(recvCount_[k])*per);
    }
    halo_->exchangeSized(ghostSend_, ghostRecv_, 7401);
    const std::size_t ng = engine_.ghostCount();
    ghostX_.resize(ng);
    ghostV_.resize(ng);
    ghostW_.resize(ng);
    std::size_t g = 0;
    for (label k = 0; k < nNbr; ++k)
    {
        const char* p = ghostRecv_[k].data();
        for (label m = 0; m < recvCount_[k]; ++m, ++g)
        {
            std::memcpy(static_cast<void*>(&ghostX_[g]), p, sizeof(dem::Vec3));
            std::memcpy(static_cast<void*>(&ghostV_[g]), p + sizeof(dem::Vec3), sizeof(dem::Vec3));
            std::memcpy(static_cast<void*>(&ghostW_[g]), p + 2*sizeof(dem::Vec3), sizeof(dem::Vec3));
            p += per;
        }
    }
    engine_.updateGhosts(ghostX_.data(), ghostV_.data(), ghostW_.data());
}


void demCloud::addRemoteErosion(List<std::vector<std::vector<double>>>& vals) const
{
    // The values of the neighbours' faces held here go to their owners
    const label nNbr = halo_->procs().size();
    const label nField = vals.size();
    std::vector<processorHalo::buffer> send(nNbr), recv;
    forAll(wallPatches_, wi)
    {
        const label nLocal = nLocalWallFaces_[wi];
        const auto& remote = remoteWallFaces_[wi];
        for (std::size_t r = 0; r < remote.size(); ++r)
        {
            processorHalo::buffer& b = send[remote[r].first];
            processorHalo::put(b, label(wi));
            processorHalo::put(b, remote[r].second);
            for (label fi = 0; fi < nField; ++fi)
            {
                processorHalo::put(b, vals[fi][wi][nLocal + r]);
            }
        }
    }
    halo_->exchange(send, recv, 7501);
    for (const processorHalo::buffer& b : recv)
    {
        std::size_t pos = 0;
        while (pos < b.size())
        {
            const label wi = processorHalo::get<label>(b, pos);
            const label facei = processorHalo::get<label>(b, pos);
            for (label fi = 0; fi < nField; ++fi)
            {
                vals[fi][wi][facei] += processorHalo::get<double>(b, pos);
            }
        }
    }
}


void demCloud::reportBalance() const
{
    // A few numbers per processor (not particle data)
    List<labelList> all(Pstream::nProcs());
    label nSent = 0;
    for (const auto& l : sendList_) nSent += label(l.size());
    all[Pstream::myProcNo()] = labelList
    ({
        nParticles(), label(engine_.ghostCount()), nSent,
        halo_->procs().size(), nMigrated_, nRefreshes_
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


label demCloud::locate(const point& x, label hint) const
{
    if (hint >= 0)
    {
        if (mesh_.pointInCell(x, hint, polyMesh::FACE_PLANES))
        {
            return hint;
        }
        for (const label c : mesh_.cellCells()[hint])
        {
            if (mesh_.pointInCell(x, c, polyMesh::FACE_PLANES))
            {
                return c;
            }
        }
    }
    // A search of the whole mesh (a walk from the hint can stop at a curved face)
    return search_.findCell(x, -1);
}


scalar demCloud::safeDistance(const point& x, label celli) const
{
    // Distance from x to the nearest face plane of its cell: the particle
    // stays in the cell while it moves less than that (cells are near convex;
    // the factor covers slightly warped faces)
    scalar d = GREAT;
    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();
    for (const label facei : mesh_.cells()[celli])
    {
        d = min(d, mag((x - Cf[facei]) & Sf[facei])/mag(Sf[facei]));
    }
    return 0.9*d;
}


void demCloud::relocate()
{
    const std::size_t n = engine_.ownedCount();
    cell_.resize(n, -1);
    Uf_.resize(n, Zero);
    xInterp_.resize(n, notInterpolated);
    xLocated_.resize(n, notInterpolated);
    safe_.resize(n, 0);
    tetFace_.resize(n, -1);
    tetPt_.resize(n, -1);
    if (halo_)
    {
        sent_.resize(n, 0);
        xRefresh_.resize(n, notInterpolated);
        stray_.resize(n, 0);
    }
    const auto& x = engine_.positions();
    std::vector<std::int32_t> gone;
    for (std::size_t i = 0; i < n; ++i)
    {
        const point xi = toFoam(x[i]);
        if (cell_[i] >= 0 && magSqr(xi - xLocated_[i]) < sqr(safe_[i]))
        {
            continue;   // still well inside the cell it was found in
        }
        if (halo_ && stray_[i])
        {
            continue;   // placed again at the refresh
        }
        const label c = locate(xi, cell_[i]);
        if (c >= 0)
        {
            xLocated_[i] = xi;
            safe_[i] = safeDistance(xi, c);
        }
        else if (halo_ && halo_->findRemote(xi).first >= 0)
        {
            // In a neighbour's cell: it moves there at the next refresh and
            // keeps its last cell here until then
            stray_[i] = 1;
            ++nStrays_;
            continue;
        }
        if (c < 0)
        {
            gone.push_back(std::int32_t(i));
            leaveDomain(i, xi);
        }
        if (c != cell_[i] && i < xInterp_.size())
        {
            xInterp_[i] = notInterpolated;   // new cell: interpolate afresh
            tetFace_[i] = -1;
        }
        cell_[i] = c;
    }
    if (!gone.empty())
    {
        removeOwned(gone);
    }
}


void demCloud::leaveDomain(std::size_t i, const point& xi)
{
    const label facei = search_.findNearestBoundaryFace(xi);
    const label patchi =
        facei >= 0 ? mesh_.boundaryMesh().whichPatch(facei) : -1;
    if
    (
        halo_ && patchi >= 0
     && isA<processorPolyPatch>(mesh_.boundaryMesh()[patchi])
    )
    {
        FatalErrorInFunction
            << "Particle " << engine_.ids()[i] << " at " << xi
            << " left processor " << Pstream::myProcNo()
            << " beyond the cells it knows of its neighbours (halo width "
            << halo_->width() << " m) before it could move there" << nl
            << "    its speed " << mag(toFoam(engine_.velocities()[i]))
            << " m/s is too large for the DEM step: set a smaller"
            << " timeStep/deltaT in constant/demProperties" << exit(FatalError);
    }
    const scalar m = engine_.mass(i);
    massLeft_ += m;
    ++nLeft_;
    if (patchi >= 0)
    {
        massLeftPatch_[patchi] += m;
        if (engineOfPatch_[patchi] >= 0)
        {
            WarningInFunction
                << "Particle " << engine_.ids()[i] << " at " << xi
                << " left the mesh through the wall patch '"
                << mesh_.boundaryMesh()[patchi].name() << "'" << nl
                << "    (a DEM step too large for the impact speed,"
                << " or a wall too soft: see timeStep in"
                << " constant/demProperties)" << endl;
        }
    }
}


void demCloud::removeOwned(const std::vector<std::int32_t>& gone)
{
    const std::size_t n = engine_.ownedCount();
    engine_.removeParticles(gone);
    std::vector<label> newIndex(n, -1);
    std::size_t k = 0;
    std::size_t g = 0;
    const bool par = bool(halo_);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (g < gone.size() && std::size_t(gone[g]) == i)
        {
            ++g;
            if (par && sent_[i])
            {
                refreshWanted_ = true;   // its ghosts must go too
            }
            continue;
        }
        newIndex[i] = label(k);
        cell_[k] = cell_[i];
        Uf_[k] = Uf_[i];
        xInterp_[k] = xInterp_[i];
        xLocated_[k] = xLocated_[i];
        safe_[k] = safe_[i];
        tetFace_[k] = tetFace_[i];
        tetPt_[k] = tetPt_[i];
        if (par)
        {
            sent_[k] = sent_[i];
            xRefresh_[k] = xRefresh_[i];
            stray_[k] = stray_[i];
        }
        ++k;
    }
    cell_.resize(k);
    Uf_.resize(k);
    xInterp_.resize(k);
    xLocated_.resize(k);
    safe_.resize(k);
    tetFace_.resize(k);
    tetPt_.resize(k);
    if (par)
    {
        sent_.resize(k);
        xRefresh_.resize(k);
        stray_.resize(k);
        nStrays_ = 0;
        for (const char st : stray_) nStrays_ += st;
        for (auto& list : sendList_)
        {
            for (std::int32_t& i : list)
            {
                i = newIndex[i];   // -1: removed; refresh() comes first
            }
        }
    }
}


void demCloud::appendOwned(const point& x, label celli)
{
    cell_.push_back(celli);
    Uf_.push_back(Zero);
    xInterp_.push_back(notInterpolated);
    xLocated_.push_back(x);
    safe_.push_back(safeDistance(x, celli));
    tetFace_.push_back(-1);
    tetPt_.push_back(-1);
    if (halo_)
    {
        sent_.push_back(0);
        xRefresh_.push_back(x);
        stray_.push_back(0);
    }
}


void demCloud::inject(scalar t, scalar dt)
{
    // A new particle must not touch a DEM wall: the wall faces of its cell
    // and of the cells around it are checked
    const particleInjector::acceptFunction clearOfWalls =
        [this](const point& x, scalar d, label celli)
        {
            const scalar r = 0.5*d;
            const polyBoundaryMesh& bm = mesh_.boundaryMesh();
            auto clear = [&](label c)
            {
                for (const label facei : mesh_.cells()[c])
                {
                    if (mesh_.isInternalFace(facei)) continue;
                    const label patchi = bm.whichPatch(facei);
                    if (engineOfPatch_[patchi] < 0) continue;
                    const pointHit h =
                        mesh_.faces()[facei].nearestPoint(x, mesh_.points());
                    if (h.distance() < r) return false;
                }
                return true;
            };
            if (!clear(celli)) return false;
            for (const label c : mesh_.cellCells()[celli])
            {
                if (!clear(c)) return false;
            }
            return true;
        };

    std::vector<particleInjector::newParticle> list;
    forAll(injectors_, ii)
    {
        list.clear();
        injectors_[ii].inject(t, dt, U_, clearOfWalls, list);
        for (const auto& np : list)
        {
            engine_.insertParticle
            (
                toEigen(np.x), 0.5*np.d, int(injectors_[ii].material()),
                toEigen(np.v), dem::Vec3::Zero(), np.id
            );
            appendOwned(np.x, np.cell);
            if (halo_ && collisions_)
            {
                // Near a boundary: a ghost for the neighbours from now on
                halo_->targets(np.x, nbrScratch_);
                for (const char t : nbrScratch_)
                {
                    if (t) refreshWanted_ = true;
                }
            }
            massInjected_ += engine_.materials()[int(injectors_[ii].material())].density
                            *pi/6*pow3(np.d);
            ++nInjected_;
        }
    }
}


void demCloud::fluidForces
(
    const interpolation<vector>& UInterp,
    const volVectorField& gradp,
    scalarField& KsumStep,
    vectorField& KUStep,
    vector& dragSum
)
{
    const std::size_t n = engine_.ownedCount();
    const auto& x = engine_.positions();
    const auto& v = engine_.velocities();
    const auto& r = engine_.radii();
    std::vector<dem::Vec3>& F = engine_.externalForces();
    const bool coupled = coupling_ != couplingMode::oneWay;
    const bool modelB = formulation_ == couplingFormulation::B;
    const vector& g = g_.value();
    const interpolationCellPoint<vector>* cellPoint =
        dynamic_cast<const interpolationCellPoint<vector>*>(&UInterp);

    for (std::size_t i = 0; i < n; ++i)
    {
        const label c = cell_[i];
        const point xi = toFoam(x[i]);
        // The gas velocity at the particle is interpolated again once the
        // particle has moved by interpolationUpdate times its cell's size (the
        // gas field is frozen over the CFD step)
        if
        (
            magSqr(xi - xInterp_[i]) > sqr(interpUpdate_*cellSize_[c])
         && !(halo_ && stray_[i])   // in a neighbour's cell: as last found
        )
        {
            Uf_[i] = cellPoint ? interpolateCellPoint(*cellPoint, xi, c, i)
                               : UInterp.interpolate(xi, c);
            xInterp_[i] = xi;
        }
        const vector& Uf = Uf_[i];
        const vector vi = toFoam(v[i]);
        const vector slip = Uf - vi;
        const scalar d = 2*r[i];
        const fluid::DragInput in{d, alphac_[c], rhoF_, muF_, mag(slip)};
        // A law that needs it (Beetstra) gets the cell's Sauter mean diameter
        scalar K = drag_->K(in, dSauter_.size() ? dSauter_[c] : 0);
        if (modelB)
        {
            // The drag law's force is that of model A: model B hands the
            // particles (and the gas) drag/alpha_f, which carries the
            // dynamic part of the pressure gradient (physics 4.1)
            K /= alphac_[c];
        }
        vector Fi = K*slip;
        dragSum += Fi;
        if (pressureGradientForce_)
        {
            if (modelB)
            {
                // Model B: buoyancy from the hydrostatic pressure only; its
                // reaction is the gas's full weight, g instead of alpha_f g
                Fi -= (pi/6*d*d*d*rhoF_)*g;
            }
            else
            {
                // p is kinematic: -V_p rho_f grad(p) (with gravity in p:
                // buoyancy)
                Fi -= (pi/6*d*d*d*rhoF_)*gradp[c];
            }
        }
        F[i] = toEigen(Fi);

        if (coupled)
        {
            // Gas source -sum K (U_p - v)/V, written as -Ksum U + KU so that
            // it is exact at the frozen field and implicit in U
            KsumStep[c] += K;
            KUStep[c] += K*(U_[c] - Uf + vi);
        }
    }
}


vector demCloud::interpolateCellPoint
(
    const interpolationCellPoint<vector>& UInterp,
    const point& x,
    label celli,
    std::size_t i
)
{
    // The tetrahedron of the cell's decomposition that held the particle last
    // time usually still holds it: its barycentric coordinates are cheap; the
    // search over the cell's tetrahedra runs only when it does not
    if (tetFace_[i] >= 0)
    {
        const tetIndices tet(celli, tetFace_[i], tetPt_[i]);
        const barycentric b = tet.tet(mesh_).pointToBarycentric(x);
        if (b[0] >= 0 && b[1] >= 0 && b[2] >= 0 && b[3] >= 0)
        {
            return UInterp.interpolate(b, tet);
        }
    }
    label tetFacei = -1;
    label tetPti = -1;
    mesh_.findTetFacePt(celli, x, tetFacei, tetPti);
    tetFace_[i] = tetFacei;
    tetPt_[i] = tetPti;
    if (tetFacei < 0)
    {
        return UInterp.interpolate(x, celli);   // outside every tet: nearest
    }
    const tetIndices tet(celli, tetFacei, tetPti);
    return UInterp.interpolate(tet.tet(mesh_).pointToBarycentric(x), tet);
}


void demCloud::updateVoidFraction()
{
    scalarField solid(mesh_.nCells(), Zero);
    const auto& r = engine_.radii();
    forAll(cell_, i)
    {
        solid[cell_[i]] += 4.0/3.0*pi*pow3(r[i]);
    }
    solid /= mesh_.V().field();

    // Smoothed: particles that are not small against the cells spread their
    // volume over a length L, solving phi_s - div(L^2 grad(phi_s)) = phi
    // (conservative: zero-gradient walls keep the total solid volume)
    if (smoothingLength_ > 0)
    {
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
                dimensionedScalar("L2", dimArea, sqr(smoothingLength_)), phiS,
                "laplacian(demSmoothing,demSolidFraction)"
            )
         ==
            phi
        );
        dictionary controls;
        controls.add("solver", "PCG");
        controls.add("preconditioner", "DIC");
        controls.add("tolerance", 1e-10);
        controls.add("relTol", 0.0);
        eq.solve(controls);
        solid = max(phiS.primitiveField(), scalar(0));
    }

    label nFloored = 0;
    scalarField& a = alphac_.primitiveFieldRef();
    forAll(a, c)
    {
        a[c] = 1 - solid[c];
        if (a[c] < alphaMin_)
        {
            a[c] = alphaMin_;
            ++nFloored;
        }
    }
    alphac_.correctBoundaryConditions();
    reduce(nFloored, sumOp<label>());
    if (nFloored)
    {
        WarningInFunction
            << nFloored << " cells have a void fraction below alphaMin = "
            << alphaMin_ << " (set to alphaMin). Cells much smaller than a few"
            << " particle volumes make the void fraction unreliable: coarsen"
            << " the mesh there, or lower coupling/alphaMin in"
            << " constant/demProperties." << endl;
    }
}


void demCloud::updateMeanDiameter()
{
    // Only a law that asks for it (Beetstra's polydisperse correction,
    // physics 4.2) gets the mean; like the void fraction, the mean is that of
    // the particles present at the start of the CFD step, and a cell without
    // particles then has none (0)
    if (!drag_->needsMeanDiameter())
    {
        return;
    }
    std::vector<fluid::SauterMean> mean(mesh_.nCells());
    const auto& r = engine_.radii();
    forAll(cell_, i)
    {
        mean[cell_[i]].add(2*r[i]);
    }
    dSauter_.setSize(mesh_.nCells());
    forAll(dSauter_, c)
    {
        dSauter_[c] = mean[c].value();
    }
}


scalar demCloud::demTimeStep() const
{
    // The particles present and those the injectors may still bring
    std::vector<double> minRadius(engine_.materials().size(), 0.0);
    forAll(injectors_, i)
    {
        const scalar r = 0.5*injectors_[i].minDiameterToCome();
        double& rm = minRadius[size_t(injectors_[i].material())];
        if (r > 0 && (rm <= 0 || r < rm)) rm = r;
    }
    const dem::TimeStepLimit lim = engine_.stableTimeStep(minRadius);
    if (dtDemRequested_ > 0)
    {
        return dtDemRequested_;   // the engine refuses or warns if above lim
    }
    if (!std::isfinite(lim.dt))
    {
        return mesh_.time().deltaTValue();
    }
    return lim.dt;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void demCloud::evolve()
{
    try
    {
        evolveSteps();
    }
    catch (const std::exception& e)
    {
        // The engine names its own settings: say which keywords set them here
        string msg(e.what());
        msg.replaceAll
        (
            "EngineSettings::maxOverlapRatio", "timeStep/maxOverlap"
        );
        msg.replaceAll
        (
            "TimeStepRules::warnOnly", "timeStep/onViolation warn"
        );
        FatalErrorInFunction
            << "DEM particle cloud, time " << mesh_.time().timeName() << ":" << nl
            << "    " << msg.c_str() << nl
            << "    (settings: constant/demProperties; the times written"
            << " before are intact)" << exit(FatalError);
    }
}


void demCloud::evolveSteps()
{
    const Time& runTime = mesh_.time();
    const scalar dtCfd = runTime.deltaTValue();
    const scalar t0 = runTime.value() - dtCfd;

    const volVectorField gradp(fvc::grad(p_));
    autoPtr<interpolation<vector>> UInterp
    (
        interpolation<vector>::New(interpScheme_, U_)
    );
    // A new gas field: every particle interpolates afresh
    std::fill(xInterp_.begin(), xInterp_.end(), notInterpolated);

    const label nCells = mesh_.nCells();
    scalarField KsumStep(nCells, Zero);
    vectorField KUStep(nCells, Zero);

    // Every processor takes the same sub-steps
    const scalar dtDem = returnReduce(demTimeStep(), minOp<scalar>());
    if (halo_ && !ghostsValid_)
    {
        refresh();
    }
    nSubSteps_ = max(label(1), label(std::ceil(dtCfd/dtDem*(1 - 1e-12))));
    const scalar h = dtCfd/nSubSteps_;
    engine_.setTimeStep(h);

    maxOverlapRatio_ = 0;
    vector dragSum(Zero);
    using clock = std::chrono::steady_clock;
    for (label s = 0; s < nSubSteps_; ++s)
    {
        const auto c0 = clock::now();
        inject(t0 + s*h, h);
        fluidForces(UInterp(), gradp, KsumStep, KUStep, dragSum);
        const auto c1 = clock::now();
        engine_.step();
        const auto c2 = clock::now();
        for (const dem::WallContact& c : engine_.wallContacts())
        {
            maxOverlapRatio_ = max(maxOverlapRatio_, c.overlap/c.radius);
        }
        relocate();
        const auto c3 = clock::now();
        if (halo_)
        {
            // Renew the moves and ghosts when any processor needs it
            // Strays move at once without collisions (no neighbour lists to
            // renew), else with the next refresh, at the latest at the end of
            // the CFD step
            bool want =
                refreshWanted_
             || (nStrays_ > 0 && (!collisions_ || s + 1 == nSubSteps_));
            if (collisions_ && !want)
            {
                const scalar lim = sqr(0.5*skin_);
                const auto& xp = engine_.positions();
                for (std::size_t i = 0; i < xRefresh_.size() && !want; ++i)
                {
                    want = magSqr(toFoam(xp[i]) - xRefresh_[i]) > lim;
                }
            }
            const auto r0 = clock::now();
            const bool any = returnReduce(want, orOp<bool>());
            const auto r1 = clock::now();
            timeWait_ += std::chrono::duration<double>(r1 - r0).count();
            if (any)
            {
                refresh();
                timeRefresh_ += std::chrono::duration<double>(clock::now() - r1).count();
            }
        }
        const auto c4 = clock::now();
        timeForces_ += std::chrono::duration<double>(c1 - c0).count();
        timeEngine_ += std::chrono::duration<double>(c2 - c1).count();
        timeLocate_ += std::chrono::duration<double>(c3 - c2).count();
        timeHalo_ += std::chrono::duration<double>(c4 - c3).count();
        particleSteps_ += double(engine_.ownedCount());
        ++nSubStepsAll_;
    }

    if (coupling_ != couplingMode::oneWay)
    {
        const scalarField& V = mesh_.V().field();
        const scalar w = 1.0/(nSubSteps_*rhoF_);
        Ksum_.primitiveFieldRef() = KsumStep*w/V;
        KU_.primitiveFieldRef() = KUStep*w/V;
        Ksum_.correctBoundaryConditions();
        KU_.correctBoundaryConditions();
        updateVoidFraction();
        updateMeanDiameter();

        // Check of the exchange: the gas source at the frozen U of the step,
        // integrated over the mesh, is minus the drag on the particles
        // averaged over the sub-steps
        gasSource_ = rhoF_*gSum((KU_.primitiveField() - Ksum_.primitiveField()*U_.primitiveField())*V);
    }

    particleDrag_ = returnReduce(dragSum, sumOp<vector>())/scalar(nSubSteps_);

    writeTotals();

    if (runTime.timeIndex() % logInterval_ == 0)
    {
        label nP = nParticles();
        reduce(nP, sumOp<label>());
        const scalar mIn = returnReduce(massInjected_, sumOp<scalar>());
        const scalar mOut = returnReduce(massLeft_, sumOp<scalar>());
        const scalar ovl = returnReduce(maxOverlapRatio_, maxOp<scalar>());
        Info<< "demCloud: particles " << nP
            << ", sub-steps " << nSubSteps_ << " x " << h << " s"
            << ", max wall overlap/R " << ovl
            << ", injected " << mIn << " kg, left " << mOut << " kg";
        if (erosion_)
        {
            scalar vS = 0, vF = 0;
            for (int wi = 0; wi < erosion_->nPatches(); ++wi)
            {
                const erosion::PatchTotals t = erosion_->totals(wi);
                vS += t.erosionVolumeSIEM;
                vF += t.erosionVolumeFinnie;
            }
            reduce(vS, sumOp<scalar>());
            reduce(vF, sumOp<scalar>());
            Info<< ", eroded SIEM " << vS << " m3, Finnie " << vF << " m3";
        }
        if (halo_)
        {
            Info<< ", ghosts "
                << returnReduce(label(engine_.ghostCount()), sumOp<label>())
                << ", moved between processors "
                << returnReduce(nMigrated_, sumOp<label>());
        }
        Info<< endl;
        if (coupling_ != couplingMode::oneWay)
        {
            Info<< "demCloud: momentum exchange: gas source " << gasSource_
                << " N, drag on the particles " << particleDrag_ << " N" << endl;
        }
    }
}


tmp<fvVectorMatrix> demCloud::SU(volVectorField& U) const
{
    tmp<fvVectorMatrix> tS(new fvVectorMatrix(U, dimVelocity*dimVolume/dimTime));
    if (coupling_ != couplingMode::oneWay)
    {
        fvVectorMatrix& S = tS.ref();
        S -= fvm::Sp(Ksum_, U);
        S += KU_;
    }
    return tS;
}


void demCloud::writeTotals()
{
    if (!erosion_)
    {
        return;
    }
    List<scalarList> totals(wallPatches_.size(), scalarList(4, Zero));
    forAll(wallPatches_, wi)
    {
        const erosion::PatchTotals t = erosion_->totals(int(wi));
        totals[wi][0] = t.shearImpactEnergy;
        totals[wi][1] = t.erosionVolumeSIEM;
        totals[wi][2] = t.erosionVolumeFinnie;
        totals[wi][3] = t.wallImpacts;
        for (scalar& x : totals[wi]) reduce(x, sumOp<scalar>());
    }
    label nP = nParticles();
    reduce(nP, sumOp<label>());
    const scalar mIn = returnReduce(massInjected_, sumOp<scalar>());
    const scalar mOut = returnReduce(massLeft_, sumOp<scalar>());
    if (Pstream::master() && totalsFile_.valid())
    {
        OFstream& os = totalsFile_();
        os  << mesh_.time().value() << " " << nP << " " << mIn << " " << mOut;
        for (const scalarList& t : totals)
        {
            for (const scalar x : t) os << " " << x;
        }
        os  << nl;
        os.flush();
    }
}


fileName demCloud::stateFile(const word& timeName) const
{
    return mesh_.time().path()/timeName/"uniform"/"demCloud"/"state";
}


void demCloud::readState()
{
    const fileName f = stateFile(mesh_.time().timeName());
    if (!isFile(f))
    {
        return;
    }
    Info<< "demCloud: restarting from " << f << endl;
    std::ifstream is(f, std::ios::binary);
    std::string tag;
    std::getline(is, tag);
    if (tag != "demCloud state 2")
    {
        FatalErrorInFunction
            << "File " << f << " is not a demCloud restart state ('" << tag.c_str()
            << "'); remove it to start the particles afresh" << exit(FatalError);
    }
    engine_.load(is);
    std::string line;
    std::getline(is, line);   // end of the engine block
    std::getline(is, line);
    {
        std::istringstream ls(line);
        ls >> massInjected_ >> massLeft_ >> nInjected_ >> nLeft_;
        forAll(massLeftPatch_, i) ls >> massLeftPatch_[i];
    }
    {
        std::getline(is, line);
        std::istringstream ls(line);
        std::size_t n = 0;
        ls >> n;
        cell_.resize(n);
        for (label& c : cell_) ls >> c;
    }
    forAll(injectors_, i)
    {
        std::getline(is, line);
        std::istringstream ls(line);
        injectors_[i].readState(ls);
    }
    if (erosion_)
    {
        erosion_->readState(is);
    }
    if (!is)
    {
        FatalErrorInFunction
            << "Could not read the demCloud restart state " << f
            << exit(FatalError);
    }
    if (cell_.size() != engine_.ownedCount())
    {
        FatalErrorInFunction
            << "The demCloud restart state " << f << " holds "
            << engine_.ownedCount() << " particles but " << label(cell_.size())
            << " cells" << exit(FatalError);
    }
}


void demCloud::write()
{
    const Time& runTime = mesh_.time();

    // Erosion on the wall patches (internal field zero)
    if (erosion_)
    {
        const scalar t = runTime.value();
        // vals[field][wall patch]: this processor's faces, then the
        // neighbours' faces held here
        List<std::vector<std::vector<double>>> vals(erosionFields_.size());
        forAll(erosionFields_, fi)
        {
            vals[fi].resize(wallPatches_.size());
            forAll(wallPatches_, wi)
            {
                const int w = int(wi);
                std::vector<double>& v = vals[fi][wi];
                switch (fi)
                {
                    case 0: v = erosion_->shearImpactEnergy(w); break;
                    case 1: v = erosion_->erosionVolumeSIEM(w); break;
                    case 2: v = erosion_->erosionDepthSIEM(w); break;
                    case 3: v = erosion_->erosionVolumeFinnie(w); break;
                    case 4: v = erosion_->erosionDepthFinnie(w); break;
                    case 5: v = erosion_->wallImpacts(w); break;
                    case 6:
                    case 7:
                        // zero until the averaging window has begun
                        v.assign(size_t(erosion_->nFaces(w)), 0.0);
                        if (t > rateWindowStart_)
                        {
                            v = fi == 6
                              ? erosion_->erosionRateSIEM(w, t)
                              : erosion_->erosionRateFinnie(w, t);
                        }
                        break;
                }
            }
        }
        if (halo_)
        {
            addRemoteErosion(vals);
        }
        forAll(erosionFields_, fi)
        {
            volScalarField& f = erosionFields_[fi];
            f.primitiveFieldRef() = Zero;
            volScalarField::Boundary& bf = f.boundaryFieldRef();
            forAll(bf, patchi)
            {
                bf[patchi] = Zero;
            }
            forAll(wallPatches_, wi)
            {
                fvPatchScalarField& pf = bf[wallPatches_[wi]];
                forAll(pf, facei)
                {
                    pf[facei] = vals[fi][wi][facei];
                }
            }
        }
    }

    writeParticles();

    if (halo_)
    {
        reportBalance();
        // Ghosts belong to the neighbours: the state holds the owned
        // particles (the next step renews the ghosts)
        engine_.setGhosts({});
        ghostsValid_ = false;
        for (auto& l : sendList_) l.clear();
        std::fill(recvCount_.begin(), recvCount_.end(), 0);
    }

    // Restart state
    const fileName f = stateFile(runTime.timeName());
    mkDir(f.path());
    std::ofstream os(f, std::ios::binary);
    os << "demCloud state 2\n";
    engine_.save(os);
    os << "\n";
    os.precision(17);
    os << massInjected_ << " " << massLeft_ << " " << nInjected_ << " " << nLeft_;
    forAll(massLeftPatch_, i) os << " " << massLeftPatch_[i];
    os << "\n";
    // The cells of the particles: a restart locates them exactly as the
    // uninterrupted run did (a point on a face belongs to either cell)
    os << cell_.size();
    for (const label c : cell_) os << " " << c;
    os << "\n";
    forAll(injectors_, i)
    {
        injectors_[i].writeState(os);
        os << "\n";
    }
    if (erosion_)
    {
        erosion_->writeState(os);
    }
}


void demCloud::writeParticles() const
{
    // OpenFOAM's lagrangian format (lagrangian/demCloud), which ParaView's
    // OpenFOAM reader shows with the fluid and the erosion fields
    const std::size_t n = engine_.ownedCount();
    passiveParticleCloud cloud(mesh_, "demCloud", IDLList<passiveParticle>());
    const auto& x = engine_.positions();
    for (std::size_t i = 0; i < n; ++i)
    {
        cloud.addParticle(new passiveParticle(mesh_, toFoam(x[i]), cell_[i]));
    }
    const Time& runTime = mesh_.time();
    cloud.writeObject
    (
        runTime.writeFormat(), IOstream::currentVersion,
        runTime.writeCompression(), true
    );

    if (n == 0)
    {
        return;   // like OpenFOAM's clouds: an empty cloud writes no fields
    }
    IOField<vector> U(cloud.fieldIOobject("U", IOobject::NO_READ), label(n));
    IOField<vector> omega(cloud.fieldIOobject("omega", IOobject::NO_READ), label(n));
    IOField<scalar> d(cloud.fieldIOobject("d", IOobject::NO_READ), label(n));
    IOField<label> id(cloud.fieldIOobject("origId", IOobject::NO_READ), label(n));
    IOField<label> mat(cloud.fieldIOobject("material", IOobject::NO_READ), label(n));
    for (std::size_t i = 0; i < n; ++i)
    {
        U[i] = toFoam(engine_.velocities()[i]);
        omega[i] = toFoam(engine_.angularVelocities()[i]);
        d[i] = 2*engine_.radii()[i];
        id[i] = label(engine_.ids()[i]);
        mat[i] = label(engine_.materialIndex()[i]);
    }
    U.write(true);
    omega.write(true);
    d.write(true);
    id.write(true);
    mat.write(true);
}


void demCloud::summary() const
{
    label nP = nParticles();
    reduce(nP, sumOp<label>());
    Info<< nl << "demCloud summary" << nl
        << "    particles in the domain  " << nP << nl
        << "    injected                 "
        << returnReduce(nInjected_, sumOp<label>()) << " ("
        << returnReduce(massInjected_, sumOp<scalar>()) << " kg)" << nl
        << "    left the domain          "
        << returnReduce(nLeft_, sumOp<label>()) << " ("
        << returnReduce(massLeft_, sumOp<scalar>()) << " kg)" << nl;
    forAll(massLeftPatch_, patchi)
    {
        const scalar m = returnReduce(massLeftPatch_[patchi], sumOp<scalar>());
        if (m > 0)
        {
            Info<< "        through " << mesh_.boundaryMesh()[patchi].name()
                << "  " << m << " kg" << nl;
        }
    }
    // Work summed over the processors, times of the slowest
    const scalar steps = returnReduce(particleSteps_, sumOp<scalar>());
    const scalar tEngine = returnReduce(timeEngine_, maxOp<scalar>());
    const scalar tForces = returnReduce(timeForces_, maxOp<scalar>());
    const scalar tLocate = returnReduce(timeLocate_, maxOp<scalar>());
    const scalar tHalo = returnReduce(timeHalo_, maxOp<scalar>());
    const scalar tAll =
        returnReduce(timeForces_ + timeEngine_ + timeLocate_ + timeHalo_, maxOp<scalar>());
    if (tAll > 0)
    {
        Info<< "    particle-steps           " << steps << " in "
            << tAll << " s (" << steps/tAll << " per s): DEM engine "
            << tEngine << " s, fluid forces and injection " << tForces
            << " s, cell search " << tLocate << " s";
        if (halo_)
        {
            const scalar nSub = max(scalar(nSubStepsAll_), scalar(1));
            Info<< nl << "    processor messages       "
                << returnReduce(halo_->messagesSent(), sumOp<scalar>())
                << " (" << returnReduce(halo_->messagesSent(), sumOp<scalar>())/nSub
                << " per sub-step), bytes "
                << returnReduce(halo_->bytesSent(), sumOp<scalar>())
                << " (" << returnReduce(halo_->bytesSent(), sumOp<scalar>())/nSub
                << " per sub-step; " << nSubStepsAll_ << " sub-steps, "
                << returnReduce(nRefreshes_, maxOp<label>()) << " refreshes)";
            Info<< nl << "    moves between processors "
                << returnReduce(nMigrated_, sumOp<label>()) << ", of them "
                << returnReduce(nWallMoves_, sumOp<label>())
                << " during a wall contact (which ends there and starts anew)";
            Info<< nl << "    refreshes "
                << returnReduce(timeRefresh_, maxOp<scalar>())
                << " s, the all-reduce of the refresh decision (with the"
                << " waiting for the slowest processor) "
                << returnReduce(timeWait_, maxOp<scalar>()) << " s";
            Info<< nl << "    processor exchanges " << tHalo << " s (moves, ghost"
                << " lists, and the waiting for the slowest processor; the"
                << " ghosts' motion is in the engine's time)";
        }
        Info<< nl;
    }
    if (erosion_)
    {
        forAll(wallPatches_, wi)
        {
            erosion::PatchTotals t = erosion_->totals(int(wi));
            Info<< "    " << mesh_.boundaryMesh()[wallPatches_[wi]].name()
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
