// TriangleClearance and SphereSnapshot against brute force: the lower bounds
// that multirate stepping (physics 1.7) takes its steps from.
//
// - TriangleClearance::distance(x) is min(cap, the distance from x to the
//   nearest triangle): never above it (a step chosen from it would enter a
//   contact), and below it by no more than the round-off allowance of the
//   coordinates (8 ulps of the largest, 1.8e-16 m here; required below 1e-15 m).
//   Triangles of a bent pipe's wall (the elbow's), some degenerate, with
//   points inside, near and outside the wall.
// - TriangleClearance::sweepTime(x, v, R) is the first time the line x + v s
//   comes within R of a triangle (SweepAgainstBruteForce).
// - SphereSnapshot::gap is the smallest gap to the other spheres, or the
//   range, to the same 1e-15 m.
#include "dem/Clearance.hpp"
#include "dem/WallMesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace dem;

namespace {

const double rp = 0.025, rb = 0.075, pi = std::acos(-1.0);

//- A quarter torus (pipe radius rp, bend radius rb) in quads of two triangles
void quarterTorus(std::vector<Vec3>& a, std::vector<Vec3>& b, std::vector<Vec3>& c)
{
    const int nTheta = 24, nPhi = 16;
    const auto at = [&](int i, int j)
    {
        const double th = 0.5*pi*i/nTheta, ph = 2*pi*j/nPhi;
        const double rr = rb + rp*std::cos(ph);
        return Vec3(rr*std::cos(th), rr*std::sin(th), rp*std::sin(ph));
    };
    for (int i = 0; i < nTheta; ++i)
    {
        for (int j = 0; j < nPhi; ++j)
        {
            a.push_back(at(i, j)); b.push_back(at(i + 1, j)); c.push_back(at(i + 1, j + 1));
            a.push_back(at(i, j)); b.push_back(at(i + 1, j + 1)); c.push_back(at(i, j + 1));
        }
    }
}

} // namespace

TEST(Clearance, TrianglesAgainstBruteForce)
{
    // A quarter torus (pipe radius 0.025 m, bend radius 0.075 m) in quads of
    // two triangles, and a few degenerate ones (a point, a line)
    std::vector<Vec3> a, b, c;
    quarterTorus(a, b, c);
    // (the quads' first corners: a[2 (16 i + j)] is the point (i, j) of the grid)
    const auto at = [&](int i, int j) { return a[static_cast<std::size_t>(2*(16*i + j))]; };
    const Vec3 p33 = at(3, 3), p51 = at(5, 1), p61 = at(6, 1), p71 = at(7, 1);
    a.push_back(p33); b.push_back(p33); c.push_back(p33);
    a.push_back(p51); b.push_back(p61); c.push_back(p71);
    const double cap = 1e-3;
    TriangleClearance cl;
    cl.build(a, b, c, cap);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    double worstBelow = 0;
    int near = 0;
    for (int n = 0; n < 200000; ++n)
    {
        // Within 1.5 mm of the wall, inside or out
        const double th = 0.5*pi*u(rng), ph = 2*pi*u(rng), s = rp + 3e-3*(u(rng) - 0.5);
        const double rr = rb + s*std::cos(ph);
        const Vec3 x(rr*std::cos(th), rr*std::sin(th), s*std::sin(ph));
        double exact = cap;
        for (std::size_t k = 0; k < a.size(); ++k)
        {
            exact = std::min(exact, (x - closestPointOnTriangle(x, a[k], b[k], c[k]).point).norm());
        }
        const double d = cl.distance(x);
        ASSERT_LE(d, exact) << "at (" << x.transpose() << ")";
        worstBelow = std::max(worstBelow, exact - d);
        near += exact < cap;
    }
    std::printf("clearance: %d of 200000 points within the cap; largest amount below the exact"
        " distance %.3g m\n", near, worstBelow);
    EXPECT_LT(worstBelow, 1e-15);
    EXPECT_GT(near, 100000);
}

TEST(Clearance, SweepAgainstBruteForce)
{
    // TriangleClearance::sweepTime: how long a point may move along a line
    // and keep R from the walls. Against the distance along the line, on the
    // quarter torus above: never later than the first sample within R (a
    // step allowed by it would enter a contact), and at that time the point
    // is within R + 1e-12 m of a triangle (it is the first contact, not an
    // early bound). Starting points within 1.5 mm of the wall, directions of
    // every kind (towards the wall, away, along it within a degree), R of 50
    // to 300 um
    std::vector<Vec3> a, b, c;
    quarterTorus(a, b, c);
    const double cap = 4e-3;
    TriangleClearance cl;
    cl.build(a, b, c, cap);
    // The distance by brute force over the triangles whose boxes come
    // within reach of the line's start (every other is farther than the cap)
    std::vector<std::size_t> reachable;
    const auto exact = [&](const Vec3& x)
    {
        double d = 1e300;
        for (const std::size_t k : reachable)
        {
            d = std::min(d, (x - closestPointOnTriangle(x, a[k], b[k], c[k]).point).norm());
        }
        return d;
    };
    const auto within = [&](const Vec3& x, double reach)
    {
        reachable.clear();
        for (std::size_t k = 0; k < a.size(); ++k)
        {
            const Vec3 lo = a[k].cwiseMin(b[k]).cwiseMin(c[k]), hi = a[k].cwiseMax(b[k]).cwiseMax(c[k]);
            if ((lo - x).cwiseMax(x - hi).cwiseMax(0.0).norm() <= reach) reachable.push_back(k);
        }
    };
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0, 1);
    int touched = 0, along = 0, none = 0, inside = 0;
    double worstOver = 0;
    for (int n = 0; n < 3000; ++n)
    {
        const double th = 0.5*pi*(0.1 + 0.8*u(rng)), ph = 2*pi*u(rng), s = rp + 3e-3*(u(rng) - 0.5);
        const double rr = rb + s*std::cos(ph);
        const Vec3 x(rr*std::cos(th), rr*std::sin(th), s*std::sin(ph));
        const double R = 5e-5 + 2.5e-4*u(rng);
        // The wall's normal there, and a tangent
        const Vec3 centre(rb*std::cos(th), rb*std::sin(th), 0);
        const Vec3 nrm = (x - centre).normalized();
        const Vec3 tng = nrm.cross(Vec3(-std::sin(th), std::cos(th), 0)).normalized();
        Vec3 dir;
        const int kind = n % 3;
        if (kind == 0) dir = Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5).normalized();
        else if (kind == 1) dir = (tng + 0.017*(2*u(rng) - 1)*nrm).normalized();
        else dir = (std::cos(2*pi*u(rng))*tng + std::sin(2*pi*u(rng))*tng.cross(nrm) + 0.02*(2*u(rng) - 1)*nrm).normalized();
        along += kind != 0;
        const Vec3 v = (1 + 29*u(rng))*dir;
        const double tMax = 1e-3;
        const double t = cl.sweepTime(x, v, R, tMax);
        within(x, 2*cap);
        ASSERT_GE(t, 0);
        ASSERT_LE(t, tMax);
        if (t == 0)
        {
            // Only where it is within R already
            ASSERT_LT(exact(x), R + 1e-12) << "n = " << n;
            ++inside;
            continue;
        }
        // No sample of the line before t (and t itself) within R
        const int samples = 2000;
        for (int q = 0; q <= samples; ++q)
        {
            const double sq = t*q/samples;
            ASSERT_GE(exact(x + sq*v), R - 1e-15) << "at s = " << sq << " of " << t << ", n = " << n;
        }
        // Where it stops short of tMax it touches
        const double tCut = std::min(tMax, (cap - R)/v.norm());
        if (t < tCut*(1 - 1e-12))
        {
            const double over = exact(x + t*v) - R;
            worstOver = std::max(worstOver, over);
            ASSERT_LE(over, 1e-12) << "n = " << n << ": stopped at " << t << " s, " << over << " m short of contact";
            ++touched;
        }
        else
        {
            ++none;
        }
    }
    std::printf("sweep: %d lines stopped at a contact, %d clear to the end, %d within R at the start (%d"
        " along the wall); the stop at most %.3g m beyond R\n", touched, none, inside, along, worstOver);
    EXPECT_GT(touched, 500);
    EXPECT_GT(none, 500);
    EXPECT_GT(inside, 100);
}

TEST(Clearance, SpheresAgainstBruteForce)
{
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0, 1);
    const std::size_t n = 3000;
    std::vector<Vec3> c(n);
    std::vector<double> r(n);
    std::vector<std::int64_t> id(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        c[i] = Vec3(u(rng), u(rng), u(rng))*0.02;
        r[i] = 1e-4*(0.5 + u(rng));
        id[i] = static_cast<std::int64_t>(i);
    }
    const double range = 1e-3;
    SphereSnapshot snap;
    snap.build(c, r, id, n, range);
    double worst = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        double exact = range;
        for (std::size_t j = 0; j < n; ++j)
        {
            if (j != i) exact = std::min(exact, (c[i] - c[j]).norm() - r[i] - r[j]);
        }
        const double g = snap.gap(c[i], r[i], id[i], range);
        ASSERT_LE(g, exact + 1e-15) << "sphere " << i;
        worst = std::max(worst, exact - g);
    }
    EXPECT_LT(worst, 1e-15);
}

TEST(Clearance, SpheresOfManyReachesAgainstBruteForce)
{
    // As in a stream where most particles take the fine step and some coast
    // (a sphere's radius grown by its long step's reach, up to millimetres):
    // radii from 50 um to 5 mm, so that the snapshot has several levels,
    // queried at the centres and at points between them, and with a range
    // large and small. The gap must be brute force's to the last bit: it
    // decides which particles coast, so a run must not depend on the cells.
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0, 1);
    const std::size_t n = 4000;
    std::vector<Vec3> c(n);
    std::vector<double> r(n);
    std::vector<std::int64_t> id(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        c[i] = Vec3(u(rng), u(rng), 0.5*u(rng))*0.03 - Vec3(0.01, 0.02, 0.0);
        const double grow = u(rng) < 0.8 ? 0.0 : std::pow(10.0, -5 + 2.3*u(rng));
        r[i] = 5e-5*(1 + u(rng)) + grow;
        id[i] = static_cast<std::int64_t>(i);
    }
    SphereSnapshot snap;
    snap.build(c, r, id, n, 8e-4);
    EXPECT_GE(snap.levels(), 3u);
    long below = 0;
    for (const double range : {8e-4, 2e-2})
    {
        for (std::size_t q = 0; q < 3*n; ++q)
        {
            const std::size_t i = q % n;
            const bool centre = q < n;
            const Vec3 x = centre ? c[i] : Vec3(u(rng), u(rng), 0.6*u(rng))*0.032 - Vec3(0.011, 0.021, 0.001);
            const double rq = centre ? r[i] : 1e-4*u(rng);
            const std::int64_t self = centre ? id[i] : -1;
            double exact = range;
            for (std::size_t j = 0; j < n; ++j)
            {
                if (id[j] != self) exact = std::min(exact, (x - c[j]).norm() - rq - r[j]);
            }
            const double g = snap.gap(x, rq, self, range);
            ASSERT_EQ(g, exact) << "query " << q << " at range " << range;
            if (exact < range) ++below;
        }
    }
    // Most queries find a sphere within the range (the test tests the search)
    EXPECT_GT(below, 3*static_cast<long>(n));
}

namespace {

//- A snapshot of spheres of radius 1e-4 m at centres x with velocities w,
//  each keeping to its line on its own until own (s after the snapshot)
SphereSnapshot linesSnapshot
(
    const std::vector<Vec3>& x, const std::vector<Vec3>& w, const std::vector<double>& own,
    double V, double horizon
)
{
    const std::size_t n = x.size();
    static std::vector<Vec3> p, vel;
    static std::vector<double> r, o;
    p = x;
    vel = w;
    r.assign(n, 1e-4);
    o = own;
    std::vector<std::int64_t> id(n);
    for (std::size_t i = 0; i < n; ++i) id[i] = static_cast<std::int64_t>(i);
    SphereLines lines;
    lines.p = &p;
    lines.w = &vel;
    lines.radius = &r;
    lines.own = &o;
    lines.speedBound = V;
    lines.accelBound = 1e-12;
    lines.horizon = horizon;
    lines.margin = 0;
    SphereSnapshot snap;
    snap.build(x, r, id, n, 1e-3, &lines);
    return snap;
}

} // namespace

TEST(Clearance, LineTimesOfAChainAndOfAHeadOnPair)
{
    // Three spheres flying together at 20 m/s along x, the first in a
    // contact (own time 0): the second cannot leave its line before the
    // first, moving at V = 30 m/s at most from its line, could reach it,
    // D/(2 V) = 0.8 mm/60 m/s; the third not before the second then could
    // (1.3 mm more/60 m/s), which comes sooner than the first directly
    // (2.3 mm/60 m/s). Two spheres 1 mm apart closing at 2 m/s touch when
    // their lines do, after 0.8 mm/2 m/s.
    const Vec3 u(20, 0, 0);
    const SphereSnapshot chain = linesSnapshot
    (
        {Vec3(0, 0, 0), Vec3(1e-3, 0, 0), Vec3(2.5e-3, 0, 0)}, {u, u, u}, {0, 1, 1}, 30, 1
    );
    // Never later than these, and earlier by no more than what the
    // acceleration bound (1e-12 m/s^2 over 1 s: 5e-13 m) takes off the gaps
    const auto near = [](double B, double exact, double tol)
    {
        EXPECT_LE(B, exact);
        EXPECT_GT(B, exact - tol);
    };
    EXPECT_EQ(chain.lineTime(0), 0);
    near(chain.lineTime(1), 0.8e-3/60, 1e-13);
    near(chain.lineTime(2), 0.8e-3/60 + 1.3e-3/60, 1e-13);
    const SphereSnapshot pair = linesSnapshot
    (
        {Vec3(0, 0, 0), Vec3(1e-3, 0, 0)}, {Vec3(1, 0, 0), Vec3(-1, 0, 0)}, {1, 1}, 30, 1
    );
    near(pair.lineTime(0), 0.8e-3/2, 1e-12);
    near(pair.lineTime(1), 0.8e-3/2, 1e-12);
}

TEST(Clearance, LevelsInAStreamFromTheLines)
{
    // A row of spheres 0.43 mm apart flying together at 20 m/s, none in a
    // contact: a sphere among them that flies with them may coast for the
    // whole horizon, where the speed bound alone (V = 30 m/s) allows
    // 2^k dt V < 0.23 mm; one that drifts sideways at 5 m/s towards a
    // sphere of a parallel row 0.2 mm away in the gap may coast only until
    // it would touch: 2^k dt 5 m/s < 0.2 mm, the largest such k.
    const Vec3 u(20, 0, 0);
    std::vector<Vec3> x, w;
    for (int i = 0; i < 40; ++i)
    {
        x.push_back(Vec3(4.3e-4*i, 0, 0));
        x.push_back(Vec3(4.3e-4*i, 4e-4, 0));
        w.push_back(u);
        w.push_back(u);
    }
    const double dt = 1e-8, horizon = std::ldexp(dt, 12);
    const SphereSnapshot snap = linesSnapshot(x, w, std::vector<double>(x.size(), horizon), 30, horizon);
    const int speedAlone = static_cast<int>(std::floor(std::log2(2.3e-4/30/dt)));
    // With the row (index 40 = sphere 20 of the first row)
    EXPECT_EQ(snap.clearLevels(x[40], u, 0, 1e-4, 40, 0, dt, 12, 0), 12);
    // Sideways towards the parallel row: between 40 and 41 of it, 0.2 mm gap
    const Vec3 side = u + Vec3(0, 5, 0);
    const int k = snap.clearLevels(x[40], side, 0, 1e-4, 40, 0, dt, 12, 0);
    EXPECT_EQ(k, static_cast<int>(std::floor(std::log2(2e-4/5/dt))));
    EXPECT_GT(k, speedAlone);
}
