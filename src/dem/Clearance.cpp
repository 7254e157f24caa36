// Lower bounds of distances for multirate stepping: triangles and spheres.
#include "dem/Clearance.hpp"
#include "dem/WallMesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem {

// ========================================================= TriangleClearance

void TriangleClearance::build
(
    const std::vector<Vec3>& a, const std::vector<Vec3>& b, const std::vector<Vec3>& c,
    double cap, double maxCells
)
{
    a_ = a;
    b_ = b;
    c_ = c;
    cap_ = cap;
    start_.clear();
    tri_.clear();
    if (a_.empty() || !(cap > 0)) return;
    Vec3 lo = a_[0], hi = a_[0];
    for (std::size_t k = 0; k < a_.size(); ++k)
    {
        lo = lo.cwiseMin(a_[k]).cwiseMin(b_[k]).cwiseMin(c_[k]);
        hi = hi.cwiseMax(a_[k]).cwiseMax(b_[k]).cwiseMax(c_[k]);
    }
    const Vec3 grow = Vec3::Constant(cap);
    grid_ = CellGrid::covering(lo - grow, hi + grow, cap, maxCells);
    // Two passes (count, fill) over the cells each triangle's grown box covers.
    start_.assign(grid_.cellCount() + 1, 0);
    int c0[3], c1[3];
    for (int pass = 0; pass < 2; ++pass)
    {
        std::vector<std::int32_t> fill;
        if (pass == 1)
        {
            for (std::size_t k = 0; k + 1 < start_.size(); ++k) start_[k + 1] += start_[k];
            tri_.resize(static_cast<std::size_t>(start_.back()));
            fill.assign(start_.begin(), start_.end() - 1);
        }
        for (std::size_t k = 0; k < a_.size(); ++k)
        {
            const Vec3 tlo = a_[k].cwiseMin(b_[k]).cwiseMin(c_[k]) - grow;
            const Vec3 thi = a_[k].cwiseMax(b_[k]).cwiseMax(c_[k]) + grow;
            if (!grid_.cellRange(tlo, thi, c0, c1)) continue;
            for (int ix = c0[0]; ix <= c1[0]; ++ix)
            for (int iy = c0[1]; iy <= c1[1]; ++iy)
            for (int iz = c0[2]; iz <= c1[2]; ++iz)
            {
                const int cell = grid_.index(ix, iy, iz);
                if (pass == 0) ++start_[cell + 1];
                else tri_[fill[cell]++] = static_cast<std::int32_t>(k);
            }
        }
    }
}

double TriangleClearance::distance(const Vec3& x) const
{
    if (start_.empty()) return cap_;
    for (int d = 0; d < 3; ++d)
    {
        // Outside the grid, which covers every triangle grown by the cap.
        if (!(x[d] >= grid_.origin[d]) || x[d] >= grid_.origin[d] + grid_.n[d]*grid_.h) return cap_;
    }
    const int cell = grid_.indexOf(x);
    double d2 = cap_*cap_;
    for (std::int32_t k = start_[cell]; k < start_[cell + 1]; ++k)
    {
        const std::int32_t t = tri_[k];
        const Vec3 lo = a_[t].cwiseMin(b_[t]).cwiseMin(c_[t]);
        const Vec3 hi = a_[t].cwiseMax(b_[t]).cwiseMax(c_[t]);
        // The box's distance bounds the triangle's from below.
        if ((lo - x).cwiseMax(x - hi).cwiseMax(0.0).squaredNorm() >= d2) continue;
        const TrianglePoint p = closestPointOnTriangle(x, a_[t], b_[t], c_[t]);
        d2 = std::min(d2, (x - p.point).squaredNorm());
    }
    // The closest point carries round-off of a few ulps of the coordinates.
    const double scale = x.cwiseAbs().maxCoeff();
    return std::max(0.0, std::sqrt(d2) - 8*std::numeric_limits<double>::epsilon()*scale);
}

std::pair<const std::int32_t*, const std::int32_t*> TriangleClearance::near(const Vec3& x) const
{
    if (start_.empty()) return {nullptr, nullptr};
    for (int d = 0; d < 3; ++d)
    {
        if (!(x[d] >= grid_.origin[d]) || x[d] >= grid_.origin[d] + grid_.n[d]*grid_.h) return {nullptr, nullptr};
    }
    const int cell = grid_.indexOf(x);
    return {tri_.data() + start_[cell], tri_.data() + start_[cell + 1]};
}

// ============================================================ SphereSnapshot

void SphereSnapshot::build
(
    const std::vector<Vec3>& centre, const std::vector<double>& radius,
    const std::vector<std::int64_t>& id, std::size_t n, double cellSize
)
{
    extra_.clear();
    for (Level& l : levels_)
    {
        l.entries.clear();
        l.start.clear();
        l.rMax = 0;
    }
    if (n == 0)
    {
        levels_.clear();
        return;
    }
    // Level 0: radii up to twice the smallest; level L: up to 8^L times that
    // (a query pays a few cells per level: few levels, each of a range of
    // radii narrow enough that its largest does not widen the search much)
    double rMin = radius[0];
    for (std::size_t i = 0; i < n; ++i) rMin = std::min(rMin, radius[i]);
    const double base = 2*std::max(rMin, 1e-300);
    levelOf_.resize(n);
    int nLevels = 1;
    for (std::size_t i = 0; i < n; ++i)
    {
        int L = 0;
        while (L < 20 && radius[i] > std::ldexp(base, 3*L)) ++L;
        levelOf_[i] = L;
        nLevels = std::max(nLevels, L + 1);
    }
    levels_.resize(static_cast<std::size_t>(nLevels));
    // Per level: the box of its centres, then a grid over it
    std::vector<std::size_t> count(levels_.size(), 0);
    std::vector<Vec3> lo(levels_.size()), hi(levels_.size());
    for (std::size_t i = 0; i < n; ++i)
    {
        const std::size_t L = static_cast<std::size_t>(levelOf_[i]);
        if (count[L]++ == 0) lo[L] = hi[L] = centre[i];
        lo[L] = lo[L].cwiseMin(centre[i]);
        hi[L] = hi[L].cwiseMax(centre[i]);
        levels_[L].rMax = std::max(levels_[L].rMax, radius[i]);
    }
    for (std::size_t L = 0; L < levels_.size(); ++L)
    {
        Level& l = levels_[L];
        if (count[L] == 0) continue;
        l.grid = CellGrid::covering
        (
            lo[L], hi[L], std::max(cellSize, l.rMax), std::max(64.0, 4.0*static_cast<double>(count[L]))
        );
        l.start.assign(l.grid.cellCount() + 1, 0);
        l.entries.resize(count[L]);
    }
    cellOf_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        Level& l = levels_[static_cast<std::size_t>(levelOf_[i])];
        cellOf_[i] = l.grid.indexOf(centre[i]);
        ++l.start[static_cast<std::size_t>(cellOf_[i]) + 1];
    }
    std::vector<std::vector<std::int32_t>> fill(levels_.size());
    for (std::size_t L = 0; L < levels_.size(); ++L)
    {
        std::vector<std::int32_t>& start = levels_[L].start;
        for (std::size_t k = 0; k + 1 < start.size(); ++k) start[k + 1] += start[k];
        if (!start.empty()) fill[L].assign(start.begin(), start.end() - 1);
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        const std::size_t L = static_cast<std::size_t>(levelOf_[i]);
        const std::int32_t k = fill[L][static_cast<std::size_t>(cellOf_[i])]++;
        levels_[L].entries[static_cast<std::size_t>(k)] = {centre[i], radius[i], id[i]};
    }
}

void SphereSnapshot::add(const Vec3& centre, double radius, std::int64_t id)
{
    extra_.push_back({centre, radius, id});
}

double SphereSnapshot::gap(const Vec3& x, double r, std::int64_t id, double range) const
{
    double g = range;
    for (const Entry& e : extra_)
    {
        if (e.id != id) g = std::min(g, (x - e.c).norm() - r - e.r);
    }
    for (const Level& l : levels_)
    {
        if (l.entries.empty()) continue;
        const CellGrid& grid = l.grid;
        const std::vector<Entry>& entries = l.entries;
        const std::vector<std::int32_t>& start = l.start;
        // A sphere of this level farther than g + r + rMax along any axis
        // has a gap above g (the bound grown by a few ulps against the
        // round-off of the cell arithmetic)
        const auto half = [&] { return (g + r + l.rMax)*(1 + 1e-12) + 1e-12*grid.h; };
        const auto column = [&](int ix, int iy)
        {
            const double w = half();
            const double zq = x[2] - grid.origin[2];
            const int z0 = static_cast<int>(std::max(std::floor((zq - w)/grid.h), 0.0));
            const int z1 = static_cast<int>(std::min(std::floor((zq + w)/grid.h), static_cast<double>(grid.n[2] - 1)));
            if (z1 < z0) return;
            const int first = grid.index(ix, iy, z0), last = grid.index(ix, iy, z1);
            for (std::int32_t k = start[static_cast<std::size_t>(first)]; k < start[static_cast<std::size_t>(last) + 1]; ++k)
            {
                const Entry& e = entries[static_cast<std::size_t>(k)];
                if (e.id != id) g = std::min(g, (x - e.c).norm() - r - e.r);
            }
        };
        int c0[3], c1[3];
        {
            const Vec3 w = Vec3::Constant(half());
            if (!grid.cellRange(x - w, x + w, c0, c1)) continue;
        }
        // x's own column first (its nearest spheres narrow the rest), then
        // the columns whose distance from x in the plane is within the bound
        const std::array<int, 3> own = grid.cellOf(x.cwiseMax(grid.origin));
        const bool ownIn = own[0] >= c0[0] && own[0] <= c1[0] && own[1] >= c0[1] && own[1] <= c1[1];
        if (ownIn) column(own[0], own[1]);
        for (int ix = c0[0]; ix <= c1[0]; ++ix)
        {
            const double x0 = grid.origin[0] + ix*grid.h;
            const double dx = std::max({0.0, x0 - x[0], x[0] - (x0 + grid.h)});
            for (int iy = c0[1]; iy <= c1[1]; ++iy)
            {
                if (ownIn && ix == own[0] && iy == own[1]) continue;
                const double y0 = grid.origin[1] + iy*grid.h;
                const double dy = std::max({0.0, y0 - x[1], x[1] - (y0 + grid.h)});
                const double w = half();
                if (dx*dx + dy*dy > w*w) continue;
                column(ix, iy);
            }
        }
    }
    return g;
}

} // namespace dem
