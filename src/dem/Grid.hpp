// Two ways of cutting space into cubic cells, written once:
// - CellGrid: a bounded box of n[0] x n[1] x n[2] cells with dense indices
//   (ix n[1] + iy) n[2] + iz, the cell lists of the neighbour search;
// - CellKey / CellKeyHash / cellKey(): the integer cell floor((p - origin)/h)
//   per axis of an unbounded grid, the key of a hash grid (unordered_map).
#pragma once

#include "dem/WallContact.hpp"  // Vec3

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <unordered_map>

namespace dem {

struct CellGrid
{
    Vec3 origin = Vec3::Zero();
    double h = 1;                        //!< cell side [m]
    std::array<int, 3> n{{1, 1, 1}};     //!< cells per axis

    //- The grid over [lo, hi] with cells of side >= minH, grown by 1.25 until
    //  it has at most maxCells cells.
    static CellGrid covering(const Vec3& lo, const Vec3& hi, double minH, double maxCells)
    {
        CellGrid g;
        g.origin = lo;
        g.h = minH;
        for (;;)
        {
            double total = 1;
            for (int d = 0; d < 3; ++d)
            {
                const double cells = std::floor((hi[d] - lo[d])/g.h) + 1;
                total *= cells;
                g.n[d] = static_cast<int>(std::min(cells, 1e9));
            }
            if (total <= maxCells) return g;
            g.h *= 1.25;
        }
    }

    std::size_t cellCount() const { return static_cast<std::size_t>(n[0])*n[1]*n[2]; }
    int index(int ix, int iy, int iz) const { return (ix*n[1] + iy)*n[2] + iz; }
    //- (ix, iy, iz) of a cell index.
    std::array<int, 3> coordinates(int c) const
    {
        return {{c/(n[1]*n[2]), (c/n[2]) % n[1], c % n[2]}};
    }
    //- Cell of a point of the box (x >= origin): truncated, clamped at the
    //  upper edge (a point at the box's upper corner is in the last cell).
    std::array<int, 3> cellOf(const Vec3& x) const
    {
        const Vec3 q = (x - origin)/h;
        return {{std::min(static_cast<int>(q.x()), n[0] - 1),
                 std::min(static_cast<int>(q.y()), n[1] - 1),
                 std::min(static_cast<int>(q.z()), n[2] - 1)}};
    }
    int indexOf(const Vec3& x) const
    {
        const std::array<int, 3> c = cellOf(x);
        return index(c[0], c[1], c[2]);
    }
    Vec3 centre(int ix, int iy, int iz) const
    {
        return origin + h*Vec3(ix + 0.5, iy + 0.5, iz + 0.5);
    }
    //- The cells c0..c1 (inclusive) that the box [lo, hi] overlaps, clipped
    //  to the grid; false if it misses the grid.
    bool cellRange(const Vec3& lo, const Vec3& hi, int c0[3], int c1[3]) const
    {
        for (int d = 0; d < 3; ++d)
        {
            const double q0 = std::floor((lo[d] - origin[d])/h), q1 = std::floor((hi[d] - origin[d])/h);
            if (q1 < 0 || q0 > n[d] - 1) return false;
            c0[d] = static_cast<int>(std::max(q0, 0.0));
            c1[d] = static_cast<int>(std::min(q1, static_cast<double>(n[d] - 1)));
        }
        return true;
    }
};

//- Integer cell of a hash grid.
using CellKey = std::array<std::int64_t, 3>;

//- floor((p - origin)/h) per axis. P: any point type with operator[]
//  (dem::Vec3, Foam::point).
template<class P>
CellKey cellKey(const P& p, const P& origin, double h)
{
    return {{static_cast<std::int64_t>(std::floor((p[0] - origin[0])/h)),
             static_cast<std::int64_t>(std::floor((p[1] - origin[1])/h)),
             static_cast<std::int64_t>(std::floor((p[2] - origin[2])/h))}};
}

//- Hash of a CellKey (the three integers mixed as boost::hash_combine does).
struct CellKeyHash
{
    std::size_t operator()(const CellKey& k) const noexcept
    {
        std::uint64_t h = 1469598103934665603ull;
        for (const std::int64_t v : k)
        {
            h ^= static_cast<std::uint64_t>(v) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
        }
        return static_cast<std::size_t>(h);
    }
};

//- A hash grid: cell -> V.
template<class V>
using CellMap = std::unordered_map<CellKey, V, CellKeyHash>;

} // namespace dem
