// Measured restitution equals the input e (physics 1.2 and section 5) for sphere-
// sphere and sphere-wall impacts, Hertz-Mindlin and linear spring-dashpot.
//
// Tolerance 1 % (required by the specification). With the attractive damping
// and the contact ending at zero overlap, the model reproduces e exactly in the
// continuous limit. The damping force is evaluated with the half-step velocity
// of velocity Verlet, so the error is first order in dt: at e = 0.1 it is about
// -2 % at dt = t_c/100, -0.6 % at t_c/400 and -0.15 % at t_c/1600. The test
// uses dt = t_c/1000 (expected error <= 0.7 % at e = 0.1, far less at e >= 0.5).
#include "TestScenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace dem;

namespace {

struct Case
{
    double e;
    NormalLaw law;
    bool wall;
};

double measure(const Case& c)
{
    const double R = 1e-3, E = 1e8, nu = 0.3, rho = 2500, v = 1.0;
    Engine eng;
    const int m = eng.addMaterial({"p", E, nu, rho});
    PairProperties pp{c.e, 0.3};
    pp.normal = c.law;
    const double mass = demtest::sphereMass(rho, R);
    // Linear law: stiffness giving a contact time similar to Hertz at 1 m/s.
    pp.linearStiffness = 1e4;
    eng.setPairProperties(m, m, pp);

    double tc;
    const double Estar = contact::effectiveModulus(E, nu, E, nu);
    if (c.wall)
    {
        demtest::addPlane(eng, "plane", m, Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 0.01, 4);
        eng.insertParticle({1e-4, 2e-4, R + 1e-7}, R, m, {0, 0, -v});
        tc = c.law == NormalLaw::HertzMindlin
           ? contact::hertzContactTime(mass, R, Estar, v)
           : contact::linearContactTime(mass, pp.linearStiffness, c.e);
    }
    else
    {
        eng.insertParticle({0, 0, -R - 1e-7}, R, m, {0, 0, v/2});
        eng.insertParticle({0, 0, R + 1e-7}, R, m, {0, 0, -v/2});
        tc = c.law == NormalLaw::HertzMindlin
           ? contact::hertzContactTime(mass/2, R/2, Estar, v)
           : contact::linearContactTime(mass/2, pp.linearStiffness, c.e);
    }
    eng.setTimeStep(tc/1000);
    // Run until separated and two contact times later.
    eng.run(3*1000);
    const double vAfter = c.wall ? eng.velocities()[0].z()
                                 : eng.velocities()[eng.indexOf(1)].z() - eng.velocities()[eng.indexOf(0)].z();
    return vAfter/v;
}

} // namespace

class Restitution : public ::testing::TestWithParam<Case> {};

TEST_P(Restitution, MeasuredEqualsInput)
{
    const Case c = GetParam();
    const double e = measure(c);
    std::printf("e_in %.3f %s %s: e_measured %.5f (%.3f %%)\n", c.e,
        c.law == NormalLaw::HertzMindlin ? "Hertz " : "linear", c.wall ? "wall  " : "sphere",
        e, 100*(e/c.e - 1));
    EXPECT_NEAR(e/c.e, 1, 0.01);
}

INSTANTIATE_TEST_SUITE_P(HertzSphereSphere, Restitution, ::testing::Values(
    Case{0.1, NormalLaw::HertzMindlin, false}, Case{0.5, NormalLaw::HertzMindlin, false},
    Case{0.9, NormalLaw::HertzMindlin, false}, Case{0.98, NormalLaw::HertzMindlin, false}));
INSTANTIATE_TEST_SUITE_P(HertzSphereWall, Restitution, ::testing::Values(
    Case{0.1, NormalLaw::HertzMindlin, true}, Case{0.5, NormalLaw::HertzMindlin, true},
    Case{0.9, NormalLaw::HertzMindlin, true}, Case{0.98, NormalLaw::HertzMindlin, true}));
INSTANTIATE_TEST_SUITE_P(LinearSphereSphereAndWall, Restitution, ::testing::Values(
    Case{0.1, NormalLaw::LinearSpringDashpot, false}, Case{0.9, NormalLaw::LinearSpringDashpot, false},
    Case{0.1, NormalLaw::LinearSpringDashpot, true}, Case{0.9, NormalLaw::LinearSpringDashpot, true}));
