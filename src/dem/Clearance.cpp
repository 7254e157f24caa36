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
    entries_.clear();
    start_.clear();
    rMax_ = 0;
    if (n == 0) return;
    Vec3 lo = centre[0], hi = centre[0];
    for (std::size_t i = 0; i < n; ++i)
    {
        lo = lo.cwiseMin(centre[i]);
        hi = hi.cwiseMax(centre[i]);
        rMax_ = std::max(rMax_, radius[i]);
    }
    grid_ = CellGrid::covering(lo, hi, cellSize, std::max(64.0, 4.0*static_cast<double>(n)));
    start_.assign(grid_.cellCount() + 1, 0);
    std::vector<std::int32_t> cellOf(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        cellOf[i] = grid_.indexOf(centre[i]);
        ++start_[cellOf[i] + 1];
    }
    for (std::size_t k = 0; k + 1 < start_.size(); ++k) start_[k + 1] += start_[k];
    entries_.resize(n);
    std::vector<std::int32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) entries_[fill[cellOf[i]]++] = {centre[i], radius[i], id[i]};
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
    if (entries_.empty()) return g;
    const Vec3 reach = Vec3::Constant(range + r + rMax_);
    int c0[3], c1[3];
    if (!grid_.cellRange(x - reach, x + reach, c0, c1)) return g;
    for (int ix = c0[0]; ix <= c1[0]; ++ix)
    for (int iy = c0[1]; iy <= c1[1]; ++iy)
    {
        const int first = grid_.index(ix, iy, c0[2]), last = grid_.index(ix, iy, c1[2]);
        for (std::int32_t k = start_[first]; k < start_[last + 1]; ++k)
        {
            const Entry& e = entries_[k];
            if (e.id != id) g = std::min(g, (x - e.c).norm() - r - e.r);
        }
    }
    return g;
}

} // namespace dem
