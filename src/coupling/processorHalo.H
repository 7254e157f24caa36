/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Class
    Foam::processorHalo

Description
    What one processor of a decomposed run knows of the subdomains around it,
    for the particles: the neighbouring processors, the cells of theirs that
    lie within a halo width of its own subdomain (their bounding boxes and
    face planes, so that a particle that left this subdomain is found in the
    neighbour's cell it entered, and a particle near the boundary is sent as a
    ghost to every neighbour it may touch), and their wall faces within the
    halo width (so that a particle touches a wall face owned by a neighbour as
    in a serial run).

    The set-up exchanges, once, the bounding boxes of the cells near the
    processor boundaries of every processor (an all-gather of boxes, no
    particle data); afterwards every message goes to a neighbour only:
    exchange() sends each neighbour a buffer, with a first round of sizes.

    Subdomains may have any shape (simple, hierarchical, a manual
    cell-to-processor list that scatters cells irregularly): a neighbour is
    any processor whose cells come within the halo width of this one's,
    whether or not they share a face.

\*---------------------------------------------------------------------------*/

#ifndef processorHalo_H
#define processorHalo_H

#include "fvMesh.H"

#include <cstring>
#include <memory>
#include <vector>

namespace Foam
{

class processorHalo
{
public:

    //- The tags of the messages between neighbours (exchange() uses tag and
    //  tag + 1: sizes, then data)
    enum messageTag : int
    {
        haloSetUp = 7101,       //!< the registry of the neighbours' cells
        migration = 7201,       //!< particles that change processor
        ghostLists = 7301,      //!< the ghosts of a refresh
        ghostMotion = 7401,     //!< the ghosts' motion of a sub-step
        remoteErosion = 7501,   //!< erosion of the neighbours' faces held here
        strayCells = 7601       //!< the strays' cells and diameters there
    };

    //- A wall face of a neighbour, within the halo width of this subdomain
    struct remoteWallFace
    {
        label nbr;                  //!< index into procs()
        label patch;                //!< mesh patch index (the same on all)
        label face;                 //!< the face's index in the owner's patch
        std::vector<point> points;  //!< polygon
    };

    //- Byte buffers: append and read plain values
    using buffer = std::vector<char>;

    template<class T>
    static void put(buffer& b, const T& v)
    {
        const std::size_t n = b.size();
        b.resize(n + sizeof(T));
        std::memcpy(b.data() + n, static_cast<const void*>(&v), sizeof(T));
    }

    template<class T>
    static T get(const buffer& b, std::size_t& pos)
    {
        T v;
        std::memcpy(static_cast<void*>(&v), b.data() + pos, sizeof(T));
        pos += sizeof(T);
        return v;
    }

private:

    const fvMesh& mesh_;
    const scalar width_;

    //- Neighbouring processors (ascending)
    labelList procs_;

    // Registry of the neighbours' cells near this subdomain

        std::vector<label> cellNbr_;        //!< index into procs_
        std::vector<label> cellId_;         //!< cell index on its owner
        std::vector<point> cellMin_, cellMax_;
        std::vector<label> faceStart_;      //!< faces of cell k: [start k, start k+1)
        std::vector<point> faceCentre_;
        std::vector<vector> faceArea_;      //!< pointing out of the cell

    std::vector<remoteWallFace> walls_;

    //- Messages and bytes this processor sent since the set-up
    mutable double messages_ = 0;
    mutable double bytes_ = 0;

    //- Per cell of this processor: within the halo width of a processor face
    std::vector<char> nearCell_;

    //- Boxes in a hash grid, for overlap queries (processorHalo.C)
    class boxIndex;

    //- The registry boxes grown by the halo width
    std::unique_ptr<boxIndex> registry_;
    mutable std::vector<label> candidates_;

    //- This processor's cells within the halo width of a processor face,
    //  with their bounding boxes
    struct nearSet
    {
        std::vector<label> cells;
        std::vector<point> lo, hi;
    };

    nearSet findNearCells() const;

    //- The processors with a near cell within the halo width of one of ours
    //  (allBoxes: every processor's near cells' boxes, lo and hi in turn)
    labelList findNeighbours
    (
        const nearSet& near,
        const List<pointField>& allBoxes
    ) const;

    //- What a neighbour with near-cell boxes theirBoxes needs of ours: our
    //  near cells within the width (boxes, face planes) and our wall faces
    void packFor
    (
        const pointField& theirBoxes,
        const nearSet& near,
        const labelList& wallPatches,
        buffer& s
    ) const;

    //- The registry cells and wall faces from neighbour k
    void unpackFrom(label k, const buffer& r);

public:

    //- Set up for a halo width [m] and the mesh patches that are DEM walls
    processorHalo(const fvMesh& mesh, scalar width, const labelList& wallPatches);

    ~processorHalo();

    scalar width() const { return width_; }
    const labelList& procs() const { return procs_; }
    const std::vector<remoteWallFace>& remoteWalls() const { return walls_; }

    double messagesSent() const { return messages_; }
    double bytesSent() const { return bytes_; }

    //- Cell celli of this processor is within the halo width of a processor
    //  face: only a particle in such a cell can be a ghost elsewhere
    bool nearBoundary(label celli) const { return nearCell_[celli] != 0; }

    //- The neighbours (indices into procs()) with a cell within the halo
    //  width of x, as a bit set of procs().size() entries
    void targets(const point& x, std::vector<char>& nbrs) const;

    //- The neighbour (index into procs()) and its cell holding x, or
    //  (-1, -1) when no registry cell holds it
    std::pair<label, label> findRemote(const point& x) const;

    //- Send send[k] to procs()[k] and receive recv[k] from it (two rounds:
    //  sizes, then data); collective over the neighbours
    void exchange
    (
        const std::vector<buffer>& send,
        std::vector<buffer>& recv,
        messageTag tag
    ) const;

    //- The same when every size is known on both sides (recv[k] sized)
    void exchangeSized
    (
        const std::vector<buffer>& send,
        std::vector<buffer>& recv,
        int tag
    ) const;
};

} // End namespace Foam

#endif
