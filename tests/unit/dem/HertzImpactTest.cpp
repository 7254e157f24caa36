// Hertz normal impacts of doc/physics.md section 5 (Chung & Ooi 2011, tests 1 and 2):
// peak force, maximum overlap and contact duration against Hertz theory.
//
// Tolerance 2 %: the theory is exact for the elastic Hertz law (e = 1); the
// numerical error comes from the time resolution (dt = t_c/2000, so the contact
// duration is resolved to 0.05 %) and from the contact arm a = R - delta/2,
// which does not enter a head-on impact. The quoted numbers of the paper are
// rounded to three digits; they are checked at 2 % too.
#include "TestScenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace dem;

namespace {

struct Measured
{
    double peakForce = 0, maxOverlap = 0, contactTime = 0;
};

} // namespace

// Test 1: two glass spheres R = 10 mm at +-10 m/s head-on.
TEST(HertzImpact, TwoGlassSpheres)
{
    const double R = 0.01, E = 48e9, nu = 0.2, rho = 2800, v = 10;
    Engine eng;
    const int glass = eng.addMaterial({"glass", E, nu, rho});
    eng.setPairProperties(glass, glass, {1.0, 0.0});

    const double m = demtest::sphereMass(rho, R);
    const double mStar = m/2, rStar = R/2;
    const double Estar = contact::effectiveModulus(E, nu, E, nu);
    const double dMax = contact::hertzMaxOverlap(mStar, rStar, Estar, 2*v);
    const double fMax = contact::hertzPeakForce(mStar, rStar, Estar, 2*v);
    const double tc = contact::hertzContactTime(mStar, rStar, Estar, 2*v);

    // Theory against the numbers quoted in doc/physics.md section 5.
    EXPECT_NEAR(fMax/10.7e3, 1, 0.02);
    EXPECT_NEAR(dMax/274e-6, 1, 0.02);
    EXPECT_NEAR(tc/40e-6, 1, 0.02);

    const double gap = 1e-7;
    eng.insertParticle({-R - gap/2, 0, 0}, R, glass, {v, 0, 0});
    eng.insertParticle({R + gap/2, 0, 0}, R, glass, {-v, 0, 0});
    const double dt = tc/2000;
    eng.setTimeStep(dt);

    Measured me;
    bool started = false, ended = false;
    long steps = 0;
    for (long s = 0; s < 6000 && !ended; ++s)
    {
        eng.step();
        const double dist = (eng.positions()[0] - eng.positions()[1]).norm();
        const double delta = 2*R - dist;
        if (delta > 0)
        {
            started = true;
            ++steps;
            me.maxOverlap = std::max(me.maxOverlap, delta);
            me.peakForce = std::max(me.peakForce, eng.contactForces()[0].norm());
        }
        else if (started)
        {
            ended = true;
        }
    }
    ASSERT_TRUE(ended);
    me.contactTime = static_cast<double>(steps)*dt;
    EXPECT_NEAR(me.peakForce/fMax, 1, 0.02);
    EXPECT_NEAR(me.maxOverlap/dMax, 1, 0.02);
    EXPECT_NEAR(me.contactTime/tc, 1, 0.02);
    RecordProperty("peakForceDeviation", std::to_string(me.peakForce/fMax - 1));
    RecordProperty("maxOverlapDeviation", std::to_string(me.maxOverlap/dMax - 1));
    RecordProperty("contactTimeDeviation", std::to_string(me.contactTime/tc - 1));
    std::printf("test 1: F %.5g (theory %.5g), delta %.5g (%.5g), t_c %.5g (%.5g)\n",
        me.peakForce, fMax, me.maxOverlap, dMax, me.contactTime, tc);
}

// Test 2: Al sphere R = 0.1 m on a rigid plane at 0.2 m/s. The rigid plane is a
// wall of a material with E = 1e30 Pa, so that E* = E/(1 - nu^2) of the sphere.
TEST(HertzImpact, AluminiumSphereOnRigidPlane)
{
    const double R = 0.1, E = 70e9, nu = 0.3, rho = 2699, v = 0.2;
    Engine eng;
    const int al = eng.addMaterial({"Al", E, nu, rho});
    const int rigid = eng.addMaterial({"rigid", 1e30, 0.3, 1e4});
    eng.setPairProperties(al, rigid, {1.0, 0.0});
    eng.setPairProperties(al, al, {1.0, 0.0});
    demtest::addPlane(eng, "plane", rigid, Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 1.0, 2);

    const double m = demtest::sphereMass(rho, R);
    const double Estar = contact::effectiveModulus(E, nu, 1e30, 0.3);
    const double dMax = contact::hertzMaxOverlap(m, R, Estar, v);
    const double fMax = contact::hertzPeakForce(m, R, Estar, v);
    const double tc = contact::hertzContactTime(m, R, Estar, v);
    EXPECT_NEAR(fMax/11.4e3, 1, 0.02);
    EXPECT_NEAR(dMax/49.7e-6, 1, 0.02);
    EXPECT_NEAR(tc/0.73e-3, 1, 0.02);

    eng.insertParticle({0.013, -0.021, R + 1e-8}, R, al, {0, 0, -v});
    const double dt = tc/2000;
    eng.setTimeStep(dt);
    Measured me;
    bool started = false, ended = false;
    long steps = 0;
    for (long s = 0; s < 6000 && !ended; ++s)
    {
        eng.step();
        const double delta = R - eng.positions()[0].z();
        if (delta > 0)
        {
            started = true;
            ++steps;
            me.maxOverlap = std::max(me.maxOverlap, delta);
            ASSERT_EQ(eng.wallContacts().size(), 1u);
            me.peakForce = std::max(me.peakForce, eng.wallContacts()[0].forceNormal.norm());
        }
        else if (started)
        {
            ended = true;
        }
    }
    ASSERT_TRUE(ended);
    me.contactTime = static_cast<double>(steps)*dt;
    EXPECT_NEAR(me.peakForce/fMax, 1, 0.02);
    EXPECT_NEAR(me.maxOverlap/dMax, 1, 0.02);
    EXPECT_NEAR(me.contactTime/tc, 1, 0.02);
    std::printf("test 2: F %.5g (theory %.5g), delta %.5g (%.5g), t_c %.5g (%.5g)\n",
        me.peakForce, fMax, me.maxOverlap, dMax, me.contactTime, tc);
}
