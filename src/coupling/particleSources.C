/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "particleSources.H"
#include "FlatOutput.H"

using namespace Foam;

namespace
{

dem::Vec3 toEigen(const vector& v)
{
    return dem::Vec3(v.x(), v.y(), v.z());
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

particleSources::particleSources
(
    const fvMesh& mesh,
    const demSettings& settings
)
:
    mesh_(mesh)
{
    const dictionary& inj = settings.injection();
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
        const label mi = settings.particleMaterial(mat);
        if (mi < 0)
        {
            FatalIOErrorInFunction(d)
                << "Unknown particle material '" << mat << "' in "
                << d.name() << nl << "    particleMaterials: "
                << flatOutput(settings.particleMaterials())
                << exit(FatalIOError);
        }
        const label i = injectors_.size();
        injectors_.setSize(i + 1);
        injectors_.set
        (
            i,
            particleInjector::New
            (
                e.keyword(), d, mesh, mi, settings.materials()[mi].density
            )
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

label particleSources::numberPositions()
{
    label first = 0;
    forAll(injectors_, i)
    {
        auto* p = dynamic_cast<positionsInjector*>(&injectors_[i]);
        if (p)
        {
            p->setFirstId(first);
            first += p->size();
        }
    }
    return first;
}


std::pair<scalar, scalar> particleSources::diameterRange() const
{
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
    return {dMax, dMin};
}


scalar particleSources::maxSpeedToCome(const volVectorField& U) const
{
    scalar v = 0;
    forAll(injectors_, i)
    {
        v = max(v, injectors_[i].maxSpeedToCome(U));
    }
    return returnReduce(v, maxOp<scalar>());
}


std::vector<double> particleSources::minRadiusToCome(label nMaterials) const
{
    std::vector<double> minRadius(nMaterials, 0.0);
    forAll(injectors_, i)
    {
        const scalar r = 0.5*injectors_[i].minDiameterToCome();
        double& rm = minRadius[std::size_t(injectors_[i].material())];
        if (r > 0 && (rm <= 0 || r < rm)) rm = r;
    }
    return minRadius;
}


void particleSources::inject
(
    scalar t,
    scalar dt,
    const volVectorField& U,
    const demWalls& walls,
    dem::Engine& engine,
    const insertedFunction& inserted
)
{
    const particleInjector::acceptFunction clearOfWalls =
        [this, &walls](const point& x, scalar d, label celli)
        {
            const scalar r = 0.5*d;
            const polyBoundaryMesh& bm = mesh_.boundaryMesh();
            auto clear = [&](label c)
            {
                for (const label facei : mesh_.cells()[c])
                {
                    if (mesh_.isInternalFace(facei)) continue;
                    if (walls.engineOf(bm.whichPatch(facei)) < 0) continue;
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
        injectors_[ii].inject(t, dt, U, clearOfWalls, list);
        const int mat = int(injectors_[ii].material());
        for (const auto& np : list)
        {
            engine.insertParticle
            (
                toEigen(np.x), 0.5*np.d, mat, toEigen(np.v),
                dem::Vec3::Zero(), np.id
            );
            inserted(engine.ownedCount() - 1, np);
        }
    }
}


// ************************************************************************* //
