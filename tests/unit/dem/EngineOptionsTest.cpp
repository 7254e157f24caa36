// Engine options that the fluid coupling relies on: particle collisions off
// (one- and two-way coupled flows) and the stable time step for particles that
// are about to be inserted.
#include "TestScenes.hpp"

#include <gtest/gtest.h>

using dem::Vec3;

namespace {

dem::Engine twoSpheresHeadOn(bool collisions, bool definePair)
{
    dem::EngineSettings s;
    s.particleCollisions = collisions;
    dem::Engine eng(s);
    const int glass = eng.addMaterial({"glass", 1e8, 0.25, 2500});
    if (definePair) eng.setPairProperties(glass, glass, {0.9, 0.3});
    // R = 1 mm, 5 mm apart, approaching at 1 m/s each
    eng.insertParticle(Vec3(-2.5e-3, 0, 0), 1e-3, glass, Vec3(1, 0, 0));
    eng.insertParticle(Vec3(2.5e-3, 0, 0), 1e-3, glass, Vec3(-1, 0, 0));
    eng.setTimeStep(1e-6);
    return eng;
}

}

TEST(EngineOptions, CollisionsOffParticlesPassThrough)
{
    // No pair properties needed, no neighbour pairs, no force: after 5 ms the
    // spheres have swapped sides with unchanged velocities (exact free flight)
    dem::Engine eng = twoSpheresHeadOn(false, false);
    eng.run(5000);
    EXPECT_TRUE(eng.neighbourPairs().empty());
    const std::int32_t a = eng.indexOf(0), b = eng.indexOf(1);
    EXPECT_NEAR(eng.positions()[a].x(), 2.5e-3, 1e-12);
    EXPECT_NEAR(eng.positions()[b].x(), -2.5e-3, 1e-12);
    EXPECT_DOUBLE_EQ(eng.velocities()[a].x(), 1.0);
    EXPECT_DOUBLE_EQ(eng.velocities()[b].x(), -1.0);
}

TEST(EngineOptions, CollisionsOnTheSameSpheresRebound)
{
    // The control: with collisions the spheres bounce back (e = 0.9)
    dem::Engine eng = twoSpheresHeadOn(true, true);
    eng.run(5000);
    const std::int32_t a = eng.indexOf(0);
    EXPECT_LT(eng.positions()[a].x(), 0.0);
    EXPECT_NEAR(eng.velocities()[a].x(), -0.9, 0.9*0.01);
}

TEST(EngineOptions, CollisionsOnNeedPairProperties)
{
    dem::Engine eng = twoSpheresHeadOn(true, false);
    EXPECT_THROW(eng.step(), dem::Error);
}

TEST(EngineOptions, StableTimeStepForParticlesToBeInserted)
{
    // The limit asked for with a radius equals the limit once such a particle
    // is present; other radii are ignored when not smaller
    dem::EngineSettings s;
    s.timeStep.impactSpeed = 10;
    dem::Engine eng(s);
    const int glass = eng.addMaterial({"glass", 1e7, 0.25, 2500});
    const int steel = eng.addMaterial({"steel", 2e11, 0.3, 7850});
    eng.setPairProperties(glass, glass, {0.9, 0.3});
    eng.setPairProperties(glass, steel, {0.9, 0.3});
    demtest::addPlane(eng, "floor", steel, Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 0.1, 2);
    EXPECT_FALSE(std::isfinite(eng.stableTimeStep().dt));
    const dem::TimeStepLimit ahead = eng.stableTimeStep({5e-4, 0});
    ASSERT_TRUE(std::isfinite(ahead.dt));
    eng.insertParticle(Vec3(0, 0, 0.01), 5e-4, glass);
    const dem::TimeStepLimit now = eng.stableTimeStep();
    EXPECT_DOUBLE_EQ(ahead.dt, now.dt);
    EXPECT_EQ(ahead.reason, now.reason);
    EXPECT_DOUBLE_EQ(eng.stableTimeStep({1e-3, 0}).dt, now.dt);
    EXPECT_LT(eng.stableTimeStep({2.5e-4, 0}).dt, now.dt);
}

TEST(EngineOptions, AutomaticImpactSpeedCountsTheSpeedToCome)
{
    // impactSpeed 0: the Hertz rule takes twice the fastest particle; a
    // particle about to be inserted at speed v counts as one present at v,
    // also in an engine that holds no particle yet
    dem::Engine eng;
    const int glass = eng.addMaterial({"glass", 7e10, 0.25, 2650});
    const int steel = eng.addMaterial({"steel", 2e11, 0.3, 7850});
    eng.setPairProperties(glass, glass, {0.9, 0.3});
    eng.setPairProperties(glass, steel, {0.9, 0.3});
    demtest::addPlane(eng, "floor", steel, Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 0.1, 2);
    const double r = 1e-4, v = 25;
    const dem::TimeStepLimit ahead = eng.stableTimeStep({r, 0}, v);
    ASSERT_TRUE(std::isfinite(ahead.dt));
    eng.insertParticle(Vec3(0, 0, 0.01), r, glass, Vec3(v, 0, 0));
    const dem::TimeStepLimit now = eng.stableTimeStep();
    EXPECT_DOUBLE_EQ(ahead.dt, now.dt);
    EXPECT_EQ(ahead.reason, now.reason);
    // without the speed to come, only the Rayleigh rule limits the empty engine
    dem::Engine empty;
    empty.addMaterial({"glass", 7e10, 0.25, 2650});
    EXPECT_GT(empty.stableTimeStep({r}).dt, now.dt);
}
