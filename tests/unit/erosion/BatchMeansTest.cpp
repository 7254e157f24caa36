// Batch-means confidence intervals of erosion rates (physics 3.5): Student's t against
// its tables, the interval's algebra, the series' merging and restart, and the
// coverage of the stated 95 % intervals on synthetic impact streams of known rate.
#include "erosion/BatchMeans.hpp"
#include "erosion/Error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

using erosion::BatchSeries;
using erosion::RateInterval;

// Two-sided quantiles from the tables (Abramowitz & Stegun 26.7; values to 9 digits
// from the inverse of the exact distribution function)
TEST(StudentT, MatchesTheTables)
{
    struct Row { double conf; int dof; double t; };
    for (const Row& r : {
            Row{0.95, 1, 12.7062047}, Row{0.95, 2, 4.30265273}, Row{0.95, 4, 2.77644511},
            Row{0.95, 9, 2.26215716}, Row{0.95, 19, 2.09302405}, Row{0.95, 30, 2.04227246},
            Row{0.95, 1000, 1.96233908}, Row{0.99, 10, 3.16927267}, Row{0.90, 5, 2.01504837}})
    {
        EXPECT_NEAR(erosion::studentT(r.conf, r.dof), r.t, 2e-8*r.t) << r.conf << " " << r.dof;
    }
}

TEST(StudentT, DistributionFunctionExactValues)
{
    // dof 1 is Cauchy: F(t) = 1/2 + atan(t)/pi; dof 2: F(t) = 1/2 + t/(2 sqrt(2 + t^2))
    for (double t : {-3.0, -0.5, 0.0, 0.7, 1.0, 4.0, 40.0})
    {
        EXPECT_NEAR(erosion::studentTCdf(t, 1), 0.5 + std::atan(t)/M_PI, 1e-13) << t;
        EXPECT_NEAR(erosion::studentTCdf(t, 2), 0.5 + t/(2*std::sqrt(2 + t*t)), 1e-13) << t;
    }
}

TEST(StudentT, RejectsBadArguments)
{
    EXPECT_THROW(erosion::studentT(1.0, 5), erosion::Error);
    EXPECT_THROW(erosion::studentT(0.0, 5), erosion::Error);
    EXPECT_THROW(erosion::studentT(0.95, 0), erosion::Error);
}

TEST(BatchMeans, IntervalOfEqualBatchesIsTheTextbookOne)
{
    // rates 1..5 over batches of 0.5 s: mean 3, s = sqrt(2.5), hw = t(0.95,4) s/sqrt(5)
    const std::vector<double> dq{0.5, 1.0, 1.5, 2.0, 2.5}, dt(5, 0.5);
    const RateInterval r = erosion::batchMeans(dq, dt, 0.95);
    EXPECT_DOUBLE_EQ(r.mean, 3.0);
    EXPECT_NEAR(r.halfWidth, 2.77644511*std::sqrt(2.5)/std::sqrt(5.0), 1e-7);
    EXPECT_EQ(r.batches, 5);
    EXPECT_NEAR(r.relativeHalfWidth(), r.halfWidth/3.0, 1e-15);
}

TEST(BatchMeans, TooFewBatchesGiveNoInterval)
{
    EXPECT_TRUE(std::isinf(erosion::batchMeans({1.0}, {1.0}, 0.95).halfWidth));
    EXPECT_TRUE(std::isinf(erosion::batchMeans({}, {}, 0.95).relativeHalfWidth()));
    EXPECT_THROW(erosion::batchMeans({1.0, 2.0}, {1.0}, 0.95), erosion::Error);
    EXPECT_THROW(erosion::batchMeans({1.0, 2.0}, {1.0, -1.0}, 0.95), erosion::Error);
}

TEST(BatchSeries, MergesPairsKeepingTheWindowAndBetweenNAnd2NBatches)
{
    BatchSeries s(1.0, 0.01, 5, 2);
    s.setBaseline({3.0, 0.0});
    double t = 1.0;
    int added = 0;
    while (t < 2.0)
    {
        t += 0.0037;    // "CFD steps" that do not divide the batch length
        if (s.due(t))
        {
            s.add(t, {3.0 + 2.0*(t - 1.0), t*t});
            ++added;
            if (added >= 5)
            {
                EXPECT_GE(s.nBatches(), 5);
            }
            EXPECT_LT(s.nBatches(), 10);
        }
    }
    EXPECT_DOUBLE_EQ(s.times().front(), 1.0);
    EXPECT_NEAR(s.total(0), 2.0*(s.times().back() - 1.0), 1e-12);
    double sum = 0;
    for (double d : s.durations()) sum += d;
    EXPECT_NEAR(sum, s.times().back() - 1.0, 1e-12);
    // a linear channel has a rate of exactly 2 and no spread
    const RateInterval r = erosion::batchMeans(s.increments({0}, {1.0}), s.durations(), 0.95);
    EXPECT_NEAR(r.mean, 2.0, 1e-10);
    EXPECT_LT(r.halfWidth, 1e-9);
    EXPECT_GT(s.batchLength(), 0.01);
}

TEST(BatchSeries, RestartContinuesExactly)
{
    BatchSeries a(0.0, 0.1, 3, 3);
    a.setBaseline({0, 1, 2});
    for (int k = 1; k <= 7; ++k) a.add(0.1*k, {0.3*k, 1 + 0.7*k*k, 2.0/k});
    std::stringstream ss;
    a.writeState(ss);
    BatchSeries b(5.0, 1.0, 3, 3);
    b.readState(ss);
    a.add(0.8, {1, 2, 3});
    b.add(0.8, {1, 2, 3});
    ASSERT_EQ(a.times(), b.times());
    for (std::size_t k = 0; k < a.times().size(); ++k)
        for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(a.value(k, c), b.value(k, c));
    EXPECT_EQ(a.batchLength(), b.batchLength());
    std::stringstream s2;
    a.writeState(s2);
    BatchSeries wrong(0.0, 0.1, 3, 2);
    EXPECT_THROW(wrong.readState(s2), erosion::Error);
}

TEST(BatchSeries, RejectsBadSettings)
{
    EXPECT_THROW(BatchSeries(0, 0.0, 10, 1), erosion::Error);
    EXPECT_THROW(BatchSeries(0, 0.1, 1, 1), erosion::Error);
    BatchSeries s(0, 0.1, 10, 1);
    EXPECT_THROW(s.add(0.1, {1}), erosion::Error);   // no baseline
    s.setBaseline({0});
    EXPECT_THROW(s.add(0.1, {1, 2}), erosion::Error);
    s.add(0.1, {1});
    EXPECT_THROW(s.add(0.1, {2}), erosion::Error);   // not after the last
}

namespace {

//- A synthetic impact stream over [0, T] of known mean erosion rate, observed at the
//  end of "CFD steps" of length dt through a BatchSeries, as the solver observes it.
//  clustered: each arrival is a particle that bounces K ~ 1 + Poisson(2) times, the
//  bounces a mean of T/400 apart (correlated impacts); otherwise single impacts.
//  The energy of an impact is lognormal (sigma 1: a heavy spread, as impact energies
//  are). Returns the stated interval; rate the true mean rate.
RateInterval syntheticRun
(
    std::mt19937_64& rng, bool clustered, int minBatches, double& rate
)
{
    const double T = 1.0, dt = T/517.0, arrivals = 300.0;
    std::poisson_distribution<int> nArrivals(arrivals*T);
    std::uniform_real_distribution<double> u(0.0, T);
    std::lognormal_distribution<double> energy(0.0, 1.0);
    std::poisson_distribution<int> extraBounces(2.0);
    std::exponential_distribution<double> gap(400.0/T);
    const double meanEnergy = std::exp(0.5);
    rate = arrivals*(clustered ? 3.0 : 1.0)*meanEnergy;

    std::vector<double> times, energies;
    const int n = nArrivals(rng);
    for (int i = 0; i < n; ++i)
    {
        double t = u(rng);
        const int k = clustered ? 1 + extraBounces(rng) : 1;
        for (int j = 0; j < k; ++j)
        {
            if (j > 0) t += gap(rng);
            // a bounce after T belongs to the next window: the stream is stationary
            // only if arrivals before 0 bring theirs in, which the window start misses
            if (t < T) { times.push_back(t); energies.push_back(energy(rng)); }
        }
    }
    // arrivals before the window whose bounces fall in it (stationary stream)
    if (clustered)
    {
        std::poisson_distribution<int> early(arrivals*0.05*T);
        std::uniform_real_distribution<double> ue(-0.05*T, 0.0);
        const int ne = early(rng);
        for (int i = 0; i < ne; ++i)
        {
            double t = ue(rng);
            const int k = 1 + extraBounces(rng);
            for (int j = 0; j < k; ++j)
            {
                if (j > 0) t += gap(rng);
                if (t >= 0 && t < T) { times.push_back(t); energies.push_back(energy(rng)); }
            }
        }
    }
    std::vector<std::size_t> order(times.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return times[a] < times[b]; });

    BatchSeries s(0.0, 1.7*dt, minBatches, 1);
    s.setBaseline({0.0});
    double cum = 0.0;
    std::size_t next = 0;
    for (int step = 1; step <= 517; ++step)
    {
        const double t = step == 517 ? T : step*dt;
        while (next < order.size() && times[order[next]] < t) cum += energies[order[next++]];
        if (s.due(t)) s.add(t, {cum});
    }
    return erosion::batchMeans(s.increments({0}, {1.0}), s.durations(), 0.95);
}

//- The share of repeats whose interval covers the true rate; normalQuantile: with
//  1.96 in place of Student's t
double coverage(bool clustered, int minBatches, bool normalQuantile, unsigned seed)
{
    std::mt19937_64 rng(seed);
    const int repeats = 4000;
    int covered = 0;
    for (int r = 0; r < repeats; ++r)
    {
        double rate = 0;
        const RateInterval ci = syntheticRun(rng, clustered, minBatches, rate);
        const double scale =
            normalQuantile ? 1.959964/erosion::studentT(0.95, ci.batches - 1) : 1.0;
        if (std::abs(ci.mean - rate) <= scale*ci.halfWidth) ++covered;
    }
    return double(covered)/repeats;
}

} // namespace

// The stated 95 % intervals cover the true rate in 95 +- 3 % of 4000 repeats (the
// binomial spread of the count is 0.34 %): independent impacts, and impacts in
// correlated trains of bounces, 10 to 20 batches and 5 to 10.
TEST(BatchMeansCoverage, IndependentImpacts)
{
    const double c = coverage(false, 10, false, 11);
    std::printf("          coverage of the 95 %% intervals, independent impacts: %.4f\n", c);
    EXPECT_NEAR(c, 0.95, 0.03);
}

TEST(BatchMeansCoverage, CorrelatedTrainsOfImpacts)
{
    const double c10 = coverage(true, 10, false, 12);
    const double c5 = coverage(true, 5, false, 13);
    std::printf("          coverage of the 95 %% intervals, trains of bounces: %.4f (10-20 batches), %.4f (5-10)\n", c10, c5);
    EXPECT_NEAR(c10, 0.95, 0.03);
    EXPECT_NEAR(c5, 0.95, 0.03);
}

// The coverage test can tell a wrong interval: the normal quantile 1.96 in place of
// Student's t with 3 to 5 batches covers 81 to 88 % (P(|T_2..4| <= 1.96))
TEST(BatchMeansCoverage, DetectsTheNormalQuantileWithFewBatches)
{
    const double c = coverage(false, 3, true, 14);
    std::printf("          coverage with the normal quantile and 3-5 batches: %.4f\n", c);
    EXPECT_LT(c, 0.92);
}
