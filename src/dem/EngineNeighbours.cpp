// dem::Engine, neighbour search: cell lists over the particles' bounding box,
// sorting by cell, the half pair list with its tangential histories, the
// wall list (candidate triangles of each particle).
#include "dem/EngineInternal.hpp"
#include "dem/Grid.hpp"

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace dem {

namespace {

using detail::fail;

// The candidates k0 <= k < n (positions cx, cy, cz, radii cr, indices cj)
// within the cut-off ri + cr[k] + sk of the particle at (xi, yi, zi), in
// their order, to out; a candidate j >= ghostFrom is left out. Branch-free:
// a cell holds one or two particles, the tests of a particle's 14 cells are
// one loop.
__attribute__((target_clones("avx512f", "avx2", "default")))
std::size_t closeCandidates
(
    const double* __restrict cx, const double* __restrict cy, const double* __restrict cz,
    const double* __restrict cr, const std::int32_t* __restrict cj, std::size_t k0, std::size_t n,
    double xi, double yi, double zi, double ri, double sk, std::int32_t ghostFrom,
    std::uint8_t* __restrict hit, std::int32_t* __restrict out
)
{
    for (std::size_t k = k0; k < n; ++k)
    {
        const double dx = cx[k] - xi, dy = cy[k] - yi, dz = cz[k] - zi;
        const double cut = ri + cr[k] + sk;
        hit[k] = static_cast<std::uint8_t>((dx*dx + dy*dy + dz*dz < cut*cut) & (cj[k] < ghostFrom));
    }
    std::size_t m = 0;
    for (std::size_t k = k0; k < n; ++k)
    {
        out[m] = cj[k];
        m += hit[k];
    }
    return m;
}

} // namespace

// ========================================================= neighbour search

void Engine::invalidate()
{
    if (listValid_) extractHistories();
    listValid_ = false;
}

void Engine::extractHistories()
{
    std::size_t k = 0;
    for (std::size_t i = 0; i < nbCount_.size(); ++i)
    {
        for (const std::size_t end = k + nbCount_[i]; k < end; ++k)
        {
            const Neighbour& e = nb_[k];
            if (e.xi[0] != 0.0f || e.xi[1] != 0.0f || e.xi[2] != 0.0f)
                pending_.push_back({static_cast<std::int32_t>(i), e.j, {e.xi[0], e.xi[1], e.xi[2]}});
        }
    }
    nb_.clear();
    wallList_.clear();
    listValid_ = false;
}

void Engine::sortParticles(const CellGrid& grid)
{
    // The owned particles only: ghosts keep their places at the end (their
    // owners send their motion in that order)
    const std::size_t np = x_.size();
    const std::size_t no = nOwned_;
    std::vector<std::int32_t> cell(no);
    const std::size_t nCells = grid.cellCount();
    std::vector<std::int32_t> start(nCells + 1, 0);
    for (std::size_t i = 0; i < no; ++i)
    {
        cell[i] = grid.indexOf(x_[i]);
        ++start[cell[i] + 1];
    }
    for (std::size_t c = 0; c < nCells; ++c) start[c + 1] += start[c];
    std::vector<std::int32_t> perm(np), inv(np);
    for (std::size_t i = 0; i < no; ++i)
    {
        const std::int32_t k = start[cell[i]]++;
        perm[k] = static_cast<std::int32_t>(i);
    }
    for (std::size_t i = no; i < np; ++i) perm[i] = static_cast<std::int32_t>(i);
    if (sortKey_)
    {
        // The caller's key first (its cell, say), the grid order within one
        // key; unkeyed particles (key < 0) last
        const ParticleArray<std::int32_t>& key = *sortKey_;
        std::int32_t maxKey = -1;
        for (std::size_t i = 0; i < no; ++i) maxKey = std::max(maxKey, key[i]);
        if (maxKey < 0 || static_cast<std::size_t>(maxKey) < 4*no + 4096)
        {
            // Counting sort (stable): the keys are cells, fewer than a few per particle
            const std::size_t nk = static_cast<std::size_t>(maxKey) + 2;   // the last: unkeyed
            std::vector<std::int32_t> kStart(nk + 1, 0), byKey(no);
            const auto slot = [&](std::int32_t i)
            {
                return key[i] < 0 ? nk - 1 : static_cast<std::size_t>(key[i]);
            };
            for (std::size_t i = 0; i < no; ++i) ++kStart[slot(static_cast<std::int32_t>(i)) + 1];
            for (std::size_t k = 0; k < nk; ++k) kStart[k + 1] += kStart[k];
            for (std::size_t k = 0; k < no; ++k) byKey[kStart[slot(perm[k])]++] = perm[k];
            std::copy(byKey.begin(), byKey.end(), perm.begin());
        }
        else
        {
            auto rank = [&key](std::int32_t i)
            {
                return key[i] < 0 ? std::numeric_limits<std::int32_t>::max() : key[i];
            };
            std::stable_sort(perm.begin(), perm.begin() + no, [&](std::int32_t a, std::int32_t b)
            {
                return rank(a) < rank(b);
            });
        }
    }
    for (std::size_t k = 0; k < np; ++k) inv[perm[k]] = static_cast<std::int32_t>(k);
    bool identity = true;
    for (std::size_t k = 0; k < np && identity; ++k) identity = perm[k] == static_cast<std::int32_t>(k);
    if (identity) return;

    forEachParticleArray(*this, [&](auto&& a) { a.permute(perm); });
    for (PendingHistory& p : pending_)
    {
        p.i = inv[p.i];
        p.j = inv[p.j];
    }
    for (WallContact& c : contacts_) c.particle = inv[c.particle];
    // Keep the wall contacts sorted by particle (with their histories).
    std::vector<std::size_t> order(contacts_.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t p, std::size_t q)
    {
        return contacts_[p].particle < contacts_[q].particle;
    });
    std::vector<WallContact> cs(contacts_.size());
    std::vector<Vec3> xs(contacts_.size());
    for (std::size_t k = 0; k < order.size(); ++k)
    {
        cs[k] = contacts_[order[k]];
        xs[k] = contactXi_[order[k]];
    }
    contacts_.swap(cs);
    contactXi_.swap(xs);
    if (reorderHook_) reorderHook_(inv);
}

void Engine::rebuild()
{
    const auto t0 = std::chrono::steady_clock::now();
    if (listValid_) extractHistories();
    const std::size_t np = x_.size();
    if (!walls_.finalized())
    {
        walls_.finalize(settings_.wallSmoothAngleDeg*contact::pi/180);
        wallDispAtBuild_.assign(walls_.nPatches(), Vec3::Zero());
    }
    const CellGrid grid = buildGrid();

    if (x_.capacity() > np + np/4 + 64)
        forEachParticleArray(*this, [](auto&& a) { a.shrinkToFit(); });
    // (the owned particles: ghosts keep their order, their owners send their
    // motion in it; not during a multirate block: its callers hold the
    // indices of the step)
    const bool sorted = settings_.sortParticles && nOwned_ > 0 && !mr_.active;
    if (sorted) sortParticles(grid);

    // Cell ranges of the (now sorted) particles; unsorted: a cell-ordered index.
    const std::size_t nCells = grid.cellCount();
    std::vector<std::int32_t> cellOf(np), cellStart(nCells + 1, 0), order(np);
    for (std::size_t i = 0; i < np; ++i)
    {
        cellOf[i] = grid.indexOf(x_[i]);
        ++cellStart[cellOf[i] + 1];
    }
    for (std::size_t c = 0; c < nCells; ++c) cellStart[c + 1] += cellStart[c];
    {
        std::vector<std::int32_t> fill(cellStart.begin(), cellStart.end() - 1);
        for (std::size_t i = 0; i < np; ++i) order[fill[cellOf[i]]++] = static_cast<std::int32_t>(i);
    }

    buildPairList(grid, cellOf, cellStart, order);
    // The list was filled in cell order; store it in particle order (which
    // is cell order only when sorted by the grid alone, without ghosts).
    if (!sorted || sortKey_ || nOwned_ < np) storePairListByParticle(order);
    if (nb_.capacity() > nb_.size() + nb_.size()/4 + 1024) nb_.shrink_to_fit();
    storeBuildPositions(grid.origin);
    restoreHistories();

    buildWallList(grid, cellStart, order);
    for (std::size_t p = 0; p < walls_.nPatches(); ++p) wallDispAtBuild_[p] = walls_.patches[p].displacement;
    listValid_ = true;
    ++builds_;
    buildSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

CellGrid Engine::buildGrid()
{
    // Grid over the particles' bounding box, cells >= the largest cut-off.
    const std::size_t np = x_.size();
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
    double rMax = 0, rMin = std::numeric_limits<double>::infinity();
    if (np > 0)
    {
        lo = hi = x_[0];
        for (std::size_t i = 0; i < np; ++i)
        {
            if (!x_[i].allFinite()) numericalTrouble(i);
            lo = lo.cwiseMin(x_[i]);
            hi = hi.cwiseMax(x_[i]);
            rMax = std::max(rMax, r_[i]);
            rMin = std::min(rMin, r_[i]);
        }
    }
    if (skin_ <= 0) skin_ = settings_.skin > 0 ? settings_.skin : (np > 0 ? 0.5*rMin : 0.0);
    return CellGrid::covering(lo, hi, std::max(2*rMax + skin_, 1e-300),
        std::max(8.0*static_cast<double>(np), 4096.0));
}

void Engine::buildPairList
(
    const CellGrid& grid, const std::vector<std::int32_t>& cellOf,
    const std::vector<std::int32_t>& cellStart, const std::vector<std::int32_t>& order
)
{
    // Half neighbour list: pair (i, j) stored once, under the particle that
    // comes first in cell order (j later in the same cell or in a later cell).
    const std::size_t np = x_.size();
    const std::array<int, 3>& n = grid.n;
    const std::size_t expect = nb_.capacity();
    nb_.clear();
    nb_.reserve(std::max(expect, np));
    nbCount_.assign(np, 0);
    // Without particle collisions the pair list stays empty
    if (!settings_.particleCollisions) return;
    const double sk = skin_;
    const std::int32_t firstGhost = static_cast<std::int32_t>(nOwned_);

    // Positions and radii in cell order (as order holds the indices): a
    // cell's particles are contiguous, and so are those of the cells next to
    // each other in z
    std::vector<double> sx(np), sy(np), sz(np), sr(np);
    for (std::size_t oi = 0; oi < np; ++oi)
    {
        const std::int32_t i = order[oi];
        sx[oi] = x_[i].x();
        sy[oi] = x_[i].y();
        sz[oi] = x_[i].z();
        sr[oi] = r_[i];
    }
    // The candidates of a cell's particles, gathered once per cell: the
    // cells at or after it in index order among its 27 (the index is linear
    // in the coordinates, z fastest), in the order of the loops over dx, dy,
    // dz: its own and the next in z, then three runs of three in z for
    // (dx, dy) = (0, 1), (1, -1), (1, 0), (1, 1). A particle's pairs are
    // those after it in its cell and all in the other 13.
    std::vector<double> cx, cy, cz, cr;
    std::vector<std::int32_t> cj, out;
    std::vector<std::uint8_t> hit;
    std::size_t nCand = 0;
    const auto gather = [&](std::int32_t first, std::int32_t last)
    {
        const std::size_t m = nCand + static_cast<std::size_t>(last - first);
        if (m > cx.size())
        {
            const std::size_t size = std::max(m, 2*cx.size() + 256);
            for (auto* a : {&cx, &cy, &cz, &cr}) a->resize(size);
            for (auto* a : {&cj, &out}) a->resize(size);
            hit.resize(size);
        }
        std::copy(sx.begin() + first, sx.begin() + last, cx.begin() + nCand);
        std::copy(sy.begin() + first, sy.begin() + last, cy.begin() + nCand);
        std::copy(sz.begin() + first, sz.begin() + last, cz.begin() + nCand);
        std::copy(sr.begin() + first, sr.begin() + last, cr.begin() + nCand);
        std::copy(order.begin() + first, order.begin() + last, cj.begin() + nCand);
        nCand = m;
    };
    static constexpr int runs[4][2] = {{0, 1}, {1, -1}, {1, 0}, {1, 1}};
    int cPrev = -1;
    std::int32_t ownFirst = 0;
    for (std::size_t oi = 0; oi < np; ++oi)
    {
        const std::int32_t i = order[oi];
        const int c = cellOf[i];
        if (c != cPrev)
        {
            cPrev = c;
            nCand = 0;
            ownFirst = cellStart[c];
            const std::array<int, 3> ci = grid.coordinates(c);
            const int z0 = std::max(ci[2] - 1, 0), z1 = std::min(ci[2] + 1, n[2] - 1);
            gather(cellStart[c], cellStart[grid.index(ci[0], ci[1], z1) + 1]);
            for (const auto& d : runs)
            {
                const int jx = ci[0] + d[0], jy = ci[1] + d[1];
                if (jx >= n[0] || jy < 0 || jy >= n[1]) continue;
                gather(cellStart[grid.index(jx, jy, z0)], cellStart[grid.index(jx, jy, z1) + 1]);
            }
        }
        const std::size_t k0 = oi - static_cast<std::size_t>(ownFirst) + 1;
        const std::size_t count = closeCandidates
        (
            cx.data(), cy.data(), cz.data(), cr.data(), cj.data(), k0, nCand,
            sx[oi], sy[oi], sz[oi], sr[oi], sk,
            i >= firstGhost ? firstGhost : std::numeric_limits<std::int32_t>::max(),
            hit.data(), out.data()
        );
        if (count > 65535)
            fail("particle id ", id_[i], " has ", count, " neighbours (at most 65535): the size ratio"
                " of the particles is too large for the cell lists");
        nb_.resize(nb_.size() + count);
        Neighbour* e = nb_.data() + nb_.size() - count;
        for (std::size_t m = 0; m < count; ++m) e[m] = {out[m], {0.0f, 0.0f, 0.0f}};
        nbCount_[i] = static_cast<std::uint16_t>(count);
    }
}

void Engine::storePairListByParticle(const std::vector<std::int32_t>& order)
{
    const std::size_t np = x_.size();
    std::vector<std::size_t> offsetInCellOrder(np);
    std::size_t k = 0;
    for (std::size_t oi = 0; oi < np; ++oi)
    {
        offsetInCellOrder[order[oi]] = k;
        k += nbCount_[order[oi]];
    }
    std::vector<Neighbour> byParticle;
    byParticle.reserve(nb_.size());
    for (std::size_t i = 0; i < np; ++i)
    {
        for (std::size_t m = 0; m < nbCount_[i]; ++m) byParticle.push_back(nb_[offsetInCellOrder[i] + m]);
    }
    nb_.swap(byParticle);
}

void Engine::storeBuildPositions(const Vec3& lo)
{
    // Positions at build, relative to the grid origin (float; see buildTolerance_).
    const std::size_t np = x_.size();
    buildOrigin_ = lo;
    xBuild_.resize(np);
    double extent = 0;
    for (std::size_t i = 0; i < np; ++i)
    {
        const Vec3 d = x_[i] - lo;
        xBuild_[i] = {static_cast<float>(d.x()), static_cast<float>(d.y()), static_cast<float>(d.z())};
        extent = std::max(extent, d.cwiseAbs().maxCoeff());
    }
    buildTolerance_ = 4*FLT_EPSILON*extent;
    maxDisp2_ = 0;
}

void Engine::restoreHistories()
{
    const std::size_t np = x_.size();
    const std::int32_t firstGhost = static_cast<std::int32_t>(nOwned_);
    // Histories kept by id (ghosts, moved particles) for the pairs present.
    if (!pendingById_.empty())
    {
        // The index of each id the histories name (-1: not here), found in
        // one pass over the particles
        std::unordered_map<std::int64_t, std::int32_t> index;
        index.reserve(2*pendingById_.size());
        for (const PairHistory& ph : pendingById_)
        {
            index.emplace(ph.idA, -1);
            index.emplace(ph.idB, -1);
        }
        for (std::size_t i = 0; i < np; ++i)
        {
            const auto k = index.find(id_[i]);
            if (k != index.end() && k->second < 0) k->second = static_cast<std::int32_t>(i);
        }
        for (const PairHistory& ph : pendingById_)
        {
            const std::int32_t a = index[ph.idA], b = index[ph.idB];
            if (a < 0 || b < 0) continue;
            if (a >= firstGhost && b >= firstGhost) continue;
            pending_.push_back({a, b, {static_cast<float>(ph.xi.x()),
                static_cast<float>(ph.xi.y()), static_cast<float>(ph.xi.z())}});
        }
        pendingById_.clear();
    }

    // Tangential histories back into the new list.
    if (!pending_.empty())
    {
        std::vector<std::size_t> offset(np + 1, 0);
        for (std::size_t i = 0; i < np; ++i) offset[i + 1] = offset[i] + nbCount_[i];
        for (const PendingHistory& p : pending_)
        {
            for (int side = 0; side < 2; ++side)
            {
                const std::int32_t a = side == 0 ? p.i : p.j, b = side == 0 ? p.j : p.i;
                const float sign = side == 0 ? 1.0f : -1.0f;
                bool found = false;
                for (std::size_t k = offset[a]; k < offset[a + 1]; ++k)
                {
                    if (nb_[k].j == b)
                    {
                        for (int d = 0; d < 3; ++d) nb_[k].xi[d] = sign*p.xi[d];
                        found = true;
                        break;
                    }
                }
                if (found) break;
            }
        }
        // A buffer of the rebuild only: freed, not kept at its largest size
        std::vector<PendingHistory>().swap(pending_);
    }
}

void Engine::buildWallList
(
    const CellGrid& grid, const std::vector<std::int32_t>& cellStart, const std::vector<std::int32_t>& order
)
{
    wallList_.clear();
    const std::size_t nt = walls_.nTriangles();
    const std::size_t np = x_.size();
    const std::int32_t firstGhost = static_cast<std::int32_t>(nOwned_);   // ghosts feel no walls
    if (nt == 0 || np == 0) return;
    double rMax = 0;
    for (const double r : r_) rMax = std::max(rMax, r);
    const double reach = rMax + skin_;
    const double halfDiag = 0.5*std::sqrt(3.0)*grid.h;

    // (order: the particles in cell order, cellStart: each cell's range in it)
    std::vector<WallPair> pairs;
    for (std::size_t t = 0; t < nt; ++t)
    {
        const Vec3& A = walls_.a[t];
        const Vec3& B = walls_.b[t];
        const Vec3& C = walls_.c[t];
        const Vec3 bmin = A.cwiseMin(B).cwiseMin(C) - Vec3::Constant(reach);
        const Vec3 bmax = A.cwiseMax(B).cwiseMax(C) + Vec3::Constant(reach);
        int c0[3], c1[3];
        if (!grid.cellRange(bmin, bmax, c0, c1)) continue;
        const Vec3& nrm = walls_.normal[t];
        for (int ix = c0[0]; ix <= c1[0]; ++ix)
        for (int iy = c0[1]; iy <= c1[1]; ++iy)
        for (int iz = c0[2]; iz <= c1[2]; ++iz)
        {
            const int cell = grid.index(ix, iy, iz);
            if (cellStart[cell] == cellStart[cell + 1]) continue;
            const Vec3 centre = grid.centre(ix, iy, iz);
            if (std::abs(nrm.dot(centre - A)) > halfDiag + reach) continue;
            for (std::int32_t k = cellStart[cell]; k < cellStart[cell + 1]; ++k)
            {
                const std::int32_t i = order[k];
                if (i >= firstGhost) continue;
                const double cut = r_[i] + skin_;
                const Vec3& xi = x_[i];
                if (std::abs(nrm.dot(xi - A)) >= cut) continue;
                const TrianglePoint cp = closestPointOnTriangle(xi, A, B, C);
                if ((xi - cp.point).squaredNorm() < cut*cut)
                    pairs.push_back({i, static_cast<std::int32_t>(t)});
            }
        }
    }

    // Sort by particle (counting sort, stable: triangles stay ascending).
    std::vector<std::int32_t> start(np + 1, 0);
    for (const WallPair& p : pairs) ++start[p.particle + 1];
    for (std::size_t i = 0; i < np; ++i) start[i + 1] += start[i];
    wallList_.resize(pairs.size());
    for (const WallPair& p : pairs) wallList_[start[p.particle]++] = p;
    if (wallList_.capacity() > wallList_.size() + wallList_.size()/4 + 256) wallList_.shrink_to_fit();
}

} // namespace dem
