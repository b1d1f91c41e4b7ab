#pragma once
// Summary statistics of a list of values, computed the same way whatever the thread count:
// sums go over fixed-size blocks that are combined in order, percentiles come from a sort.
#include <cstddef>
#include <array>
#include <vector>

namespace advol {

constexpr int kHistogramBins = 20;

// kHistogramBins equal bins over [lo, hi]; bin k is [lo + k w, lo + (k+1) w), the last one also
// holds hi. Values outside [lo, hi] are counted in below/above, not folded into the end bins.
struct Histogram {
  double lo = 0, hi = 1;
  std::array<long, kHistogramBins> counts{};
  long below = 0, above = 0;
};

struct ScalarStats {
  long count = 0;       // finite values
  long non_finite = 0;  // NaN or infinite values, left out of everything else
  double min = 0, mean = 0, max = 0;
  double p1 = 0, p5 = 0, p50 = 0, p95 = 0, p99 = 0;
  Histogram histogram;
};

// Sum of the values in blocks of kSumBlock, blocks summed in parallel and added in block order:
// the same bits for any number of threads.
constexpr size_t kSumBlock = 4096;
double deterministic_sum(const std::vector<double>& values);

// The p-th percentile (0..100) of sorted values by linear interpolation between closest ranks
// (numpy's default): position p/100 * (n-1). 0 for an empty list.
double percentile_of_sorted(const std::vector<double>& sorted, double p);

Histogram make_histogram(const std::vector<double>& values, double lo, double hi);

ScalarStats summarize(const std::vector<double>& values, double histogram_lo, double histogram_hi);

}  // namespace advol
