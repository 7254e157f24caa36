// Lower bounds of distances for multirate stepping (physics 1.8): how far a
// point is from a fixed set of triangles, and how far a sphere is from the
// other spheres of a snapshot. Both answer "at least this far", never more
// than the truth, so that a step chosen from them cannot enter a contact.
#pragma once

#include "dem/Grid.hpp"
#include "dem/WallContact.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace dem {

//- The distance from a point to a set of fixed triangles, exact up to a cap.
//  A uniform grid lists, per cell, the triangles whose bounding boxes overlap
//  the cell grown by the cap; the distance of a point is the smallest over
//  its cell's list, or the cap if that is smaller: no triangle left out of a
//  cell's list comes nearer than the cap to any point of the cell.
class TriangleClearance
{
public:
    //- Triangles (a[k], b[k], c[k]); cells of side >= cap, at most maxCells.
    void build
    (
        const std::vector<Vec3>& a, const std::vector<Vec3>& b, const std::vector<Vec3>& c,
        double cap, double maxCells = 2e6
    );
    bool empty() const { return a_.empty(); }
    double cap() const { return cap_; }
    //- min(cap, distance from x to the nearest triangle) [m].
    double distance(const Vec3& x) const;
    //- The triangles listed for x's cell (every triangle within cap of x is
    //  among them), as [first, last) into the triangle indices; empty
    //  outside the grid.
    std::pair<const std::int32_t*, const std::int32_t*> near(const Vec3& x) const;

private:
    std::vector<Vec3> a_, b_, c_;
    CellGrid grid_;
    std::vector<std::int32_t> start_, tri_;
    double cap_ = 0;
};

//- Spheres at one moment (centres and radii, a radius grown by how far the
//  sphere may have moved since), to bound from below the gap between a sphere
//  and all the others.
class SphereSnapshot
{
public:
    //- The first n spheres, in a grid of cells of side cellSize (> 0).
    void build
    (
        const std::vector<Vec3>& centre, const std::vector<double>& radius,
        const std::vector<std::int64_t>& id, std::size_t n, double cellSize
    );
    //- One more sphere (kept in a list that every query searches).
    void add(const Vec3& centre, double radius, std::int64_t id);
    //- The smallest gap |x - c| - r - radius over the spheres other than id,
    //  or range if none is smaller than range.
    double gap(const Vec3& x, double r, std::int64_t id, double range) const;

private:
    struct Entry
    {
        Vec3 c;
        double r;
        std::int64_t id;
    };
    CellGrid grid_;
    std::vector<std::int32_t> start_;
    std::vector<Entry> entries_, extra_;
    double rMax_ = 0;
};

} // namespace dem
