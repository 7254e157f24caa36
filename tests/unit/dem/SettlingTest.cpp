// A column of 10000 polydisperse spheres poured into a box of triangles comes to
// rest and no particle leaves the box.
// Criteria: the mean kinetic energy per particle falls below 1e-5 m g d (rest:
// an RMS speed below 0.6 mm/s, 1e-3 of the pouring speeds; without rolling
// resistance a few spheres may keep rolling slowly on the floor), every centre
// stays inside the box by at least 0.9 r (overlap with a wall at most 10 %),
// and the bed height is that of a packing with solid fraction between 0.5 and
// 0.68 (random loose to random close packing). Soft spheres (E = 5 MPa) and
// dt = 0.9 of the Rayleigh limit keep it at about 20 s.
#include "TestScenes.hpp"

#include <gtest/gtest.h>

#include <chrono>

using namespace dem;

TEST(Settling, TenThousandSpheresComeToRest)
{
    const double R = 1e-3, rho = 2500, E = 5e6;
    Engine eng;
    const int m = eng.addMaterial({"soft", E, 0.3, rho});
    eng.setPairProperties(m, m, {0.3, 0.5});
    const Vec3 lo(0, 0, 0), hi(0.04, 0.04, 0.12);
    demtest::addBox(eng, m, lo, hi, 4);
    RandomInsertion ins;
    ins.boxMin = lo;
    ins.boxMax = {0.04, 0.04, 0.11};
    ins.count = 10000;
    ins.radiusMin = 0.9*R;
    ins.radiusMax = 1.1*R;
    ins.material = m;
    ins.seed = 5;
    eng.insertRandom(ins);
    eng.setGravity({0, 0, -9.81});
    const TimeStepLimit lim = eng.stableTimeStep();
    eng.setTimeStep(0.9*lim.dt);
    const auto t0 = std::chrono::steady_clock::now();
    const double mgd = demtest::sphereMass(rho, R)*9.81*2*R;
    long steps = 0;
    double ke = 0;
    while (eng.time() < 0.6)
    {
        eng.run(500);
        steps += 500;
        ke = eng.kineticEnergy()/static_cast<double>(eng.size());
        if (eng.time() > 0.2 && ke < 1e-5*mgd) break;
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    double zMax = 0, volume = 0;
    for (std::size_t i = 0; i < eng.size(); ++i)
    {
        const Vec3& x = eng.positions()[i];
        const double r = eng.radii()[i];
        for (int d = 0; d < 3; ++d)
        {
            ASSERT_GE(x[d] - lo[d], 0.9*r) << "particle " << eng.ids()[i] << " left the box";
            ASSERT_GE(hi[d] - x[d], 0.9*r) << "particle " << eng.ids()[i] << " left the box";
        }
        zMax = std::max(zMax, x.z() + r);
        volume += 4.0/3.0*contact::pi*r*r*r;
    }
    const double phi = volume/((hi.x() - lo.x())*(hi.y() - lo.y())*zMax);
    std::printf("settling: %zu particles, dt %.3g s (%s), %ld steps (%.2f s simulated) in %.1f s wall, "
        "%.1f ns/particle-step, KE/(N m g d) = %.3g, bed solid fraction %.3f, %ld list builds\n",
        eng.size(), eng.timeStep(), lim.reason.c_str(), steps, eng.time(), wall,
        1e9*wall/(static_cast<double>(steps)*static_cast<double>(eng.size())), ke/mgd, phi,
        eng.neighbourListBuilds());
    EXPECT_LT(ke, 1e-5*mgd);
    EXPECT_GT(phi, 0.5);
    EXPECT_LT(phi, 0.68);
}
