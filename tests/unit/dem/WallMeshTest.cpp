// Walls made of triangles: closest-point regions, one contact per smooth
// surface, faceted planes that behave exactly like a single plane (rolling,
// sliding, no bumps, tangential history kept across faces), convex edges and
// concave corners, moving walls, rolling resistance, observers.
#include "TestScenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace dem;

namespace {

const double g = 9.81;

// Soft material so that dt can be large; the tests compare trajectories, not
// stiffness.
Engine makeEngine(double mu, int& mat, double e = 0.5, double muR = 0)
{
    Engine eng;
    mat = eng.addMaterial({"p", 1e7, 0.3, 2500});
    PairProperties pp{e, mu};
    if (muR > 0)
    {
        pp.rolling = RollingLaw::ConstantTorque;
        pp.rollingFriction = muR;
    }
    eng.setPairProperties(mat, mat, pp);
    return eng;
}

double staticOverlap(double R, double weight)
{
    const double Estar = contact::effectiveModulus(1e7, 0.3, 1e7, 0.3);
    return std::pow(3*weight/(4*Estar*std::sqrt(R)), 2.0/3.0);
}

} // namespace

TEST(WallMesh, ClosestPointRegions)
{
    const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    auto cp = [&](const Vec3& p) { return closestPointOnTriangle(p, a, b, c); };
    EXPECT_EQ(cp({0.2, 0.2, 1}).region, TrianglePoint::Face);
    EXPECT_NEAR((cp({0.2, 0.2, 1}).point - Vec3(0.2, 0.2, 0)).norm(), 0, 1e-15);
    EXPECT_EQ(cp({0.5, -1, 0.3}).region, TrianglePoint::EdgeAB);
    EXPECT_EQ(cp({1, 1, 0}).region, TrianglePoint::EdgeBC);
    EXPECT_NEAR((cp({1, 1, 0}).point - Vec3(0.5, 0.5, 0)).norm(), 0, 1e-15);
    EXPECT_EQ(cp({-1, 0.5, 0}).region, TrianglePoint::EdgeCA);
    EXPECT_EQ(cp({-1, -1, 2}).region, TrianglePoint::VertexA);
    EXPECT_EQ(cp({2, -0.1, 0}).region, TrianglePoint::VertexB);
    EXPECT_EQ(cp({-0.1, 2, 0}).region, TrianglePoint::VertexC);
}

// A sphere rolling without slip down an incline made of 12800 irregular
// triangles follows the same trajectory as on an incline of two triangles, and
// the analytic one s = 1/2 (5/7) g sin(alpha) t^2.
// Tolerances: mesh vs two triangles 1e-9 m (the two differ only by round-off
// of the closest point); analytic 1 % (the tangential spring needs a few
// contact times to load at the start; no-slip holds since
// tan(alpha) = 0.18 < 7/2 mu = 1.05).
TEST(WallMesh, RollingDownFacetedInclineEqualsPlane)
{
    const double alpha = 10*contact::pi/180, R = 5e-3, mu = 0.3;
    const Vec3 u(std::cos(alpha), 0, -std::sin(alpha)), v(0, 1, 0), nrm = u.cross(v);
    int mA = 0, mB = 0;
    Engine A = makeEngine(mu, mA), B = makeEngine(mu, mB);
    demtest::addPlane(A, "plane", mA, Vec3::Zero(), u, v, 0.4, 1);
    demtest::addPlane(B, "plane", mB, Vec3::Zero(), u, v, 0.4, 80, 0.3, 11);
    const double m = demtest::sphereMass(2500, R);
    const double d0 = staticOverlap(R, m*g*std::cos(alpha));
    const Vec3 x0 = -0.1*u + 0.013*v + (R - d0)*nrm;
    for (Engine* e : {&A, &B})
    {
        e->insertParticle(x0, R, 0);
        e->setGravity({0, 0, -g});
        e->setTimeStep(2e-5);
    }
    std::set<int> faces;
    std::uint64_t id = 0;
    double maxDx = 0, maxDf = 0;
    const long n = 15000;  // 0.3 s
    for (long s = 0; s < n; ++s)
    {
        A.step();
        B.step();
        ASSERT_EQ(A.wallContacts().size(), 1u) << "step " << s;
        ASSERT_EQ(B.wallContacts().size(), 1u) << "step " << s;
        const WallContact& cb = B.wallContacts()[0];
        if (s == 0) { id = cb.contactId; EXPECT_TRUE(cb.isNew); }
        else { EXPECT_EQ(cb.contactId, id); EXPECT_FALSE(cb.isNew); }
        faces.insert(cb.face);
        maxDx = std::max(maxDx, (A.positions()[0] - B.positions()[0]).norm());
        const WallContact& ca = A.wallContacts()[0];
        maxDf = std::max(maxDf, (ca.forceNormal + ca.forceTangential
                               - cb.forceNormal - cb.forceTangential).norm()/(m*g));
    }
    EXPECT_LT(maxDx, 1e-9);
    EXPECT_LT(maxDf, 1e-6);
    EXPECT_GE(faces.size(), 10u) << "the sphere should have crossed many faces";
    const double t = n*2e-5;
    const double s = (B.positions()[0] - x0).dot(u);
    const double sTheory = 0.5*5.0/7.0*g*std::sin(alpha)*t*t;
    std::printf("incline: %zu faces crossed, max |x_mesh - x_plane| = %.3g m, max |dF|/mg = %.3g,"
        " s = %.6f m (theory %.6f, %+.3f %%)\n", faces.size(), maxDx, maxDf, s, sTheory,
        100*(s/sTheory - 1));
    EXPECT_NEAR(s/sTheory, 1, 0.01);
}

// Sliding then rolling on a horizontal faceted plane: final speed 5/7 v0, the
// same trajectory as on two triangles. Tolerances as above; the final speed
// is within 0.5 % (compliance of the contact only).
TEST(WallMesh, SlidingThenRollingOnFacetedPlane)
{
    const double R = 5e-3, mu = 0.3, v0 = 0.5;
    int mA = 0, mB = 0;
    Engine A = makeEngine(mu, mA), B = makeEngine(mu, mB);
    demtest::addPlane(A, "plane", mA, Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 0.5, 1);
    demtest::addPlane(B, "plane", mB, Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 0.5, 60, 0.35, 5);
    const double m = demtest::sphereMass(2500, R);
    const Vec3 x0(-0.15, 0.002, R - staticOverlap(R, m*g));
    for (Engine* e : {&A, &B})
    {
        e->insertParticle(x0, R, 0, Vec3(v0, 0, 0));
        e->setGravity({0, 0, -g});
        e->setTimeStep(2e-5);
    }
    double maxDx = 0;
    std::set<int> faces;
    for (long s = 0; s < 10000; ++s)
    {
        A.step();
        B.step();
        ASSERT_EQ(B.wallContacts().size(), 1u);
        faces.insert(B.wallContacts()[0].face);
        maxDx = std::max(maxDx, (A.positions()[0] - B.positions()[0]).norm());
    }
    const double vEnd = B.velocities()[0].x();
    std::printf("slide-roll: %zu faces, max |dx| = %.3g m, v_end/v0 = %.5f (theory %.5f)\n", faces.size(),
        maxDx, vEnd/v0, 5.0/7.0);
    EXPECT_LT(maxDx, 1e-9);
    EXPECT_GE(faces.size(), 10u);
    EXPECT_NEAR(vEnd/(5.0/7.0*v0), 1, 0.005);
    EXPECT_NEAR(B.angularVelocities()[0].y()*R/vEnd, 1, 0.005);
}

// A sphere exactly over the shared edge of two coplanar triangles and over the
// centre vertex of a fan feels one contact with the plane normal.
TEST(WallMesh, OneContactOverSharedEdgeAndVertex)
{
    int m = 0;
    Engine eng = makeEngine(0.3, m);
    // Fan of 7 triangles around (0,0,0) (a heptagon face) plus a square of two
    // triangles next to it.
    std::vector<Vec3> pts{Vec3::Zero()};
    std::vector<std::array<int, 3>> tris;
    for (int k = 0; k < 7; ++k)
    {
        const double a = 2*contact::pi*k/7 + 0.1*k*k;
        pts.push_back(0.01*Vec3(std::cos(a), std::sin(a), 0));
    }
    for (int k = 0; k < 7; ++k) tris.push_back({0, 1 + k, 1 + (k + 1) % 7});
    eng.addWallTriangles("fan", m, pts, tris, std::vector<int>(7, 0));
    demtest::addPlane(eng, "square", m, Vec3(0.05, 0, 0), Vec3::UnitX(), Vec3::UnitY(), 0.02, 1);

    const double R = 1e-3;
    eng.insertParticle({0, 0, 0.99*R}, R, m);              // over the fan vertex
    eng.insertParticle({0.05, 0.05 - 0.05, 0.99*R}, R, m); // over the square's diagonal (centre)
    eng.setTimeStep(1e-6);
    eng.step();
    ASSERT_EQ(eng.wallContacts().size(), 2u);
    for (const WallContact& c : eng.wallContacts())
    {
        EXPECT_NEAR(c.normal.z(), 1.0, 1e-12);
        // Overlap set at insertion; the first step moves the sphere by
        // ~a dt^2 = 7e-10 m, hence 1e-3 of the overlap.
        EXPECT_NEAR(c.overlap, 0.01*R, 1e-5*R);
    }
}

// Outside a box: a sphere over a convex edge feels one contact with the edge
// (normal along the bisector); inside a box, a sphere in a corner feels three.
TEST(WallMesh, ConvexEdgeAndConcaveCorner)
{
    const double R = 1e-3;
    int m = 0;
    Engine eng = makeEngine(0.3, m);
    const Vec3 lo(0, 0, 0), hi(0.02, 0.02, 0.02);
    demtest::addBox(eng, m, lo, hi, 3);
    const double o = 0.7*R;              // distance to the edge 0.99 R
    const double oc = 0.99*R/std::sqrt(3.0);  // distance to the vertex 0.99 R
    eng.insertParticle({hi.x() + o, 0.0101, hi.z() + o}, R, m);  // id 0: over the edge x=hi, z=hi
    eng.insertParticle(lo + Vec3::Constant(0.99*R), R, m);      // id 1: inside, in a corner
    eng.insertParticle(hi + Vec3::Constant(oc), R, m);          // id 2: outside, over a corner
    eng.setTimeStep(1e-6);
    eng.step();
    int count[3] = {0, 0, 0};
    for (const WallContact& c : eng.wallContacts())
    {
        ++count[c.particleId];
        if (c.particleId == 0) { EXPECT_NEAR(c.normal.dot(Vec3(1, 0, 1).normalized()), 1.0, 1e-9); }
        if (c.particleId == 1) { EXPECT_NEAR(c.normal.cwiseAbs().maxCoeff(), 1.0, 1e-12); }
        if (c.particleId == 2) { EXPECT_NEAR(c.normal.dot(Vec3(1, 1, 1).normalized()), 1.0, 1e-9); }
        // Inserted overlaps; the first step moves the spheres by ~1e-9 m.
        const double expected = c.particleId == 0 ? R - std::sqrt(2.0)*o : 0.01*R;
        EXPECT_NEAR(c.overlap, expected, 1e-3*expected);
    }
    EXPECT_EQ(count[0], 1);
    EXPECT_EQ(count[1], 3);
    EXPECT_EQ(count[2], 1);
}

// A sphere at rest on a belt moving at u ends rolling at 2/7 u (Coulomb
// friction, rigid-body theory). Tolerance 1 % (contact compliance). The belt
// moves 6 skins, so the wall neighbour list must follow it.
TEST(WallMesh, MovingWallDragsSphere)
{
    const double R = 5e-3, u = 0.2;
    int m = 0;
    Engine eng = makeEngine(0.3, m);
    const int belt = demtest::addPlane(eng, "belt", m, Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 0.3, 30, 0.2);
    eng.setWallVelocity(belt, {u, 0, 0});
    const double mass = demtest::sphereMass(2500, R);
    eng.insertParticle({0.001, 0.0, R - staticOverlap(R, mass*g)}, R, m);
    eng.setGravity({0, 0, -g});
    eng.setTimeStep(2e-5);
    const long builds0 = eng.neighbourListBuilds();
    eng.run(5000);  // 0.1 s: slip ends at 2u/(7 mu g) = 0.019 s
    const double v = eng.velocities()[0].x();
    std::printf("belt: v/u = %.5f (theory %.5f), %ld list builds\n", v/u, 2.0/7.0,
        eng.neighbourListBuilds() - builds0);
    EXPECT_NEAR(v/(2.0/7.0*u), 1, 0.01);
    EXPECT_GE(eng.neighbourListBuilds() - builds0, 3);
    ASSERT_EQ(eng.wallContacts().size(), 1u);
    EXPECT_NEAR(eng.wallContacts()[0].relVelocity.x(), 0, 1e-3*u);  // rolling: no slip
}

// Rolling resistance (physics 1.4): a rolling sphere decelerates at 5/7 mu_r g,
// stops after v0^2/(2 * 5/7 mu_r g) and stays at rest (no torque flip-flop).
// Tolerance 2 % (contact arm R - delta/2 and the spin-up transient).
TEST(WallMesh, RollingResistanceStopsSphere)
{
    const double R = 5e-3, v0 = 0.2, muR = 0.05;
    int m = 0;
    Engine eng = makeEngine(0.5, m, 0.5, muR);
    demtest::addPlane(eng, "plane", m, Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 0.3, 10, 0.2);
    const double mass = demtest::sphereMass(2500, R);
    const Vec3 x0(-0.05, 0, R - staticOverlap(R, mass*g));
    eng.insertParticle(x0, R, m, {v0, 0, 0}, {0, v0/R, 0});
    eng.setGravity({0, 0, -g});
    eng.setTimeStep(2e-5);
    eng.run(40000);  // 0.8 s; the theory stops it at 0.57 s
    const double dist = eng.positions()[0].x() - x0.x();
    const double theory = v0*v0/(2*5.0/7.0*muR*g);
    std::printf("rolling resistance: stop distance %.5f m (theory %.5f, %+.2f %%), |v| %.3g, |w| %.3g\n",
        dist, theory, 100*(dist/theory - 1), eng.velocities()[0].norm(), eng.angularVelocities()[0].norm());
    EXPECT_NEAR(dist/theory, 1, 0.02);
    EXPECT_LT(eng.velocities()[0].norm(), 1e-4*v0);
    EXPECT_LT(eng.angularVelocities()[0].norm()*R, 1e-4*v0);
}

namespace {

struct Recorder : WallContactObserver
{
    long calls = 0;
    std::vector<std::uint64_t> newIds, endedIds;
    double lastDt = 0;
    void observe(double dt, const WallContact* c, std::size_t n, const std::uint64_t* ended,
                 std::size_t nEnded) override
    {
        ++calls;
        lastDt = dt;
        for (std::size_t k = 0; k < n; ++k)
        {
            if (c[k].isNew) newIds.push_back(c[k].contactId);
        }
        endedIds.insert(endedIds.end(), ended, ended + nEnded);
    }
};

} // namespace

// Observers: called once per step; a bouncing sphere makes one new contact per
// bounce, reported as ended when it leaves; a removed particle's contact ends.
TEST(WallMesh, ObserversSeeNewAndEndedContacts)
{
    int m = 0;
    Engine eng = makeEngine(0.3, m, 0.9);
    demtest::addPlane(eng, "floor", m, Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 0.1, 4);
    const double R = 1e-3;
    eng.insertParticle({0.001, 0.002, 2*R}, R, m, {0, 0, -0.5});
    eng.insertParticle({0.02, 0.02, R - 1e-6}, R, m);   // resting, removed later
    eng.setGravity({0, 0, -g});
    eng.setTimeStep(1e-5);
    Recorder rec;
    eng.addObserver(&rec);
    eng.run(30000);  // 0.3 s: a few bounces (e = 0.9, 0.09 s of flight after the first)
    EXPECT_EQ(rec.calls, 30000);
    EXPECT_DOUBLE_EQ(rec.lastDt, 1e-5);
    EXPECT_GE(rec.newIds.size(), 3u);
    // Every ended contact was new before; ids are unique.
    std::set<std::uint64_t> news(rec.newIds.begin(), rec.newIds.end());
    EXPECT_EQ(news.size(), rec.newIds.size());
    for (const std::uint64_t id : rec.endedIds) EXPECT_TRUE(news.count(id));
    // Remove the resting particle: its contact ends at the next step.
    const std::int32_t i = eng.indexOf(1);
    ASSERT_GE(i, 0);
    std::uint64_t restingId = 0;
    for (const WallContact& c : eng.wallContacts())
    {
        if (c.particleId == 1) restingId = c.contactId;
    }
    ASSERT_NE(restingId, 0u);
    rec.endedIds.clear();
    eng.removeParticles({i});
    eng.step();
    EXPECT_EQ(std::count(rec.endedIds.begin(), rec.endedIds.end(), restingId), 1);
    eng.removeObserver(&rec);
    eng.step();
    EXPECT_EQ(rec.calls, 30001);
}
