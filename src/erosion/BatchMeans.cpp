// Batch means (BatchMeans.hpp): Student's t, the interval, the series of batches.
#include "erosion/BatchMeans.hpp"

#include "erosion/Error.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <istream>
#include <ostream>
#include <string>

namespace erosion {

namespace {

//- The continued fraction of the regularized incomplete beta function I_x(a, b)
//  (modified Lentz; converges for x < (a + 1)/(a + b + 2))
double betaFraction(double a, double b, double x)
{
    constexpr double tiny = 1e-300;
    constexpr double eps = 1e-15;
    double c = 1.0;
    double d = 1.0 - (a + b)*x/(a + 1.0);
    d = 1.0/(std::abs(d) < tiny ? tiny : d);
    double h = d;
    for (int m = 1; m <= 1000; ++m)
    {
        const double m2 = 2.0*m;
        double aa = m*(b - m)*x/((a + m2 - 1.0)*(a + m2));
        d = 1.0 + aa*d;
        d = 1.0/(std::abs(d) < tiny ? tiny : d);
        c = 1.0 + aa/c;
        c = std::abs(c) < tiny ? tiny : c;
        h *= d*c;
        aa = -(a + m)*(a + b + m)*x/((a + m2)*(a + m2 + 1.0));
        d = 1.0 + aa*d;
        d = 1.0/(std::abs(d) < tiny ? tiny : d);
        c = 1.0 + aa/c;
        c = std::abs(c) < tiny ? tiny : c;
        const double del = d*c;
        h *= del;
        if (std::abs(del - 1.0) < eps)
        {
            break;
        }
    }
    return h;
}

//- I_x(a, b)
double incompleteBeta(double a, double b, double x)
{
    if (x <= 0.0) return 0.0;
    if (x >= 1.0) return 1.0;
    const double lnFront =
        std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b)
      + a*std::log(x) + b*std::log1p(-x);
    if (x < (a + 1.0)/(a + b + 2.0))
    {
        return std::exp(lnFront)*betaFraction(a, b, x)/a;
    }
    return 1.0 - std::exp(lnFront)*betaFraction(b, a, 1.0 - x)/b;
}

void checkConfidence(double c)
{
    if (!(c > 0.0 && c < 1.0))
    {
        throw Error
        (
            "erosion: confidence level " + std::to_string(c)
          + " out of range: allowed (0, 1), e.g. 0.95"
        );
    }
}

} // namespace


double studentTCdf(double t, int dof)
{
    if (dof < 1)
    {
        throw Error("erosion: Student's t with " + std::to_string(dof) + " degrees of freedom: at least 1");
    }
    const double nu = dof;
    const double tail = 0.5*incompleteBeta(0.5*nu, 0.5, nu/(nu + t*t));
    return t >= 0.0 ? 1.0 - tail : tail;
}


double studentT(double confidence, int dof)
{
    checkConfidence(confidence);
    if (dof < 1)
    {
        throw Error("erosion: Student's t with " + std::to_string(dof) + " degrees of freedom: at least 1");
    }
    // P(|T| <= t) = 1 - I_{nu/(nu+t^2)}(nu/2, 1/2), increasing in t: bisection on a
    // bracket that doubles until it holds the quantile
    const double target = 0.5*(1.0 + confidence);
    double lo = 0.0, hi = 2.0;
    while (studentTCdf(hi, dof) < target)
    {
        lo = hi;
        hi *= 2.0;
    }
    for (int i = 0; i < 200 && hi - lo > 1e-13*hi; ++i)
    {
        const double mid = 0.5*(lo + hi);
        (studentTCdf(mid, dof) < target ? lo : hi) = mid;
    }
    return 0.5*(lo + hi);
}


double RateInterval::relativeHalfWidth() const
{
    return mean != 0.0 ? halfWidth/std::abs(mean) : std::numeric_limits<double>::infinity();
}


RateInterval batchMeans
(
    const std::vector<double>& dq,
    const std::vector<double>& dt,
    double confidence
)
{
    checkConfidence(confidence);
    if (dq.size() != dt.size())
    {
        throw Error
        (
            "erosion: batchMeans: " + std::to_string(dq.size()) + " increments but "
          + std::to_string(dt.size()) + " durations"
        );
    }
    RateInterval r;
    const std::size_t n = dq.size();
    r.batches = int(n);
    double q = 0.0, T = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (dt[i] < 0.0)
        {
            throw Error("erosion: batchMeans: a batch of negative duration");
        }
        q += dq[i];
        T += dt[i];
    }
    if (T <= 0.0)
    {
        return r;
    }
    r.mean = q/T;
    if (n < 2)
    {
        return r;
    }
    const double dtm = T/double(n);
    double ss = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
        const double e = dq[i] - r.mean*dt[i];
        ss += e*e;
    }
    const double s = std::sqrt(ss/double(n - 1))/dtm;
    r.halfWidth = studentT(confidence, int(n) - 1)*s/std::sqrt(double(n));
    return r;
}


// * * * * * * * * * * * * * * * * BatchSeries * * * * * * * * * * * * * * * //

BatchSeries::BatchSeries
(
    double start, double batchLength, int minBatches, std::size_t nChannels
)
:
    start_(start),
    length_(batchLength),
    minBatches_(minBatches),
    nChannels_(nChannels)
{
    if (!(batchLength > 0.0))
    {
        throw Error
        (
            "erosion: statistics: batch length " + std::to_string(batchLength)
          + " s out of range: allowed > 0"
        );
    }
    if (minBatches < 2)
    {
        throw Error
        (
            "erosion: statistics: batches " + std::to_string(minBatches)
          + " out of range: allowed >= 2 (10 to 30 usual)"
        );
    }
}


bool BatchSeries::due(double t) const
{
    const double last = times_.empty() ? start_ : times_.back();
    return t >= last + length_*(1.0 - 1e-9);
}


void BatchSeries::setBaseline(const std::vector<double>& values)
{
    if (values.size() != nChannels_)
    {
        throw Error("erosion: statistics: baseline of the wrong size");
    }
    times_.assign(1, start_);
    values_ = values;
}


void BatchSeries::add(double t, const std::vector<double>& values)
{
    if (times_.empty())
    {
        throw Error("erosion: statistics: a batch closed before the baseline was set");
    }
    if (values.size() != nChannels_)
    {
        throw Error
        (
            "erosion: statistics: " + std::to_string(values.size()) + " values for "
          + std::to_string(nChannels_) + " channels"
        );
    }
    if (!(t > times_.back()))
    {
        throw Error("erosion: statistics: a batch boundary not after the last one");
    }
    times_.push_back(t);
    values_.insert(values_.end(), values.begin(), values.end());
    if (nBatches() >= 2*minBatches_)
    {
        mergePairs();
    }
}


void BatchSeries::mergePairs()
{
    // keep boundaries 0, 2, 4, ...: n batches of twice the length
    std::size_t k = 0;
    for (std::size_t j = 0; j < times_.size(); j += 2, ++k)
    {
        times_[k] = times_[j];
        for (std::size_t c = 0; c < nChannels_; ++c)
        {
            values_[k*nChannels_ + c] = values_[j*nChannels_ + c];
        }
    }
    times_.resize(k);
    values_.resize(k*nChannels_);
    length_ *= 2.0;
}


std::vector<double> BatchSeries::durations() const
{
    std::vector<double> d;
    for (std::size_t k = 1; k < times_.size(); ++k)
    {
        d.push_back(times_[k] - times_[k - 1]);
    }
    return d;
}


std::vector<double> BatchSeries::increments
(
    const std::vector<std::size_t>& channels,
    const std::vector<double>& weights
) const
{
    if (channels.size() != weights.size())
    {
        throw Error("erosion: statistics: one weight per channel listed");
    }
    std::vector<double> inc;
    for (std::size_t k = 1; k < times_.size(); ++k)
    {
        double s = 0.0;
        for (std::size_t j = 0; j < channels.size(); ++j)
        {
            const std::size_t c = channels[j];
            s += weights[j]*(value(k, c) - value(k - 1, c));
        }
        inc.push_back(s);
    }
    return inc;
}


double BatchSeries::total(std::size_t c) const
{
    return times_.size() < 2 ? 0.0 : value(times_.size() - 1, c) - value(0, c);
}


void BatchSeries::writeState(std::ostream& os) const
{
    char buf[64];
    os << "batchSeries " << nChannels_ << ' ' << times_.size();
    for (double x : {start_, length_})
    {
        std::snprintf(buf, sizeof buf, " %a", x);
        os << buf;
    }
    os << '\n';
    for (std::size_t k = 0; k < times_.size(); ++k)
    {
        std::snprintf(buf, sizeof buf, "%a", times_[k]);
        os << buf;
        for (std::size_t c = 0; c < nChannels_; ++c)
        {
            std::snprintf(buf, sizeof buf, " %a", value(k, c));
            os << buf;
        }
        os << '\n';
    }
}


void BatchSeries::readState(std::istream& is)
{
    auto number = [&is]()
    {
        std::string t;
        if (!(is >> t))
        {
            throw Error("erosion: statistics: unexpected end of the restart state");
        }
        char* end = nullptr;
        const double x = std::strtod(t.c_str(), &end);
        if (end == t.c_str() || *end != '\0')
        {
            throw Error("erosion: statistics: '" + t + "' in the restart state is not a number");
        }
        return x;
    };
    std::string tag;
    if (!(is >> tag) || tag != "batchSeries")
    {
        throw Error("erosion: statistics: the restart state has no batch series ('" + tag + "')");
    }
    const double nc = number();
    const double nt = number();
    if (std::size_t(nc) != nChannels_)
    {
        throw Error
        (
            "erosion: statistics: the restart state holds " + std::to_string(std::size_t(nc))
          + " channels, this case " + std::to_string(nChannels_)
          + " (the patches, regions or models changed: remove the state to start afresh)"
        );
    }
    start_ = number();
    length_ = number();
    times_.resize(std::size_t(nt));
    values_.resize(std::size_t(nt)*nChannels_);
    for (std::size_t k = 0; k < times_.size(); ++k)
    {
        times_[k] = number();
        for (std::size_t c = 0; c < nChannels_; ++c)
        {
            values_[k*nChannels_ + c] = number();
        }
    }
}

} // namespace erosion
