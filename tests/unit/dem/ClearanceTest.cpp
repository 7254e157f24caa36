// TriangleClearance and SphereSnapshot against brute force: the lower bounds
// that multirate stepping (physics 1.7) takes its steps from.
//
// - TriangleClearance::distance(x) is min(cap, the distance from x to the
//   nearest triangle): never above it (a step chosen from it would enter a
//   contact), and below it by no more than the round-off allowance of the
//   coordinates (8 ulps of the largest, 1.8e-16 m here; required below 1e-15 m).
//   Triangles of a bent pipe's wall (the elbow's), some degenerate, with
//   points inside, near and outside the wall.
// - SphereSnapshot::gap is the smallest gap to the other spheres, or the
//   range, to the same 1e-15 m.
#include "dem/Clearance.hpp"
#include "dem/WallMesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace dem;

TEST(Clearance, TrianglesAgainstBruteForce)
{
    // A quarter torus (pipe radius 0.025 m, bend radius 0.075 m) in quads of
    // two triangles, and a few degenerate ones (a point, a line)
    const double rp = 0.025, rb = 0.075, pi = std::acos(-1.0);
    const int nTheta = 24, nPhi = 16;
    std::vector<Vec3> a, b, c;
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
    a.push_back(at(3, 3)); b.push_back(at(3, 3)); c.push_back(at(3, 3));
    a.push_back(at(5, 1)); b.push_back(at(6, 1)); c.push_back(at(7, 1));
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
