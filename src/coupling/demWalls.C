/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "demWalls.H"
#include "surfaceFields.H"

#include <array>
#include <map>

using namespace Foam;

namespace
{

dem::Vec3 toEigen(const vector& v)
{
    return dem::Vec3(v.x(), v.y(), v.z());
}

//- Area of a polygon (fan of triangles)
scalar polygonArea(const std::vector<point>& pts)
{
    vector s(Zero);
    for (std::size_t k = 1; k + 1 < pts.size(); ++k)
    {
        s += 0.5*((pts[k] - pts[0]) ^ (pts[k + 1] - pts[0]));
    }
    return mag(s);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

demWalls::demWalls(const fvMesh& mesh, const demSettings& settings)
:
    mesh_(mesh),
    engineOfPatch_(mesh.boundaryMesh().size(), -1)
{
    const polyBoundaryMesh& bm = mesh.boundaryMesh();
    forAll(bm, patchi)
    {
        demSettings::wall w;
        if (settings.wallOf(bm[patchi], w))
        {
            engineOfPatch_[patchi] = patches_.size();
            patches_.append(patchi);
            walls_.push_back(w);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const word& demWalls::name(label wi) const
{
    return mesh_.boundaryMesh()[patches_[wi]].name();
}


void demWalls::addTo(dem::Engine& engine, const processorHalo* halo)
{
    const polyBoundaryMesh& bm = mesh_.boundaryMesh();
    nLocalFaces_.setSize(patches_.size());
    remoteFaces_.assign(patches_.size(), {});
    areas_.assign(patches_.size(), {});
    forAll(patches_, wi)
    {
        const polyPatch& pp = bm[patches_[wi]];
        std::vector<dem::Vec3> points(pp.nPoints());
        const pointField& lp = pp.localPoints();
        forAll(lp, i) points[i] = toEigen(lp[i]);
        std::vector<std::vector<int>> faces(pp.size());
        const faceList& lf = pp.localFaces();
        forAll(lf, fi)
        {
            faces[fi].assign(lf[fi].begin(), lf[fi].end());
        }
        nLocalFaces_[wi] = pp.size();
        const scalarField& a = mesh_.magSf().boundaryField()[patches_[wi]];
        areas_[wi].assign(a.begin(), a.end());
        if (halo)
        {
            using key = std::array<double, 3>;
            std::map<key, int> index;
            forAll(lp, i)
            {
                index.emplace(key{lp[i].x(), lp[i].y(), lp[i].z()}, int(i));
            }
            for (const auto& wf : halo->remoteWalls())
            {
                if (wf.patch != patches_[wi]) continue;
                std::vector<int> f;
                for (const point& x : wf.points)
                {
                    const key k{x.x(), x.y(), x.z()};
                    auto it = index.find(k);
                    if (it == index.end())
                    {
                        it = index.emplace(k, int(points.size())).first;
                        points.push_back(toEigen(x));
                    }
                    f.push_back(it->second);
                }
                faces.push_back(f);
                remoteFaces_[wi].push_back({wf.nbr, wf.face});
                areas_[wi].push_back(polygonArea(wf.points));
            }
        }
        const demSettings::wall& w = walls_[wi];
        const int ep =
            engine.addWallPatch(pp.name(), int(w.engineMaterial), points, faces);
        if (w.moves)
        {
            engine.setWallVelocity(ep, toEigen(w.velocity));
        }
    }
}


void demWalls::addRemote
(
    List<std::vector<std::vector<double>>>& vals,
    const processorHalo& halo
) const
{
    const label nNbr = halo.procs().size();
    const label nField = vals.size();
    std::vector<processorHalo::buffer> send(nNbr), recv;
    forAll(patches_, wi)
    {
        const label nLocal = nLocalFaces_[wi];
        const auto& remote = remoteFaces_[wi];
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
    halo.exchange(send, recv, processorHalo::remoteErosion);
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


// ************************************************************************* //
