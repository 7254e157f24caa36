// Confidence intervals of erosion rates by batch means (physics 3.5).
//
// Impacts on a wall are a random stream: the erosion of a face, a patch or a region
// over a window [t0, t] estimates a rate whose statistical error the run itself can
// measure. The window is cut into n consecutive batches; when the batches are long
// against the correlation time of the stream (one particle's train of bounces, a
// bubble passing a tube), their rates are independent and nearly normal, and
//     r   = sum_i dQ_i / sum_i dt_i                    (the window's rate)
//     s^2 = sum_i (dQ_i - r dt_i)^2 / ((n - 1) dtm^2)  (dtm = mean batch length)
//     r +- t_{(1+c)/2, n-1} s / sqrt(n)
// is a confidence interval of level c (the ratio estimator: batches of unequal length,
// as a CFD step that ends past a batch boundary makes them, weigh by their length).
//
// BatchSeries keeps the cumulative values of any number of channels (patch totals,
// per-face values) at the batch boundaries. It starts with batches of a given length
// and, whenever 2n batches are complete, merges neighbours pairwise (n batches of twice
// the length): the batches then always cover the whole window, their number stays
// between n and 2n, and their length grows with the window (Schmeiser, Oper. Res. 30
// (1982) 556: 10 to 30 batches suffice; n = 10 by default).
#pragma once

#include <cstddef>
#include <iosfwd>
#include <limits>
#include <vector>

namespace erosion {

//- The two-sided quantile of Student's t distribution: P(|T| <= t) = confidence for
//  T with dof degrees of freedom. Throws erosion::Error for confidence outside (0, 1)
//  or dof < 1.
double studentT(double confidence, int dof);

//- Student's t distribution function P(T <= t) for dof degrees of freedom (dof >= 1).
double studentTCdf(double t, int dof);

//- A rate and its confidence interval
struct RateInterval
{
    double mean = 0.0;
    double halfWidth = std::numeric_limits<double>::infinity();
    int batches = 0;

    //- halfWidth/|mean|; infinite for mean == 0
    double relativeHalfWidth() const;
};

//- The batch-means interval of the rate from the increments dQ_i of a cumulative
//  quantity over batches of durations dt_i (both of the same size n). Fewer than 2
//  batches, or a total duration <= 0: the mean (if any) with an infinite half-width.
//  Throws erosion::Error for sizes that differ, a duration < 0 or a confidence
//  outside (0, 1).
RateInterval batchMeans
(
    const std::vector<double>& increments,
    const std::vector<double>& durations,
    double confidence
);

class BatchSeries
{
public:
    //- Batches from time start, first of length batchLength (> 0), kept between
    //  minBatches and 2 minBatches (minBatches >= 2) once that many are complete;
    //  every snapshot holds nChannels values. Throws erosion::Error for values out
    //  of range.
    BatchSeries(double start, double batchLength, int minBatches, std::size_t nChannels);

    //- Whether time t has reached the end of the running batch (within a relative
    //  round-off of 1e-9 of the batch length)
    bool due(double t) const;

    //- Close the running batch at time t (> the last boundary) with the channels'
    //  cumulative values there (size nChannels); merges pairs when 2 minBatches
    //  batches are complete. The first call may come at or after start: the
    //  snapshot at start is then the first call's baseline (see setBaseline).
    //  Throws erosion::Error for a size mismatch or a time not after the last.
    void add(double t, const std::vector<double>& values);

    //- The cumulative values at the start (taken before the first batch); required
    //  before add()
    void setBaseline(const std::vector<double>& values);
    bool hasBaseline() const { return !times_.empty(); }

    std::size_t nChannels() const { return nChannels_; }
    int nBatches() const { return times_.empty() ? 0 : int(times_.size()) - 1; }
    //- Nominal length of the running batch
    double batchLength() const { return length_; }
    double start() const { return start_; }
    //- Boundary times: start, then the end of each complete batch
    const std::vector<double>& times() const { return times_; }
    //- Cumulative value of channel c at boundary k
    double value(std::size_t k, std::size_t c) const { return values_[k*nChannels_ + c]; }

    //- Durations of the complete batches
    std::vector<double> durations() const;
    //- Increments over each complete batch of sum_c w_c x_c for the channels
    //  listed (weights w, one per channel listed)
    std::vector<double> increments
    (
        const std::vector<std::size_t>& channels,
        const std::vector<double>& weights
    ) const;
    //- Increment of channel c over the whole window
    double total(std::size_t c) const;

    //- Restart state (text, hexfloat doubles: continues bit-exactly)
    void writeState(std::ostream& os) const;
    //- Throws erosion::Error for a state of another channel count or an unreadable one
    void readState(std::istream& is);

private:
    void mergePairs();

    double start_;
    double length_;
    int minBatches_;
    std::size_t nChannels_;
    std::vector<double> times_;    // size nBatches + 1 (empty before the baseline)
    std::vector<double> values_;   // (nBatches + 1) x nChannels
};

} // namespace erosion
