// Finnie's f(alpha) for spheres (src/erosion/Finnie.hpp, physics 2).
#include "erosion/Error.hpp"
#include "erosion/Finnie.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

constexpr double pi = 3.14159265358979323846;
double deg(double a) { return a*pi/180.0; }

// Hand values, 10 significant digits (tolerance 1e-9 absolute: the hand values are
// rounded at the 10th digit, f is O(0.1)).
//  mu = 0.5 (K = 2, K/7 = 0.2857, switch at 15.95 deg):
//   alpha = 10 deg, sliding branch: sin(20) = 0.3420201433, sin^2(10) = 0.0301536896
//     f = 2 * 0.5 * (0.3420201433 - 7 * 0.5 * 0.0301536896)
//       = 0.3420201433 - 0.1055379136 = 0.2364822297
//   alpha = 45 deg, cos^2 branch: f = 2/7 * 0.5 = 0.1428571429
//  mu = 0.1 (K = 10, K/7 = 1.4286, switch at 55.01 deg):
//   alpha = 30 deg: f = 0.2 * (sin 60 - 0.7 * 0.25) = 0.2 * (0.8660254038 - 0.175)
//                     = 0.1382050808
//   alpha = 60 deg: f = 2/7 * cos^2 60 = 2/7 * 0.25 = 0.0714285714
//  mu = 0.3 (K = 3.333, K/7 = 0.4762, switch at 25.46 deg):
//   alpha = 5 deg: sin 10 = 0.1736481777, sin^2 5 = 0.0075961235
//     f = 0.6 * (0.1736481777 - 2.1 * 0.0075961235) = 0.6 * 0.1576963184 = 0.0946177910
//   alpha = 90 deg: f = 2/7 cos^2 90 = 0
constexpr double handTol = 1e-9;

TEST(Finnie, HandValuesSlidingBranch)
{
    EXPECT_NEAR(erosion::finnieF(deg(10), 0.5), 0.2364822297, handTol);
    EXPECT_NEAR(erosion::finnieF(deg(30), 0.1), 0.1382050808, handTol);
    EXPECT_NEAR(erosion::finnieF(deg(5), 0.3), 0.0946177910, handTol);
    EXPECT_EQ(erosion::finnieF(0.0, 0.3), 0.0);
}

TEST(Finnie, HandValuesCosineBranch)
{
    EXPECT_NEAR(erosion::finnieF(deg(45), 0.5), 0.1428571429, handTol);
    EXPECT_NEAR(erosion::finnieF(deg(60), 0.1), 0.0714285714, handTol);
    EXPECT_NEAR(erosion::finnieF(pi/2, 0.3), 0.0, handTol);
}

TEST(Finnie, ZeroFrictionGivesNothing)
{
    // K = inf: the sliding branch holds at every angle and 2/K [...] = 0.
    for (int i = 0; i <= 90; ++i)
    {
        EXPECT_EQ(erosion::finnieF(deg(i), 0.0), 0.0);
    }
}

// The slope of f is bounded by 2 mu (2 + 7 mu) on the sliding branch and 2/7 on the
// cosine branch, so two samples h apart differ by at most h * that bound (+ round-off);
// a jump anywhere shows up as a violation.
double slopeBound(double mu) { return std::max(2.0*mu*(2.0 + 7.0*mu), 2.0/7.0); }

TEST(Finnie, ContinuousAtSwitchAngle)
{
    for (const double mu : {0.1, 0.3, 0.5, 1.0})
    {
        const double ac = std::atan(1.0/(7.0*mu));   // tan(alpha) = K/7
        const double h = 1e-9;
        const double below = erosion::finnieF(ac - h, mu);
        const double above = erosion::finnieF(ac + h, mu);
        EXPECT_NEAR(below, above, 2.0*h*slopeBound(mu) + 1e-15) << "mu " << mu;

        // and the branches are the ones of the formula on each side
        const double a1 = ac - 1e-3;
        const double a2 = ac + 1e-3;
        EXPECT_NEAR
        (
            erosion::finnieF(a1, mu),
            2.0*mu*(std::sin(2*a1) - 7.0*mu*std::sin(a1)*std::sin(a1)), 1e-14
        );
        EXPECT_NEAR(erosion::finnieF(a2, mu), 2.0/7.0*std::cos(a2)*std::cos(a2), 1e-14);
        // both expressions meet at ac: f(ac) = 2/7 cos^2(ac)
        EXPECT_NEAR(erosion::finnieF(ac, mu), 2.0/7.0*std::cos(ac)*std::cos(ac), 1e-14);
    }
}

TEST(Finnie, NoJumpAnywhere)
{
    for (const double mu : {0.05, 0.2, 0.5, 2.0})
    {
        const int n = 200000;
        const double h = (pi/2)/n;
        double prev = erosion::finnieF(0.0, mu);
        for (int i = 1; i <= n; ++i)
        {
            const double f = erosion::finnieF(std::min(i*h, pi/2), mu);
            ASSERT_LE(std::abs(f - prev), h*slopeBound(mu) + 1e-15) << "mu " << mu << " i " << i;
            prev = f;
        }
    }
}

TEST(Finnie, MaximumAtTan2AlphaEquals2KOver7)
{
    for (const double mu : {0.1, 0.3, 0.5, 1.0})
    {
        const double K = 1.0/mu;
        const double am = 0.5*std::atan(2.0*K/7.0);
        // analytic maximum: f_max = mu sqrt(4 + 49 mu^2) - 7 mu^2
        EXPECT_NEAR(erosion::finnieF(am, mu), mu*std::sqrt(4.0 + 49.0*mu*mu) - 7.0*mu*mu, 1e-14);
        // it precedes the switch angle (seed: "slightly higher angle")
        EXPECT_LT(am, std::atan(K/7.0));
        // golden-section search for the numerical maximum, independent of the formula
        double a = 0.0, b = pi/2;
        const double g = 0.5*(std::sqrt(5.0) - 1.0);
        for (int it = 0; it < 200; ++it)
        {
            const double c = b - g*(b - a), d = a + g*(b - a);
            if (erosion::finnieF(c, mu) > erosion::finnieF(d, mu)) b = d; else a = c;
        }
        // f is quadratic near the top, so f-comparisons resolve the argument to about
        // sqrt(eps) ~ 1e-8 relative: 1e-6 rad is a safe bound.
        EXPECT_NEAR(0.5*(a + b), am, 1e-6) << "mu " << mu;
        for (int i = 0; i <= 900; ++i)
        {
            EXPECT_LE(erosion::finnieF(deg(0.1*i), mu), erosion::finnieF(am, mu) + 1e-15);
        }
    }
}

TEST(Finnie, ImpactAngleAndEnergy)
{
    const Eigen::Vector3d n(0, 0, 1);
    const double a = deg(25);
    const double v = 20.0;
    const Eigen::Vector3d vin(v*std::cos(a), 0.0, -v*std::sin(a));
    EXPECT_NEAR(erosion::impactAngle(vin, n), a, 1e-14);
    // leaving or tangential contact point: no impact angle
    EXPECT_EQ(erosion::impactAngle(Eigen::Vector3d(3, 0, 0.1), n), 0.0);
    EXPECT_EQ(erosion::impactAngle(Eigen::Vector3d(3, 0, 0), n), 0.0);
    EXPECT_EQ(erosion::impactAngle(Eigen::Vector3d(0, 0, 0), n), 0.0);
    EXPECT_NEAR(erosion::impactAngle(Eigen::Vector3d(0, 0, -2), n), pi/2, 1e-15);

    // E = 1/4 (m v^2/2) f, checked with hand value f(25 deg, mu 0.3 -> switch 25.46)
    // sin 50 = 0.7660444431, sin^2 25 = 0.1786061952:
    // f = 0.6 (0.7660444431 - 2.1 * 0.1786061952) = 0.6 * 0.3909714332 = 0.2345828600
    const double m = 1e-6;
    EXPECT_NEAR(erosion::finnieEnergy(m, vin, n, 0.3), 0.25*0.5*m*v*v*0.2345828600, 1e-13);
}

TEST(Finnie, BadInput)
{
    EXPECT_THROW(erosion::finnieF(0.1, -0.1), erosion::Error);
    EXPECT_THROW(erosion::finnieF(-0.1, 0.3), erosion::Error);
    EXPECT_THROW(erosion::finnieF(2.0, 0.3), erosion::Error);
    EXPECT_THROW(erosion::finnieF(0.1, std::nan("")), erosion::Error);
    try
    {
        erosion::finnieF(0.1, -0.25);
        FAIL();
    }
    catch (const erosion::Error& e)
    {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("-0.25"), std::string::npos) << msg;
        EXPECT_NE(msg.find("0 <= mu"), std::string::npos) << msg;
    }
}

} // namespace
