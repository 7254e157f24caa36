// Size distributions: every sampler's mean over many draws against the law's
// analytic mean, within 3 standard errors (the draws are from a fixed seed, so
// the outcome is reproducible; 3 standard errors would be exceeded by chance
// 0.3 % of the time for a new seed), the incomplete gamma function and its
// inverse, and the flat syntax's samplers against the formulas they replace,
// bit for bit.
#include "particleSizes/SizeDistributions.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

using namespace sizes;

namespace {

struct Moments
{
    double mean;
    double standardError;
    double min;
    double max;
};

template<class Law>
Moments draw(const Law& law, int n, unsigned seed = 12345u)
{
    Rng rng(seed);
    double s = 0, s2 = 0;
    double lo = 1e300, hi = -1e300;
    for (int i = 0; i < n; ++i)
    {
        const double x = law.sample(rng);
        s += x;
        s2 += x*x;
        lo = std::min(lo, x);
        hi = std::max(hi, x);
    }
    const double m = s/n;
    const double var = std::max(0.0, s2/n - m*m)*n/(n - 1.0);
    return {m, std::sqrt(var/n), lo, hi};
}

template<class Law>
void expectMean(const Law& law, int n = 200000)
{
    const Moments m = draw(law, n);
    EXPECT_NEAR(m.mean, law.mean(), 3*m.standardError)
        << "sample mean " << m.mean << ", analytic " << law.mean()
        << ", standard error " << m.standardError;
    EXPECT_GE(m.min, law.min());
    EXPECT_LE(m.max, law.max());
}

} // namespace


TEST(GammaP, KnownValuesAndInverse)
{
    // P(1, x) = 1 - exp(-x); P(0.5, x) = erf(sqrt(x))
    EXPECT_NEAR(gammaP(1.0, 2.0), 1 - std::exp(-2.0), 1e-14);
    EXPECT_NEAR(gammaP(0.5, 0.7), std::erf(std::sqrt(0.7)), 1e-14);
    EXPECT_NEAR(gammaP(3.0, 10.0), 1 - std::exp(-10.0)*(1 + 10 + 50), 1e-14);
    for (double a : {0.3, 1.0, 1.857, 4.0, 20.0})
    {
        for (double p : {1e-6, 0.01, 0.3, 0.5, 0.9, 0.999999})
        {
            const double x = inverseGammaP(a, p);
            EXPECT_NEAR(gammaP(a, x), p, 1e-12*std::max(p, 1e-3)) << "a " << a << " p " << p;
        }
    }
}

TEST(ErfInvApprox, CloseToTheInverseOfErf)
{
    for (double x : {-2.0, -0.5, 0.1, 1.0, 2.5})
    {
        EXPECT_NEAR(erfInvApprox(std::erf(x)), x, 2e-3*std::fabs(x));
    }
}

TEST(FixedValue, AlwaysTheValue)
{
    const FixedValue law(250e-6);
    Rng rng(1);
    EXPECT_EQ(law.sample(rng), 250e-6);
    EXPECT_EQ(law.mean(), 250e-6);
}

TEST(Normal, MeanOfTheTruncatedLaw)
{
    // v1912's width 'variance' = sqrt(2) standard deviations
    expectMean(Normal(200e-6, 50e-6, 100e-6, 400e-6));     // asymmetric window
    expectMean(Normal(200e-6, 50e-6, 150e-6, 250e-6));     // symmetric, narrow
}

TEST(Normal, StandardDeviationIsVarianceOverSqrt2)
{
    // A window of +-6 standard deviations: the untruncated law
    const double w = 10e-6;
    const Normal law(200e-6, w, 200e-6 - 6*w/std::sqrt(2.0), 200e-6 + 6*w/std::sqrt(2.0));
    const Moments m = draw(law, 200000);
    const double sd = m.standardError*std::sqrt(200000.0);
    EXPECT_NEAR(sd, w/std::sqrt(2.0), 0.01*w/std::sqrt(2.0));
}

TEST(RosinRammler, MeanOfTheShiftedTruncatedWeibull)
{
    expectMean(RosinRammler(100e-6, 400e-6, 150e-6, 3.0));
    expectMean(RosinRammler(50e-6, 5000e-6, 150e-6, 1.2));
}

TEST(MassRosinRammler, MeanOfTheGammaLawInTheWindow)
{
    expectMean(MassRosinRammler(100e-6, 500e-6, 200e-6, 3.5), 50000);
    expectMean(MassRosinRammler(10e-6, 2000e-6, 200e-6, 1.5), 50000);
}

TEST(General, MeanOfThePiecewiseLinearDensity)
{
    // A triangle, a flat step and a ramp to zero
    expectMean(General({{100e-6, 0}, {200e-6, 1}, {300e-6, 0}}));
    expectMean(General({{100e-6, 1}, {150e-6, 1}, {200e-6, 3}, {400e-6, 0}}));
    // Uniform: the mean is the middle
    EXPECT_NEAR(General({{1e-4, 2}, {3e-4, 2}}).mean(), 2e-4, 1e-18);
}

TEST(TruncatedNormal, MeanOfTheTruncatedLaw)
{
    expectMean(TruncatedNormal(200e-6, 40e-6, 120e-6, 350e-6));
}

TEST(TruncatedRosinRammler, MeanOfTheTruncatedWeibull)
{
    expectMean(TruncatedRosinRammler(225e-6, 3.5, 150e-6, 300e-6));
}

// The formulas of the flat syntax before its laws moved here: the samples of
// the case tests must not change
TEST(FlatSyntax, SamplesBitIdenticalToTheFormerFormulas)
{
    const double d = 225e-6, n = 3.5, lo = 150e-6, hi = 300e-6, sigma = 30e-6;
    {
        const TruncatedRosinRammler law(d, n, lo, hi);
        Rng a(7), b(7);
        for (int i = 0; i < 1000; ++i)
        {
            std::uniform_real_distribution<double> u01(0.0, 1.0);
            const double Fmin = 1 - std::exp(-std::pow(lo/d, n));
            const double Fmax = 1 - std::exp(-std::pow(hi/d, n));
            const double F = Fmin + u01(b)*(Fmax - Fmin);
            const double ref = std::min(std::max(d*std::pow(-std::log(1 - F), 1/n), lo), hi);
            ASSERT_EQ(law.sample(a), ref);
        }
        EXPECT_EQ(a, b);
    }
    {
        const TruncatedNormal law(d, sigma, lo, hi);
        Rng a(7), b(7);
        for (int i = 0; i < 1000; ++i)
        {
            std::normal_distribution<double> nd(d, sigma);
            double ref = -1;
            for (int k = 0; k < 1000 && ref < 0; ++k)
            {
                const double x = nd(b);
                if (x >= lo && x <= hi) ref = x;
            }
            ASSERT_EQ(law.sample(a), ref);
        }
        EXPECT_EQ(a, b);
    }
}

TEST(Construction, RejectsBadParameters)
{
    EXPECT_THROW(FixedValue(0), std::invalid_argument);
    EXPECT_THROW(Normal(1e-4, 1e-5, 2e-4, 1e-4), std::invalid_argument);
    EXPECT_THROW(RosinRammler(1e-4, 2e-4, -1, 3), std::invalid_argument);
    EXPECT_THROW(MassRosinRammler(1e-4, 2e-4, 1e-6, 3), std::invalid_argument);
    EXPECT_THROW(General({{1e-4, 1}}), std::invalid_argument);
    EXPECT_THROW(General({{2e-4, 1}, {1e-4, 1}}), std::invalid_argument);
}
