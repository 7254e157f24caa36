// Particle size distributions, plain C++17: each draws one diameter from the
// caller's std::mt19937_64 (the injector's, saved in its restart state) and
// knows its analytic mean, which the unit tests check the sampler against.
//
// The laws of OpenFOAM v1912's lagrangian/distributionModels, with their
// keywords and their samplers (inverse CDF, or rejection where OpenFOAM
// rejects), u = a uniform draw in [0, 1):
//   FixedValue        value
//   Normal            expectation, variance, minValue, maxValue:
//                     x = erfInv(a + u (b - a)) variance + expectation,
//                     a, b = erf((minValue|maxValue - expectation)/variance), with
//                     OpenFOAM's approximate erfInv (Winitzki, a = 0.147). As in
//                     v1912, 'variance' is a width: the untruncated law is normal
//                     with standard deviation variance/sqrt(2).
//   RosinRammler      minValue, maxValue, d, n: a Weibull law shifted by minValue,
//                     x = minValue + d (-ln(1 - u K))^(1/n),
//                     K = 1 - exp(-((maxValue - minValue)/d)^n)
//   MassRosinRammler  minValue, maxValue, d, n: x = d P^-1(3/n + 1, u)^(1/n), drawn
//                     again while outside [minValue, maxValue] (P^-1: inverse of
//                     the regularised lower incomplete gamma function)
//   General           a tabulated, piecewise linear density (x, y); the inverse of
//                     its piecewise quadratic CDF
// and the project's own laws (the flat syntax of the injectors' sizeDistribution,
// kept for the cases written for it; bit-identical samples):
//   TruncatedNormal        mean d, standard deviation sigma, in [min, max], by
//                          rejection with std::normal_distribution
//   TruncatedRosinRammler  F(x) = 1 - exp(-(x/d)^n) truncated to [min, max],
//                          inverse CDF (not shifted: unlike RosinRammler)
#pragma once

#include <random>
#include <utility>
#include <vector>

namespace sizes {

using Rng = std::mt19937_64;

//- A uniform draw in [0, 1)
double uniform01(Rng& rng);

//- Regularised lower incomplete gamma function P(a, x), a > 0, x >= 0
double gammaP(double a, double x);
//- Its inverse in x: P(a, x) = p, p in [0, 1]
double inverseGammaP(double a, double p);
//- OpenFOAM v1912's approximation of the inverse error function
double erfInvApprox(double y);

class FixedValue
{
    double value_;
public:
    explicit FixedValue(double value);
    double sample(Rng&) const { return value_; }
    double min() const { return value_; }
    double max() const { return value_; }
    double mean() const { return value_; }
};

class Normal
{
    double expectation_, variance_, min_, max_;
public:
    Normal(double expectation, double variance, double minValue, double maxValue);
    double sample(Rng& rng) const;
    double min() const { return min_; }
    double max() const { return max_; }
    //- The exact mean of the truncated normal law of standard deviation
    //  variance/sqrt(2) (the sampler's erfInv is approximate, to about 1e-4)
    double mean() const;
};

class RosinRammler
{
    double min_, max_, d_, n_;
public:
    RosinRammler(double minValue, double maxValue, double d, double n);
    double sample(Rng& rng) const;
    double min() const { return min_; }
    double max() const { return max_; }
    double mean() const;
};

class MassRosinRammler
{
    double min_, max_, d_, n_;
public:
    MassRosinRammler(double minValue, double maxValue, double d, double n);
    double sample(Rng& rng) const;
    double min() const { return min_; }
    double max() const { return max_; }
    double mean() const;
};

class General
{
    std::vector<double> x_;
    std::vector<double> y_;          //!< normalised density
    std::vector<double> integral_;   //!< normalised CDF at x_
    double mean_;
public:
    //- xy: at least two points of increasing x, y >= 0, not all zero
    explicit General(const std::vector<std::pair<double, double>>& xy);
    double sample(Rng& rng) const;
    double min() const { return x_.front(); }
    double max() const { return x_.back(); }
    double mean() const { return mean_; }
};

class TruncatedNormal
{
    double mean_, sigma_, min_, max_;
public:
    TruncatedNormal(double mean, double sigma, double minValue, double maxValue);
    double sample(Rng& rng) const;
    double min() const { return min_; }
    double max() const { return max_; }
    double mean() const;
};

class TruncatedRosinRammler
{
    double d_, n_, min_, max_;
public:
    TruncatedRosinRammler(double d, double n, double minValue, double maxValue);
    double sample(Rng& rng) const;
    double min() const { return min_; }
    double max() const { return max_; }
    double mean() const;
};

} // namespace sizes
