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
//
//  The grown radii span orders of magnitude (a coasting particle's reach over
//  a long step is millimetres, a fine one's a micrometre), so the spheres are
//  kept in levels by radius, each a grid of its own, as in the hierarchical
//  grids of polydisperse DEM (Ogarko & Luding, Comput. Phys. Commun. 183
//  (2012) 931): a query searches each level only as far as its own largest
//  radius requires, and only as far as the smallest gap found so far.
class SphereSnapshot
{
public:
    //- The first n spheres; cells of side cellSize (> 0) for the spheres of
    //  radius up to cellSize, of the level's largest radius above it.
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
    //- The levels built (for tests).
    std::size_t levels() const { return levels_.size(); }

private:
    struct Entry
    {
        Vec3 c;
        double r;
        std::int64_t id;
    };
    struct Level
    {
        CellGrid grid;
        std::vector<std::int32_t> start;
        std::vector<Entry> entries;
        double rMax = 0;
    };
    std::vector<Level> levels_;
    std::vector<Entry> extra_;
    std::vector<std::int32_t> levelOf_, cellOf_;
};

} // namespace dem
