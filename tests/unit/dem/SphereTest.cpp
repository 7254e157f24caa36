// dem::Sphere against the closed forms V = 4/3 pi r^3, m = rho V, I = 2/5 m r^2.
#include "dem/Engine.hpp"
#include "dem/Sphere.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace dem;

// Usable in constant expressions (the hot loops inline them).
static_assert(Sphere::volume(1.0) > 4.18 && Sphere::volume(1.0) < 4.19, "V(1) = 4/3 pi");
static_assert(Sphere::invInertia(2.0, 1.0) == 5.0, "1/I = 2.5 (1/m)/r^2");

TEST(Sphere, ClosedForms)
{
    const double pi = std::acos(-1.0);
    for (const double r : {1e-6, 3.7e-4, 1e-3, 0.25, 2.0})
    {
        const double V = 4.0*pi*r*r*r/3.0;
        EXPECT_NEAR(Sphere::volume(r), V, 1e-15*V) << "r = " << r;
        for (const double rho : {1.0, 1000.0, 2500.0, 7800.0})
        {
            const double m = rho*V;
            EXPECT_NEAR(Sphere::mass(rho, r), m, 1e-15*m) << "rho = " << rho << ", r = " << r;
            const double I = 0.4*m*r*r;
            EXPECT_NEAR(Sphere::invInertia(1.0/m, r), 1.0/I, 1e-15/I) << "rho = " << rho << ", r = " << r;
        }
    }
}

TEST(Sphere, EngineMassesUseIt)
{
    Engine eng;
    const int m = eng.addMaterial({"glass", 5e7, 0.25, 2500});
    eng.insertParticle(Vec3::Zero(), 1.3e-3, m);
    EXPECT_NEAR(eng.mass(0), Sphere::mass(2500, 1.3e-3), 1e-15*eng.mass(0));
}
