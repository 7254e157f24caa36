/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "processorHalo.H"
#include "processorPolyPatch.H"
#include "PstreamReduceOps.H"
#include "UIPstream.H"
#include "UOPstream.H"

#include "dem/Grid.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

using namespace Foam;

class Foam::processorHalo::boxIndex
{
    scalar h_;
    point o_;
    dem::CellMap<std::vector<label>> cells_;
    std::vector<point> lo_, hi_;

    void range(const point& lo, const point& hi, dem::CellKey& a, dem::CellKey& b) const
    {
        a = dem::cellKey(lo, o_, h_);
        b = dem::cellKey(hi, o_, h_);
    }

public:

    boxIndex(const std::vector<point>& lo, const std::vector<point>& hi, scalar minH)
    :
        h_(minH), o_(Zero), lo_(lo), hi_(hi)
    {
        if (lo.empty()) return;
        // Spacing: the halo width or the median box size, the larger
        std::vector<scalar> ext(lo.size());
        point gLo = lo[0];
        for (std::size_t k = 0; k < lo.size(); ++k)
        {
            ext[k] = cmptMax(hi[k] - lo[k]);
            gLo = min(gLo, lo[k]);
        }
        std::nth_element(ext.begin(), ext.begin() + ext.size()/2, ext.end());
        h_ = max(minH, ext[ext.size()/2]);
        h_ = max(h_, VSMALL);
        o_ = gLo;
        for (std::size_t k = 0; k < lo.size(); ++k)
        {
            dem::CellKey a, b;
            range(lo[k], hi[k], a, b);
            for (std::int64_t i = a[0]; i <= b[0]; ++i)
            for (std::int64_t j = a[1]; j <= b[1]; ++j)
            for (std::int64_t l = a[2]; l <= b[2]; ++l)
            {
                cells_[{{i, j, l}}].push_back(label(k));
            }
        }
    }

    //- Indices of the boxes that overlap [lo, hi]
    void overlapping(const point& lo, const point& hi, std::vector<label>& out) const
    {
        out.clear();
        if (lo_.empty()) return;
        dem::CellKey a, b;
        range(lo, hi, a, b);
        for (std::int64_t i = a[0]; i <= b[0]; ++i)
        for (std::int64_t j = a[1]; j <= b[1]; ++j)
        for (std::int64_t l = a[2]; l <= b[2]; ++l)
        {
            const auto it = cells_.find({{i, j, l}});
            if (it == cells_.end()) continue;
            for (const label k : it->second)
            {
                bool over = true;
                for (int d = 0; d < 3 && over; ++d)
                {
                    over = lo_[k][d] <= hi[d] && lo[d] <= hi_[k][d];
                }
                if (over) out.push_back(k);
            }
        }
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
    }

    bool any(const point& lo, const point& hi) const
    {
        std::vector<label> out;
        overlapping(lo, hi, out);
        return !out.empty();
    }
};


namespace
{

void faceBox(const face& f, const pointField& pts, point& lo, point& hi)
{
    lo = pts[f[0]];
    hi = pts[f[0]];
    for (const label p : f)
    {
        lo = min(lo, pts[p]);
        hi = max(hi, pts[p]);
    }
}

void cellBox(const fvMesh& mesh, label c, point& lo, point& hi)
{
    const pointField& pts = mesh.points();
    const labelList& cp = mesh.cellPoints()[c];
    lo = pts[cp[0]];
    hi = pts[cp[0]];
    for (const label p : cp)
    {
        lo = min(lo, pts[p]);
        hi = max(hi, pts[p]);
    }
}

} // namespace


// * * * * * * * * * * * * * * Private Functions  * * * * * * * * * * * * * //

Foam::processorHalo::nearSet Foam::processorHalo::findNearCells() const
{
    const polyBoundaryMesh& bm = mesh_.boundaryMesh();
    const pointField& pts = mesh_.points();
    const vector grow(width_, width_, width_);

    // The processor faces, grown by the halo width
    std::vector<point> pfLo, pfHi;
    forAll(bm, patchi)
    {
        if (!isA<processorPolyPatch>(bm[patchi])) continue;
        const polyPatch& pp = bm[patchi];
        forAll(pp, fi)
        {
            point lo, hi;
            faceBox(pp[fi], pts, lo, hi);
            pfLo.push_back(lo - grow);
            pfHi.push_back(hi + grow);
        }
    }
    const boxIndex procFaces(pfLo, pfHi, width_);

    // This processor's cells within the halo width of a processor face
    nearSet near;
    for (label c = 0; c < mesh_.nCells(); ++c)
    {
        point lo, hi;
        cellBox(mesh_, c, lo, hi);
        if (procFaces.any(lo, hi))
        {
            near.cells.push_back(c);
            near.lo.push_back(lo);
            near.hi.push_back(hi);
        }
    }
    return near;
}


Foam::labelList Foam::processorHalo::findNeighbours
(
    const nearSet& near,
    const List<pointField>& allBoxes
) const
{
    // Processors with a near cell within the width of one of ours
    const vector grow(width_, width_, width_);
    std::vector<point> grownLo(near.lo.size()), grownHi(near.hi.size());
    for (std::size_t k = 0; k < near.lo.size(); ++k)
    {
        grownLo[k] = near.lo[k] - grow;
        grownHi[k] = near.hi[k] + grow;
    }
    const boxIndex mineGrown(grownLo, grownHi, width_);
    DynamicList<label> nbrs;
    for (label q = 0; q < Pstream::nProcs(); ++q)
    {
        if (q == Pstream::myProcNo()) continue;
        const pointField& b = allBoxes[q];
        for (label k = 0; 2*k + 1 < b.size(); ++k)
        {
            if (mineGrown.any(b[2*k], b[2*k + 1]))
            {
                nbrs.append(q);
                break;
            }
        }
    }
    labelList out;
    out.transfer(nbrs);
    return out;
}


void Foam::processorHalo::packFor
(
    const pointField& theirBoxes,
    const nearSet& near,
    const labelList& wallPatches,
    buffer& s
) const
{
    // Our near cells within the width of the neighbour's near cells, with
    // their face planes, and our wall faces within the width
    const vector grow(width_, width_, width_);
    std::vector<point> lo, hi;
    for (label m = 0; 2*m + 1 < theirBoxes.size(); ++m)
    {
        lo.push_back(theirBoxes[2*m] - grow);
        hi.push_back(theirBoxes[2*m + 1] + grow);
    }
    const boxIndex theirs(lo, hi, width_);
    const labelList& own = mesh_.faceOwner();
    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();
    std::vector<label> chosen;
    for (std::size_t m = 0; m < near.cells.size(); ++m)
    {
        if (theirs.any(near.lo[m], near.hi[m])) chosen.push_back(label(m));
    }
    put(s, label(chosen.size()));
    for (const label m : chosen)
    {
        const label c = near.cells[m];
        put(s, c);
        put(s, near.lo[m]);
        put(s, near.hi[m]);
        const cell& cf = mesh_.cells()[c];
        put(s, label(cf.size()));
        for (const label f : cf)
        {
            put(s, Cf[f]);
            put(s, own[f] == c ? Sf[f] : -Sf[f]);
        }
    }
    // Wall faces
    const polyBoundaryMesh& bm = mesh_.boundaryMesh();
    const pointField& pts = mesh_.points();
    label nWall = 0;
    buffer w;
    for (const label patchi : wallPatches)
    {
        const polyPatch& pp = bm[patchi];
        forAll(pp, fi)
        {
            const face& f = pp[fi];
            point flo, fhi;
            faceBox(f, pts, flo, fhi);
            if (!theirs.any(flo, fhi)) continue;
            ++nWall;
            put(w, patchi);
            put(w, label(fi));
            put(w, label(f.size()));
            for (const label p : f) put(w, pts[p]);
        }
    }
    put(s, nWall);
    s.insert(s.end(), w.begin(), w.end());
}


void Foam::processorHalo::unpackFrom(label k, const buffer& r)
{
    std::size_t pos = 0;
    const label nc = get<label>(r, pos);
    for (label m = 0; m < nc; ++m)
    {
        cellNbr_.push_back(k);
        cellId_.push_back(get<label>(r, pos));
        cellMin_.push_back(get<point>(r, pos));
        cellMax_.push_back(get<point>(r, pos));
        const label nf = get<label>(r, pos);
        for (label f = 0; f < nf; ++f)
        {
            faceCentre_.push_back(get<point>(r, pos));
            faceArea_.push_back(get<vector>(r, pos));
        }
        faceStart_.push_back(label(faceCentre_.size()));
    }
    const label nw = get<label>(r, pos);
    for (label m = 0; m < nw; ++m)
    {
        remoteWallFace wf;
        wf.nbr = k;
        wf.patch = get<label>(r, pos);
        wf.face = get<label>(r, pos);
        const label np = get<label>(r, pos);
        for (label p = 0; p < np; ++p) wf.points.push_back(get<point>(r, pos));
        walls_.push_back(std::move(wf));
    }
}


// * * * * * * * * * * * * * * * * Constructor  * * * * * * * * * * * * * * //

Foam::processorHalo::processorHalo
(
    const fvMesh& mesh,
    scalar width,
    const labelList& wallPatches
)
:
    mesh_(mesh),
    width_(width)
{
    // This processor's cells near a processor face
    const nearSet near = findNearCells();
    nearCell_.assign(mesh.nCells(), 0);
    for (const label c : near.cells) nearCell_[c] = 1;

    // Every processor's near cells' boxes (once, at the set-up)
    List<pointField> allBoxes(Pstream::nProcs());
    {
        pointField& mine = allBoxes[Pstream::myProcNo()];
        mine.setSize(2*near.lo.size());
        for (std::size_t k = 0; k < near.lo.size(); ++k)
        {
            mine[2*k] = near.lo[k];
            mine[2*k + 1] = near.hi[k];
        }
    }
    Pstream::gatherList(allBoxes);
    Pstream::scatterList(allBoxes);
    procs_ = findNeighbours(near, allBoxes);

    // To each neighbour what it needs of ours; from each what we need
    const label nNbr = procs_.size();
    std::vector<buffer> send(nNbr), recv;
    forAll(procs_, k)
    {
        packFor(allBoxes[procs_[k]], near, wallPatches, send[k]);
    }
    exchange(send, recv, haloSetUp);
    faceStart_.push_back(0);
    forAll(procs_, k)
    {
        unpackFrom(k, recv[k]);
    }

    // The registry boxes grown by the width, for the queries at a point
    const vector grow(width, width, width);
    std::vector<point> regLo(cellId_.size()), regHi(cellId_.size());
    for (std::size_t k = 0; k < cellId_.size(); ++k)
    {
        regLo[k] = cellMin_[k] - grow;
        regHi[k] = cellMax_[k] + grow;
    }
    registry_.reset(new boxIndex(regLo, regHi, width));
}


Foam::processorHalo::~processorHalo() = default;


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::processorHalo::targets(const point& x, std::vector<char>& nbrs) const
{
    nbrs.assign(procs_.size(), 0);
    registry_->overlapping(x, x, candidates_);
    const scalar w2 = sqr(width_);
    for (const label k : candidates_)
    {
        if (nbrs[cellNbr_[k]]) continue;
        // Distance from x to the box
        scalar d2 = 0;
        for (int d = 0; d < 3; ++d)
        {
            const scalar e =
                max(max(cellMin_[k][d] - x[d], x[d] - cellMax_[k][d]), scalar(0));
            d2 += e*e;
        }
        if (d2 < w2) nbrs[cellNbr_[k]] = 1;
    }
}


std::pair<label, label> Foam::processorHalo::findRemote(const point& x) const
{
    registry_->overlapping(x, x, candidates_);
    for (const label k : candidates_)
    {
        bool inBox = true;
        for (int d = 0; d < 3 && inBox; ++d)
        {
            inBox = x[d] >= cellMin_[k][d] && x[d] <= cellMax_[k][d];
        }
        if (!inBox) continue;
        // The face-plane test of polyMesh::pointInCell(FACE_PLANES)
        bool inside = true;
        for (label f = faceStart_[k]; f < faceStart_[k + 1] && inside; ++f)
        {
            inside = ((x - faceCentre_[f]) & faceArea_[f]) <= 0;
        }
        if (inside) return {cellNbr_[k], cellId_[k]};
    }
    return {-1, -1};
}


void Foam::processorHalo::exchange
(
    const std::vector<buffer>& send,
    std::vector<buffer>& recv,
    messageTag tag
) const
{
    const label n = procs_.size();
    std::vector<label> sendSize(n), recvSize(n, 0);
    for (label k = 0; k < n; ++k) sendSize[k] = label(send[k].size());
    const label start = UPstream::nRequests();
    for (label k = 0; k < n; ++k)
    {
        UIPstream::read
        (
            UPstream::commsTypes::nonBlocking, procs_[k],
            reinterpret_cast<char*>(&recvSize[k]), sizeof(label), tag
        );
    }
    for (label k = 0; k < n; ++k)
    {
        messages_ += 1;
        bytes_ += sizeof(label);
        UOPstream::write
        (
            UPstream::commsTypes::nonBlocking, procs_[k],
            reinterpret_cast<const char*>(&sendSize[k]), sizeof(label), tag
        );
    }
    UPstream::waitRequests(start);
    recv.resize(n);
    for (label k = 0; k < n; ++k) recv[k].resize(recvSize[k]);
    exchangeSized(send, recv, tag + 1);
}


void Foam::processorHalo::exchangeSized
(
    const std::vector<buffer>& send,
    std::vector<buffer>& recv,
    int tag
) const
{
    const label n = procs_.size();
    const label start = UPstream::nRequests();
    for (label k = 0; k < n; ++k)
    {
        if (recv[k].empty()) continue;
        UIPstream::read
        (
            UPstream::commsTypes::nonBlocking, procs_[k],
            recv[k].data(), std::streamsize(recv[k].size()), tag
        );
    }
    for (label k = 0; k < n; ++k)
    {
        if (send[k].empty()) continue;
        messages_ += 1;
        bytes_ += double(send[k].size());
        UOPstream::write
        (
            UPstream::commsTypes::nonBlocking, procs_[k],
            send[k].data(), std::streamsize(send[k].size()), tag
        );
    }
    UPstream::waitRequests(start);
}


// ************************************************************************* //
