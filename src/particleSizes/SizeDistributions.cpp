#include "particleSizes/SizeDistributions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sizes {

namespace {

constexpr double pi = 3.14159265358979323846;

void require(bool ok, const std::string& what)
{
    if (!ok) throw std::invalid_argument(what);
}

void requireWindow(double minValue, double maxValue, const char* law)
{
    require
    (
        minValue > 0 && std::isfinite(maxValue) && minValue <= maxValue,
        std::string(law) + ": need 0 < minValue <= maxValue"
    );
}

//- Standard normal CDF
double Phi(double z)
{
    return 0.5*std::erfc(-z/std::sqrt(2.0));
}

//- Standard normal density
double phi(double z)
{
    return std::exp(-0.5*z*z)/std::sqrt(2*pi);
}

//- Mean of the normal law (mu, s) truncated to [lo, hi]
double truncatedNormalMean(double mu, double s, double lo, double hi)
{
    if (!(s > 0)) return std::min(std::max(mu, lo), hi);
    const double a = (lo - mu)/s;
    const double b = (hi - mu)/s;
    const double Z = Phi(b) - Phi(a);
    if (!(Z > 0)) return std::min(std::max(mu, lo), hi);
    return mu + s*(phi(a) - phi(b))/Z;
}

//- int_0^c w f(w) dw of the Weibull law (scale d, shape n)
double weibullPartialMean(double d, double n, double c)
{
    return d*std::tgamma(1 + 1/n)*gammaP(1 + 1/n, std::pow(c/d, n));
}

} // namespace


double uniform01(Rng& rng)
{
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    return u01(rng);
}


// Series for x < a + 1, Lentz's continued fraction of Q = 1 - P above
// (Numerical Recipes, 3rd ed., 6.2), both to full double precision
double gammaP(double a, double x)
{
    require(a > 0 && x >= 0, "gammaP: need a > 0, x >= 0");
    if (x == 0) return 0;
    const double lnPre = -x + a*std::log(x) - std::lgamma(a);
    const double eps = std::numeric_limits<double>::epsilon();
    if (x < a + 1)
    {
        double ap = a;
        double del = 1/a;
        double sum = del;
        for (int i = 0; i < 10000; ++i)
        {
            ap += 1;
            del *= x/ap;
            sum += del;
            if (std::fabs(del) < std::fabs(sum)*eps) break;
        }
        return std::min(1.0, sum*std::exp(lnPre));
    }
    const double tiny = std::numeric_limits<double>::min()/eps;
    double b = x + 1 - a;
    double c = 1/tiny;
    double d = 1/b;
    double h = d;
    for (int i = 1; i < 10000; ++i)
    {
        const double an = -i*(i - a);
        b += 2;
        d = an*d + b;
        if (std::fabs(d) < tiny) d = tiny;
        c = b + an/c;
        if (std::fabs(c) < tiny) c = tiny;
        d = 1/d;
        const double del = d*c;
        h *= del;
        if (std::fabs(del - 1) < eps) break;
    }
    return std::max(0.0, 1 - std::exp(lnPre)*h);
}


// Halley's iteration from the first guess of Numerical Recipes (3rd ed., 6.2.1)
double inverseGammaP(double a, double p)
{
    require(a > 0 && p >= 0 && p <= 1, "inverseGammaP: need a > 0, p in [0, 1]");
    if (p <= 0) return 0;
    if (p >= 1) return std::max(100.0, a + 100*std::sqrt(a));
    const double a1 = a - 1;
    const double gln = std::lgamma(a);
    double lna1 = 0;
    double afac = 0;
    double x;
    if (a > 1)
    {
        lna1 = std::log(a1);
        afac = std::exp(a1*(lna1 - 1) - gln);
        const double pp = p < 0.5 ? p : 1 - p;
        const double t = std::sqrt(-2*std::log(pp));
        x = (2.30753 + t*0.27061)/(1 + t*(0.99229 + t*0.04481)) - t;
        if (p < 0.5) x = -x;
        x = std::max(1e-3, a*std::pow(1 - 1/(9*a) - x/(3*std::sqrt(a)), 3));
    }
    else
    {
        const double t = 1 - a*(0.253 + a*0.12);
        x = p < t ? std::pow(p/t, 1/a) : 1 - std::log(1 - (p - t)/(1 - t));
    }
    for (int j = 0; j < 100; ++j)
    {
        if (x <= 0) return 0;
        const double err = gammaP(a, x) - p;
        const double t =
            a > 1
          ? afac*std::exp(-(x - a1) + a1*(std::log(x) - lna1))
          : std::exp(-x + a1*std::log(x) - gln);
        const double u = err/t;
        const double dx = u/(1 - 0.5*std::min(1.0, u*(a1/x - 1)));
        x -= dx;
        if (x <= 0) x = 0.5*(x + dx);
        if (std::fabs(dx) < 1e-14*x) break;
    }
    return x;
}


double erfInvApprox(double y)
{
    const double a = 0.147;
    const double k = 2.0/(pi*a) + 0.5*std::log(1.0 - y*y);
    const double h = std::log(1.0 - y*y)/a;
    const double x = std::sqrt(-k + std::sqrt(k*k - h));
    return y < 0.0 ? -x : x;
}


// ------------------------------------------------------------------ FixedValue

FixedValue::FixedValue(double value)
:
    value_(value)
{
    require(value > 0 && std::isfinite(value), "fixedValue: need value > 0");
}


// ---------------------------------------------------------------------- Normal

Normal::Normal(double expectation, double variance, double minValue, double maxValue)
:
    expectation_(expectation),
    variance_(variance),
    min_(minValue),
    max_(maxValue)
{
    require(variance > 0, "normal: need variance > 0");
    requireWindow(minValue, maxValue, "normal");
}


double Normal::sample(Rng& rng) const
{
    const double a = std::erf((min_ - expectation_)/variance_);
    const double b = std::erf((max_ - expectation_)/variance_);
    const double y = uniform01(rng);
    const double x = erfInvApprox(y*(b - a) + a)*variance_ + expectation_;
    return std::min(std::max(x, min_), max_);
}


double Normal::mean() const
{
    return truncatedNormalMean(expectation_, variance_/std::sqrt(2.0), min_, max_);
}


// ---------------------------------------------------------------- RosinRammler

RosinRammler::RosinRammler(double minValue, double maxValue, double d, double n)
:
    min_(minValue),
    max_(maxValue),
    d_(d),
    n_(n)
{
    require(d > 0 && n > 0, "RosinRammler: need d > 0, n > 0");
    requireWindow(minValue, maxValue, "RosinRammler");
}


double RosinRammler::sample(Rng& rng) const
{
    const double K = 1.0 - std::exp(-std::pow((max_ - min_)/d_, n_));
    const double y = uniform01(rng);
    return min_ + d_*std::pow(-std::log(1.0 - y*K), 1.0/n_);
}


double RosinRammler::mean() const
{
    const double c = max_ - min_;
    const double K = 1.0 - std::exp(-std::pow(c/d_, n_));
    return K > 0 ? min_ + weibullPartialMean(d_, n_, c)/K : min_;
}


// ------------------------------------------------------------ MassRosinRammler

MassRosinRammler::MassRosinRammler(double minValue, double maxValue, double d, double n)
:
    min_(minValue),
    max_(maxValue),
    d_(d),
    n_(n)
{
    require(d > 0 && n > 0, "massRosinRammler: need d > 0, n > 0");
    requireWindow(minValue, maxValue, "massRosinRammler");
    // The rejection loop must end: the window must carry some probability
    const double a = 3/n + 1;
    require
    (
        gammaP(a, std::pow(maxValue/d, n)) - gammaP(a, std::pow(minValue/d, n)) > 1e-9,
        "massRosinRammler: [minValue, maxValue] holds (almost) none of the distribution"
    );
}


double MassRosinRammler::sample(Rng& rng) const
{
    double d;
    do
    {
        const double a = 3/n_ + 1;
        const double P = uniform01(rng);
        const double x = inverseGammaP(a, P);
        d = d_*std::pow(x, 1/n_);
    } while (d < min_ || d > max_);
    return d;
}


// d = d0 x^(1/n) with x ~ Gamma(a, 1), a = 3/n + 1, conditioned on the window:
// E[d] = d0 Gamma(a + 1/n)/Gamma(a) [P(a + 1/n, .)]/[P(a, .)] over the window
double MassRosinRammler::mean() const
{
    const double a = 3/n_ + 1;
    const double xMin = std::pow(min_/d_, n_);
    const double xMax = std::pow(max_/d_, n_);
    const double num = gammaP(a + 1/n_, xMax) - gammaP(a + 1/n_, xMin);
    const double den = gammaP(a, xMax) - gammaP(a, xMin);
    return d_*std::exp(std::lgamma(a + 1/n_) - std::lgamma(a))*num/den;
}


// --------------------------------------------------------------------- General

General::General(const std::vector<std::pair<double, double>>& xy)
:
    mean_(0)
{
    require(xy.size() >= 2, "general: need at least two points (x y)");
    for (std::size_t i = 0; i < xy.size(); ++i)
    {
        require(xy[i].second >= 0, "general: need y >= 0");
        require(i == 0 || xy[i].first > xy[i - 1].first, "general: need increasing x");
        x_.push_back(xy[i].first);
        y_.push_back(xy[i].second);
    }
    require(x_.front() > 0, "general: need x > 0");

    // As OpenFOAM v1912's general::initialise: the CDF at the points, from the
    // trapezoids of the piecewise linear density, then both normalised
    const double eps = 1e-150;    // OpenFOAM's ROOTVSMALL
    const std::size_t n = x_.size();
    integral_.assign(n, 0.0);
    double sumXf = 0;
    for (std::size_t i = 1; i < n; ++i)
    {
        const double k = (y_[i] - y_[i-1])/(x_[i] - x_[i-1] + eps);
        const double d = y_[i-1] - k*x_[i-1];
        const double y1 = x_[i]*(0.5*k*x_[i] + d);
        const double y0 = x_[i-1]*(0.5*k*x_[i-1] + d);
        integral_[i] = (y1 - y0) + integral_[i-1];
        // int x f dx over the segment, f linear
        sumXf +=
            (x_[i] - x_[i-1])/6
           *(y_[i-1]*(2*x_[i-1] + x_[i]) + y_[i]*(x_[i-1] + 2*x_[i]));
    }
    const double sumArea = integral_.back();
    require(sumArea > 0, "general: the density is zero everywhere");
    mean_ = sumXf/sumArea;
    for (std::size_t i = 0; i < n; ++i)
    {
        y_[i] /= sumArea + eps;
        integral_[i] /= sumArea + eps;
    }
}


double General::sample(Rng& rng) const
{
    const double y = uniform01(rng);
    std::size_t n = 1;
    while (n + 1 < integral_.size() && integral_[n] <= y)
    {
        ++n;
    }
    const double k = (y_[n] - y_[n-1])/(x_[n] - x_[n-1]);
    const double d = y_[n-1] - k*x_[n-1];
    const double alpha = y + x_[n-1]*(0.5*k*x_[n-1] + d) - integral_[n-1];
    double x = 0.0;
    if (std::fabs(k) > 1e-15)     // OpenFOAM's SMALL
    {
        const double p = 2.0*d/k;
        const double q = -2.0*alpha/k;
        const double sqrtEr = std::sqrt(0.25*p*p - q);
        const double x1 = -0.5*p + sqrtEr;
        const double x2 = -0.5*p - sqrtEr;
        x = (x1 >= x_[n-1] && x1 <= x_[n]) ? x1 : x2;
    }
    else
    {
        x = alpha/d;
    }
    return x;
}


// ------------------------------------------------------------- TruncatedNormal

TruncatedNormal::TruncatedNormal(double mean, double sigma, double minValue, double maxValue)
:
    mean_(mean),
    sigma_(sigma),
    min_(minValue),
    max_(maxValue)
{
    require(mean > 0 && sigma >= 0, "truncatedNormal: need mean > 0, sigma >= 0");
    requireWindow(minValue, maxValue, "truncatedNormal");
}


double TruncatedNormal::sample(Rng& rng) const
{
    // By rejection (a handful of draws for any sensible window around the mean)
    std::normal_distribution<double> nd(mean_, sigma_);
    for (int i = 0; i < 1000; ++i)
    {
        const double d = nd(rng);
        if (d >= min_ && d <= max_) return d;
    }
    return std::min(std::max(mean_, min_), max_);
}


double TruncatedNormal::mean() const
{
    return truncatedNormalMean(mean_, sigma_, min_, max_);
}


// ------------------------------------------------------- TruncatedRosinRammler

TruncatedRosinRammler::TruncatedRosinRammler
(
    double d, double n, double minValue, double maxValue
)
:
    d_(d),
    n_(n),
    min_(minValue),
    max_(maxValue)
{
    require(d > 0 && n > 0, "truncatedRosinRammler: need d > 0, n > 0");
    requireWindow(minValue, maxValue, "truncatedRosinRammler");
}


double TruncatedRosinRammler::sample(Rng& rng) const
{
    // Inverse of the truncated CDF F(d) = 1 - exp(-(d/d0)^n)
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const double Fmin = 1 - std::exp(-std::pow(min_/d_, n_));
    const double Fmax = 1 - std::exp(-std::pow(max_/d_, n_));
    const double F = Fmin + u01(rng)*(Fmax - Fmin);
    return std::min(std::max(d_*std::pow(-std::log(1 - F), 1/n_), min_), max_);
}


double TruncatedRosinRammler::mean() const
{
    const double Fmin = 1 - std::exp(-std::pow(min_/d_, n_));
    const double Fmax = 1 - std::exp(-std::pow(max_/d_, n_));
    if (!(Fmax > Fmin)) return min_;
    return
        (weibullPartialMean(d_, n_, max_) - weibullPartialMean(d_, n_, min_))
       /(Fmax - Fmin);
}

} // namespace sizes
