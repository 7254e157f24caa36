/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Class
    Foam::demWalls

Description
    The DEM walls of the mesh: every wall patch (and every patch that 'walls'
    names literally) becomes an engine wall patch of its faces, with its wall
    material and velocity.

    Face numbering: engine wall patch wi holds the faces of mesh patch
    patches()[wi] of this processor first (in the patch's order), then, in a
    decomposed run, the wall faces of the neighbours within the halo width,
    whose points are merged with ours where they coincide (a sphere on the
    seam feels one smooth surface). remoteFaces(wi)[k] names the owner
    (neighbour index, face) of face nLocalFaces(wi) + k.

\*---------------------------------------------------------------------------*/

#ifndef demWalls_H
#define demWalls_H

#include "fvMesh.H"

#include "demSettings.H"
#include "processorHalo.H"
#include "dem/Engine.hpp"

#include <utility>
#include <vector>

namespace Foam
{

class demWalls
{
    const fvMesh& mesh_;

    //- Mesh patch index of engine patch wi
    labelList patches_;
    //- Engine patch of each mesh patch (-1 if not a wall)
    labelList engineOfPatch_;
    //- The walls entry of each engine patch
    std::vector<demSettings::wall> walls_;

    labelList nLocalFaces_;
    std::vector<std::vector<std::pair<label, label>>> remoteFaces_;
    //- Face areas of each engine patch (local, then remote) [m2]
    std::vector<std::vector<double>> areas_;

public:

    //- The wall patches of the mesh
    demWalls(const fvMesh& mesh, const demSettings& settings);

    //- Add the engine wall patches (with the neighbours' faces of the halo
    //  in a decomposed run)
    void addTo(dem::Engine& engine, const processorHalo* halo);

    label size() const { return patches_.size(); }
    const labelList& patches() const { return patches_; }
    //- Engine patch of mesh patch patchi (-1: not a DEM wall)
    label engineOf(label patchi) const { return engineOfPatch_[patchi]; }
    const demSettings::wall& wall(label wi) const { return walls_[wi]; }
    const word& name(label wi) const;

    label nLocalFaces(label wi) const { return nLocalFaces_[wi]; }
    const std::vector<std::pair<label, label>>& remoteFaces(label wi) const
    {
        return remoteFaces_[wi];
    }
    const std::vector<double>& faceAreas(label wi) const { return areas_[wi]; }

    //- Add the values of the neighbours' faces held here (vals[field][wi],
    //  local then remote faces) to their owners' local faces (collective)
    void addRemote
    (
        List<std::vector<std::vector<double>>>& vals,
        const processorHalo& halo
    ) const;
};

} // End namespace Foam

#endif
