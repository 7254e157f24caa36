/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "particleSources.H"
#include "FlatOutput.H"

#include <cmath>
#include <sstream>
#include <unordered_map>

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
    mesh_(mesh),
    region_(boundBox::invertedBox),
    dMax_(0),
    nRefusedWall_(0),
    nRefusedParticle_(0),
    nRefusedPath_(0)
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
    forAll(injectors_, i)
    {
        dMax_ = max(dMax_, injectors_[i].maxDiameter());
        const treeBoundBox bb = injectors_[i].placementBox();
        if (bb.valid())
        {
            region_.add(bb);
        }
    }
    if (region_.valid())
    {
        region_.min() -= vector::uniform(2*dMax_);
        region_.max() += vector::uniform(2*dMax_);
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


void particleSources::summary() const
{
    const label nWall = returnReduce(nRefusedWall_, sumOp<label>());
    const label nParticle = returnReduce(nRefusedParticle_, sumOp<label>());
    const label nPath = returnReduce(nRefusedPath_, sumOp<label>());
    if (nWall + nParticle + nPath > 0)
    {
        Info<< "demCloud injection: " << nWall + nParticle + nPath
            << " places refused and drawn again (touching a wall " << nWall
            << ", overlapping a particle " << nParticle;
        if (nPath > 0)
        {
            Info<< ", within reach of a coasting particle's step " << nPath;
        }
        Info<< ")" << endl;
    }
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
    // The particles a new one may touch: those near the injectors and those
    // placed before it in this call, in a hash of cubes of the largest
    // diameter; built at the first place to check
    struct nearby
    {
        std::vector<point> x;
        std::vector<scalar> r;
        std::vector<label> id;
        std::unordered_map<long long, std::vector<label>> cubes;
        scalar h = 0;
        bool built = false;

        long long key(label i, label j, label k) const
        {
            return (static_cast<long long>(i) & 0x1fffff)
                | ((static_cast<long long>(j) & 0x1fffff) << 21)
                | ((static_cast<long long>(k) & 0x1fffff) << 42);
        }
        label cube(scalar c) const { return label(std::floor(c/h)); }
        void add(const point& p, scalar rp, label idp)
        {
            const label n = label(x.size());
            x.push_back(p);
            r.push_back(rp);
            id.push_back(idp);
            cubes[key(cube(p.x()), cube(p.y()), cube(p.z()))].push_back(n);
        }
    } near;
    near.h = max(dMax_, SMALL);

    const auto buildNearby = [this, &near, &engine]()
    {
        near.built = true;
        const auto& x = engine.positions();
        const auto& r = engine.radii();
        const auto& ids = engine.ids();
        const std::size_t n = engine.ownedCount();
        for (std::size_t i = 0; i < n; ++i)
        {
            // A coasting particle's position is that of its step's end: the
            // engine keeps new particles out of its way (multirateRoomFor)
            if (engine.multirateCoasting(i)) continue;
            const point p(x[i].x(), x[i].y(), x[i].z());
            if (region_.contains(p))
            {
                near.add(p, r[i], label(ids[i]));
            }
        }
    };

    // The surface walls' triangles (a range each, after the mesh walls')
    // and boxes, at their place of this call; built at the first place to
    // check
    struct surfaceBoxes
    {
        struct box
        {
            std::size_t first, end;
            dem::Vec3 lo, hi;
        };
        std::vector<box> boxes;
        bool built = false;

        //- The surfaces are the last patches: their triangles the last
        //  ones, from the end back to the first of a mesh wall
        void build(const dem::WallMesh& wm, label nMeshWalls)
        {
            built = true;
            std::size_t first = wm.nTriangles();
            while (first > 0 && wm.patchOf[first - 1] >= nMeshWalls)
            {
                --first;
            }
            for (std::size_t t = first; t < wm.nTriangles(); ++t)
            {
                if (t == first || wm.patchOf[t] != wm.patchOf[t - 1])
                {
                    boxes.push_back({t, t, wm.a[t], wm.a[t]});
                }
                box& b = boxes.back();
                b.end = t + 1;
                for (const dem::Vec3* v : {&wm.a[t], &wm.b[t], &wm.c[t]})
                {
                    b.lo = b.lo.cwiseMin(*v);
                    b.hi = b.hi.cwiseMax(*v);
                }
            }
        }
    } surfaces;

    particleInjector* current = nullptr;
    const particleInjector::acceptFunction clearOfWallsAndParticles =
        [this, &walls, &engine, &surfaces, &near, &buildNearby, &current]
        (const point& x, scalar d, label celli)
        {
            const scalar r = 0.5*d;
            const polyBoundaryMesh& bm = mesh_.boundaryMesh();
            const pointField& pts = mesh_.points();

            // Walls: the wall faces of every cell within r of x (a walk from
            // celli over the cells whose points come within r of x)
            std::vector<label> todo(1, celli);
            std::vector<label> seen(1, celli);
            while (!todo.empty())
            {
                const label c = todo.back();
                todo.pop_back();
                for (const label facei : mesh_.cells()[c])
                {
                    if (mesh_.isInternalFace(facei)) continue;
                    const label patchi = bm.whichPatch(facei);
                    if (walls.engineOf(patchi) < 0) continue;
                    const pointHit h = mesh_.faces()[facei].nearestPoint(x, pts);
                    if (h.distance() < (1 - injectionOverlap)*r)
                    {
                        std::ostringstream os;
                        os  << "touches the wall patch '" << bm[patchi].name()
                            << "' (face " << facei - bm[patchi].start()
                            << "): its centre is " << h.distance()
                            << " m from it, less than its radius " << r << " m";
                        current->refused(os.str());
                        ++nRefusedWall_;
                        return false;
                    }
                }
                for (const label nb : mesh_.cellCells()[c])
                {
                    bool known = false;
                    for (const label s : seen) known = known || s == nb;
                    if (known) continue;
                    seen.push_back(nb);
                    // Nearer than r to x: one of its points is, or x is
                    // inside the sphere around the cell's centre
                    const scalar reach = r + mag(mesh_.C()[nb] - mesh_.C()[c]);
                    if (magSqr(mesh_.C()[nb] - x) < sqr(reach))
                    {
                        todo.push_back(nb);
                    }
                }
            }

            // Surface walls (surfaceWalls): the engine's triangles of the
            // patches after the mesh's, at their present place, of each
            // surface whose box comes within r of x
            if (!surfaces.built)
            {
                surfaces.build(engine.walls(), walls.size());
            }
            const dem::WallMesh& wm = engine.walls();
            const dem::Vec3 xe(x.x(), x.y(), x.z());
            for (const auto& sb : surfaces.boxes)
            {
                const bool far =
                    ((sb.lo.array() - r) > xe.array()).any()
                 || ((sb.hi.array() + r) < xe.array()).any();
                for (std::size_t t = sb.first; !far && t < sb.end; ++t)
                {
                    const dem::TrianglePoint cp = dem::closestPointOnTriangle
                    (
                        xe, wm.a[t], wm.b[t], wm.c[t], wm.normal[t]
                    );
                    const scalar dist = (cp.point - xe).norm();
                    if (dist < (1 - injectionOverlap)*r)
                    {
                        std::ostringstream os;
                        os  << "touches the surface wall '"
                            << wm.patches[wm.patchOf[t]].name
                            << "' (triangle " << wm.faceOf[t]
                            << "): its centre is " << dist
                            << " m from it, less than its radius " << r
                            << " m";
                        current->refused(os.str());
                        ++nRefusedWall_;
                        return false;
                    }
                }
            }

            // Particles
            if (!near.built) buildNearby();
            const label ci = near.cube(x.x());
            const label cj = near.cube(x.y());
            const label ck = near.cube(x.z());
            for (label i = ci - 1; i <= ci + 1; ++i)
            for (label j = cj - 1; j <= cj + 1; ++j)
            for (label k = ck - 1; k <= ck + 1; ++k)
            {
                const auto it = near.cubes.find(near.key(i, j, k));
                if (it == near.cubes.end()) continue;
                for (const label n : it->second)
                {
                    const scalar delta = r + near.r[n] - mag(x - near.x[n]);
                    const scalar rMin = min(r, near.r[n]);
                    if (delta > injectionOverlap*rMin)
                    {
                        std::ostringstream os;
                        os  << "overlaps ";
                        if (near.id[n] >= 0)
                        {
                            os  << "particle " << near.id[n];
                        }
                        else
                        {
                            os  << "the particle placed before it";
                        }
                        os  << " at (" << near.x[n].x() << " "
                            << near.x[n].y() << " " << near.x[n].z()
                            << ") by " << delta << " m = "
                            << 100*delta/rMin << " % of the smaller radius"
                            << " (allowed " << 100*injectionOverlap << " %)";
                        current->refused(os.str());
                        ++nRefusedParticle_;
                        return false;
                    }
                }
            }
            // Multirate: out of reach of every coasting particle's step
            std::int64_t blocking = -1;
            if (!engine.multirateRoomFor(dem::Vec3(x.x(), x.y(), x.z()), r, &blocking))
            {
                std::ostringstream os;
                os  << "lies where it could reach particle " << blocking
                    << " before that one's long step ends";
                current->refused(os.str());
                ++nRefusedPath_;
                return false;
            }
            return true;
        };

    std::vector<particleInjector::newParticle> list;
    forAll(injectors_, ii)
    {
        list.clear();
        current = &injectors_[ii];
        // Each place accepted joins the particles the next ones may touch
        const particleInjector::acceptFunction accept =
            [&clearOfWallsAndParticles, &near]
            (const point& x, scalar d, label celli)
            {
                if (!clearOfWallsAndParticles(x, d, celli)) return false;
                near.add(x, 0.5*d, -1);
                return true;
            };
        injectors_[ii].inject(t, dt, U, accept, list);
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
