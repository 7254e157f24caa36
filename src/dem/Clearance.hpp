// Lower bounds of distances for multirate stepping (physics 1.7): how far a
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
    //- How long the point x + v s may move on (s from 0) and keep at least R
    //  from every triangle: the first s at which it comes within R (never
    //  later, earlier by round-off), 0 if it is within R now, and at most
    //  tMax. tMax is cut to (cap - R)/|v|, where the path's R-neighbourhood
    //  leaves the cap of x, within which x's cell lists every triangle.
    //  The R-neighbourhood of a triangle is bounded by the two planes at R
    //  from it over the triangle, the cylinders of radius R about its edges
    //  and the spheres about its corners: the first time is the earliest
    //  entry through any of them.
    double sweepTime(const Vec3& x, const Vec3& v, double R, double tMax) const;

private:
    std::vector<Vec3> a_, b_, c_;
    CellGrid grid_;
    std::vector<std::int32_t> start_, tri_;
    double cap_ = 0;
};

//- How the spheres of a snapshot move on (SphereSnapshot::build), for a
//  bound on their motion relative to each other: a sphere is on its line
//  p + w s (s the time since the snapshot) within A s^2/2 until it touches
//  something, and the snapshot finds, for each sphere, a time B before which
//  none can have left its line (below).
struct SphereLines
{
    const std::vector<Vec3>* p = nullptr;      //!< centre at the snapshot's time
    const std::vector<Vec3>* w = nullptr;      //!< velocity then
    const std::vector<double>* radius = nullptr;   //!< the plain radius
    //- The earliest time (after the snapshot) it may leave its line for a
    //  reason of its own: a wall, a foreign surface, a contact it is in (0)
    const std::vector<double>* own = nullptr;
    double speedBound = 0;    //!< V: no sphere moves faster [m/s]
    double accelBound = 0;    //!< A: none out of contact accelerates faster [m/s^2]
    double horizon = 0;       //!< the times B are found up to this [s]
    double margin = 0;        //!< added to every contact distance [m]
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
        const std::vector<std::int64_t>& id, std::size_t n, double cellSize,
        const SphereLines* lines = nullptr
    );
    //- One more sphere (kept in a list that every query searches; no line).
    void add(const Vec3& centre, double radius, std::int64_t id);
    //- Spheres added since the build (add)
    std::size_t added() const { return extra_.size(); }
    //- min(range, the gap from sphere (x, r) to the spheres added from the
    //  first-th on), excluding id
    double gapToAdded(const Vec3& x, double r, std::int64_t id, std::size_t first, double range) const;
    //- The smallest gap |x - c| - r - radius over the spheres other than id,
    //  or range if none is smaller than range.
    double gap(const Vec3& x, double r, std::int64_t id, double range) const;
    //- The levels built (for tests).
    std::size_t levels() const { return levels_.size(); }
    //- With lines: the largest k <= kMax (0 if none) such that a sphere of
    //  radius r, id, that moves as x + v u within a u^2/2 for u in [0, 2^k dt]
    //  from the time t after the snapshot, keeps clear of every other sphere
    //  by margin: by the lines before their times B, by the speed bound V
    //  after them, and by rho_j + V (t + 2^k dt) from the centres c_j alone
    //  (the bound of gap()).
    int clearLevels
    (
        const Vec3& x, const Vec3& v, double a, double r, std::int64_t id,
        double t, double dt, int kMax, double margin
    ) const;
    bool hasLines() const { return hasLines_; }
    //- The time B of the sphere with this id (infinity if none; tests).
    double lineTime(std::int64_t id) const;

private:
    struct Entry
    {
        Vec3 c;
        double r;
        std::int64_t id;
        // With lines: centre and velocity at the snapshot, plain radius, B
        Vec3 p = Vec3::Zero(), w = Vec3::Zero();
        double rPlain = 0, B = 0;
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
    bool hasLines_ = false;
    double V_ = 0, A_ = 0, margin_ = 0;   //!< of the lines
    //- Calls f(entry) for the entries of the levels that may lie within
    //  limit() of the sphere (x, r) (limit re-read as it shrinks)
    template<class F, class L>
    void visit(const Vec3& x, double r, const L& limit, const F& f) const;
    void findLineTimes(const SphereLines& lines);
};

} // namespace dem
