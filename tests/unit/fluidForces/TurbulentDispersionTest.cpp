// The random walk of turbulent dispersion (physics 4.5): the counter-based
// normal numbers (moments, independence, reproducibility), the eddy lifetime
// against hand values, the renewal at most one step late, and the spread of
// fluid tracers against the fixed-eddy result and Taylor's with T_L = T_e/2.
#include "fluidForces/TurbulentDispersion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace fluid::dispersion;

TEST(TurbulentDispersion, NormalMoments)
{
    // 3 x 200000 numbers: mean 0, variance 1, kurtosis 3, no correlation
    // between the components of one draw nor between neighbouring keys
    const int n = 200000;
    double s1[3] = {0, 0, 0}, s2[3] = {0, 0, 0}, s4[3] = {0, 0, 0};
    double c01 = 0, c12 = 0, cNext = 0;
    std::array<double, 3> prev{{0, 0, 0}};
    for (int i = 0; i < n; ++i)
    {
        const std::array<double, 3> z = normals(drawKey(7, i, 3, 0));
        for (int c = 0; c < 3; ++c)
        {
            s1[c] += z[c];
            s2[c] += z[c]*z[c];
            s4[c] += z[c]*z[c]*z[c]*z[c];
        }
        c01 += z[0]*z[1];
        c12 += z[1]*z[2];
        cNext += z[0]*prev[0];
        prev = z;
    }
    const double se = 1/std::sqrt(double(n));
    for (int c = 0; c < 3; ++c)
    {
        EXPECT_NEAR(s1[c]/n, 0, 4*se);
        EXPECT_NEAR(s2[c]/n, 1, 4*std::sqrt(2.0)*se);
        EXPECT_NEAR(s4[c]/n, 3, 4*std::sqrt(96.0)*se);
    }
    EXPECT_NEAR(c01/n, 0, 4*se);
    EXPECT_NEAR(c12/n, 0, 4*se);
    EXPECT_NEAR(cNext/n, 0, 4*se);
}

TEST(TurbulentDispersion, KeysAreReproducibleAndDistinct)
{
    const std::uint64_t k = drawKey(1, 42, 1000, 3);
    EXPECT_EQ(k, drawKey(1, 42, 1000, 3));
    EXPECT_EQ(normals(k), normals(drawKey(1, 42, 1000, 3)));
    EXPECT_NE(k, drawKey(2, 42, 1000, 3));
    EXPECT_NE(k, drawKey(1, 43, 1000, 3));
    EXPECT_NE(k, drawKey(1, 42, 1001, 3));
    EXPECT_NE(k, drawKey(1, 42, 1000, 4));
    // swapping the step and the sub-step gives another key
    EXPECT_NE(drawKey(1, 42, 3, 1000), k);
    for (unsigned j = 0; j < 4; ++j)
    {
        const double u = uniform(k, j);
        EXPECT_GT(u, 0);
        EXPECT_LT(u, 1);
    }
}

TEST(TurbulentDispersion, EddyLifetimeHandValues)
{
    // k = 1.5, epsilon = 150: k/epsilon = 0.01 s; crossing at slip 2 m/s:
    // 0.16432 1.5^1.5/(150 2) = 1.00630e-3 s
    EXPECT_DOUBLE_EQ(eddyLifetime(1.5, 150, 0), 0.01);
    EXPECT_NEAR(eddyLifetime(1.5, 150, 2), 0.16432*std::pow(1.5, 1.5)/300, 1e-15);
    EXPECT_NEAR(eddyLifetime(1.5, 150, 2), 1.0063e-3, 1e-7);
    // the crossing time is the shorter one above slip c_ps sqrt(k)
    const double slipEqual = cps*std::sqrt(1.5);
    EXPECT_NEAR(eddyLifetime(1.5, 150, slipEqual), 0.01, 1e-15);
    EXPECT_DOUBLE_EQ(eddyLifetime(1.5, 150, 0.5*slipEqual), 0.01);
    // no turbulence: no eddy
    EXPECT_EQ(eddyLifetime(0, 150, 1), 0);
    EXPECT_EQ(eddyLifetime(1.5, 0, 1), 0);
    EXPECT_EQ(sigma(0), 0);
    EXPECT_DOUBLE_EQ(sigma(1.5), 1);
}

TEST(TurbulentDispersion, RenewalAtMostOneStepLate)
{
    // T_e = 1, steps of h: each eddy lasts ceil(T_e/h) steps, also where
    // T_e/h is an integer (the age is a sum of steps, with its round-off)
    for (const double h : {0.1, 0.3, 1.0/3.0, 0.25, 0.7, 1.0, 2.5})
    {
        Eddy e;
        std::vector<int> starts;
        for (int s = 0; s < 200; ++s)
        {
            if (renew(e, 1.0, 1.5, drawKey(1, 0, 0, s)))
            {
                starts.push_back(s);
            }
            e.age += h;
        }
        const int expect = int(std::ceil(1.0/h - 1e-9));
        ASSERT_GE(starts.size(), 2u);
        for (std::size_t j = 1; j < starts.size(); ++j)
        {
            EXPECT_EQ(starts[j] - starts[j - 1], expect) << "h = " << h;
        }
        EXPECT_EQ(starts[0], 0);
    }
    // zero turbulence: every step draws u' = 0
    Eddy e;
    EXPECT_TRUE(renew(e, 0, 0, drawKey(1, 0, 0, 0)));
    EXPECT_EQ(e.u[0], 0);
}

TEST(TurbulentDispersion, FluctuationAtMostFiveSigma)
{
    // 400000 eddies: |u'| <= 5 sigma (about 6 of them beyond it unclamped),
    // the variance per component still 2k/3
    const double k = 1.5;
    double sum2 = 0, largest = 0;
    const int n = 400000;
    for (int i = 0; i < n; ++i)
    {
        Eddy e;
        renew(e, 1, k, drawKey(11, i, 0, 0));
        const double u2 = e.u[0]*e.u[0] + e.u[1]*e.u[1] + e.u[2]*e.u[2];
        sum2 += u2;
        largest = std::max(largest, std::sqrt(u2));
    }
    EXPECT_LE(largest, maxNormal*sigma(k)*(1 + 1e-12));
    EXPECT_NEAR(sum2/(3*n), 2*k/3, 4*std::sqrt(2.0/(3*n)));
}

TEST(TurbulentDispersion, TracerSpreadAgainstTaylor)
{
    // Fluid tracers (v = U + u') in homogeneous turbulence, zero mean flow,
    // k = 1.5 m2/s2 (sigma = 1 m/s), k/epsilon = T_e = 0.01 s, steps of
    // T_e/50. Every eddy lives T_e exactly and all begin at t = 0: the mean
    // square displacement is sigma^2 T_e^2 (n + f^2) (fixedEddySpread). The
    // velocity's autocorrelation is triangular, 1 - tau/T_e over one T_e, its
    // integral T_L = T_e/2; Taylor's result with that T_L is the same for
    // t >> T_e (2 sigma^2 T_L t) and within 10 % from t = 8 T_e on (6.7 %
    // there, 1.6 % at 32 T_e).
    const double k = 1.5, epsilon = 150, Te = k/epsilon, h = Te/50;
    const int nWalkers = 20000;
    const std::vector<int> at = {25, 50, 100, 400, 800, 1600};   // steps
    std::vector<double> sum(at.size(), 0), sumSq(at.size(), 0);
    for (int p = 0; p < nWalkers; ++p)
    {
        Eddy e;
        double x[3] = {0, 0, 0};
        std::size_t next = 0;
        for (int s = 0; s < at.back(); ++s)
        {
            renew(e, eddyLifetime(k, epsilon, 0), k, drawKey(5, p, 0, s));
            for (int c = 0; c < 3; ++c) x[c] += e.u[c]*h;
            e.age += h;
            if (s + 1 == at[next])
            {
                for (int c = 0; c < 3; ++c)
                {
                    sum[next] += x[c]*x[c];
                    sumSq[next] += x[c]*x[c]*x[c]*x[c];
                }
                ++next;
            }
        }
    }
    const double sig = sigma(k);
    for (std::size_t j = 0; j < at.size(); ++j)
    {
        const double t = at[j]*h;
        const double m = 3.0*nWalkers;
        const double mean = sum[j]/m;
        const double se = std::sqrt((sumSq[j]/m - mean*mean)/m);
        const double model = fixedEddySpread(t, sig, Te);
        const double taylor = taylorSpread(t, sig, Te/2);
        std::printf
        (
            "    t/T_e %5.1f  <x^2> %.5e m2 (statistical error %.2f %%),"
            " fixed-eddy %.5e (%+.2f %%), Taylor T_L = T_e/2 %.5e (%+.2f %%)\n",
            t/Te, mean, 100*se/mean, model, 100*(mean/model - 1),
            taylor, 100*(mean/taylor - 1)
        );
        EXPECT_LT(se/mean, 0.02);
        EXPECT_NEAR(mean, model, 4*se);
        if (t >= 8*Te)
        {
            EXPECT_NEAR(mean/taylor, 1, 0.10);
        }
    }
}
