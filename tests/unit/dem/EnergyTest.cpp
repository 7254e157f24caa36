// e = 1, mu = 0: the total energy (kinetic + gravitational + Hertz elastic
// energy of all contacts) of spheres bouncing in a closed box of triangles is
// conserved over 100000 steps.
//
// Tolerance: 0.5 % of the initial energy. Velocity Verlet is symplectic; its
// energy error oscillates at O((dt/t_c)^2) of the contact energy (dt ~ t_c/60
// here: ~3e-4) without drift, except for the small kicks where the force law
// is not smooth (delta = 0). A wrong half-kick, a missing gravity term or any
// leak in the damping would lose several percent over this many collisions.
#include "TestScenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace dem;

TEST(Energy, ConservedForElasticFrictionless)
{
    const double R = 1e-3, E = 1e8, nu = 0.3, rho = 2500;
    Engine eng;
    const int m = eng.addMaterial({"p", E, nu, rho});
    eng.setPairProperties(m, m, {1.0, 0.0});
    const Vec3 lo(0, 0, 0), hi(0.01, 0.01, 0.02);
    demtest::addBox(eng, m, lo, hi, 2);
    RandomInsertion ins;
    ins.boxMin = lo;
    ins.boxMax = hi;
    ins.count = 40;
    ins.radiusMin = 0.7*R;
    ins.radiusMax = 1.3*R;
    ins.material = m;
    ins.seed = 7;
    eng.insertRandom(ins);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> U(-0.3, 0.3);
    for (std::size_t i = 0; i < eng.size(); ++i) eng.setVelocity(i, Vec3(U(rng), U(rng), U(rng)));
    const Vec3 g(0, 0, -9.81);
    eng.setGravity(g);

    const double Estar = contact::effectiveModulus(E, nu, E, nu);
    auto energy = [&]()
    {
        double en = eng.kineticEnergy();
        const auto& x = eng.positions();
        const auto& r = eng.radii();
        for (std::size_t i = 0; i < eng.size(); ++i)
        {
            en -= eng.mass(i)*g.dot(x[i]);
            for (std::size_t j = i + 1; j < eng.size(); ++j)
            {
                const double d = r[i] + r[j] - (x[i] - x[j]).norm();
                if (d > 0) en += 8.0/15.0*Estar*std::sqrt(r[i]*r[j]/(r[i] + r[j]))*std::pow(d, 2.5);
            }
        }
        for (const WallContact& c : eng.wallContacts())
        {
            en += 8.0/15.0*Estar*std::sqrt(c.radius)*std::pow(c.overlap, 2.5);
        }
        return en;
    };

    // Contact time of the fastest impacts (~1 m/s) of the smallest spheres.
    const double mMin = demtest::sphereMass(rho, 0.7*R);
    const double tc = contact::hertzContactTime(mMin/2, 0.35*R, Estar, 1.0);
    eng.setTimeStep(tc/60);
    eng.step();
    const double e0 = energy();
    double maxDev = 0;
    const long n = 100000;
    for (long s = 1; s < n; s += 100)
    {
        eng.run(100);
        maxDev = std::max(maxDev, std::abs(energy() - e0));
    }
    std::printf("energy: %ld steps, dt = %.3g s (t_c/60), max |E - E0|/E0 = %.3g\n", n, eng.timeStep(),
        maxDev/e0);
    EXPECT_LT(maxDev/e0, 5e-3);
    EXPECT_GT(eng.kineticEnergy(), 0.1*e0);   // still moving: nothing was dissipated
}
