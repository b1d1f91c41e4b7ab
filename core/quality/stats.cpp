#include "core/quality/stats.h"

#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace advol {

double deterministic_sum(const std::vector<double>& values) {
  const size_t blocks = (values.size() + kSumBlock - 1) / kSumBlock;
  std::vector<double> partial(blocks, 0.0);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, blocks), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t b = r.begin(); b != r.end(); ++b) {
      double s = 0;
      const size_t end = std::min(values.size(), (b + 1) * kSumBlock);
      for (size_t i = b * kSumBlock; i < end; ++i) s += values[i];
      partial[b] = s;
    }
  });
  double total = 0;
  for (double s : partial) total += s;
  return total;
}

double percentile_of_sorted(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return 0.0;
  const double position = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(sorted.size() - 1);
  const size_t below = static_cast<size_t>(std::floor(position));
  const size_t above = std::min(below + 1, sorted.size() - 1);
  const double t = position - static_cast<double>(below);
  return sorted[below] + t * (sorted[above] - sorted[below]);
}

Histogram make_histogram(const std::vector<double>& values, double lo, double hi) {
  Histogram h;
  h.lo = lo;
  h.hi = hi;
  const double width = (hi - lo) / kHistogramBins;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    if (v < lo) { ++h.below; continue; }
    if (v > hi) { ++h.above; continue; }
    int bin = width > 0 ? static_cast<int>(std::floor((v - lo) / width)) : 0;
    h.counts[std::clamp(bin, 0, kHistogramBins - 1)]++;
  }
  return h;
}

ScalarStats summarize(const std::vector<double>& values, double histogram_lo, double histogram_hi) {
  ScalarStats s;
  std::vector<double> finite;
  finite.reserve(values.size());
  for (double v : values) {
    if (std::isfinite(v)) finite.push_back(v);
    else ++s.non_finite;
  }
  s.histogram = make_histogram(finite, histogram_lo, histogram_hi);
  s.count = static_cast<long>(finite.size());
  if (finite.empty()) return s;
  s.mean = deterministic_sum(finite) / static_cast<double>(finite.size());
  std::sort(finite.begin(), finite.end());
  s.min = finite.front();
  s.max = finite.back();
  s.p1 = percentile_of_sorted(finite, 1);
  s.p5 = percentile_of_sorted(finite, 5);
  s.p50 = percentile_of_sorted(finite, 50);
  s.p95 = percentile_of_sorted(finite, 95);
  s.p99 = percentile_of_sorted(finite, 99);
  return s;
}

}  // namespace advol
