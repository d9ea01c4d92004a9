#pragma once
// Which interval of a sampled axis holds a value: the searches shared by logged
// trajectories (trajectory.h) and logged responder motion (responder_motion.h) over time, and
// road paths (road_path.h) over arclength.
#include <algorithm>
#include <cstddef>
#include <iterator>

namespace fraccol::risk {

/// Index i of the interval [t_i, t_i+1] of `samples` holding `t`, where `time_of(sample)` is
/// a sample's time [s] (or arclength [m]) and these strictly increase; clamped to the ends: 0 at or before the
/// first sample (and with fewer than two), n − 2 at or after the last. O(log n).
template <typename Samples, typename TimeOf>
std::size_t interval_index(const Samples& samples, double t, TimeOf time_of) {
  const std::size_t n = std::size(samples);
  if (n < 2 || t <= time_of(samples.front())) return 0;
  if (t >= time_of(samples.back())) return n - 2;
  const auto it = std::upper_bound(std::begin(samples), std::end(samples), t,
                                   [&](double v, const auto& sample) { return v < time_of(sample); });
  return static_cast<std::size_t>(it - std::begin(samples)) - 1;
}

/// The same walked forward from interval `from`, for values that only grow (a walk along a
/// road, a run of sample times): the first interval at or after `from` whose end lies beyond
/// `t`, n − 2 at most — interval_index(samples, t, time_of) whenever that is at or after
/// `from`. O(intervals walked).
template <typename Samples, typename TimeOf>
std::size_t interval_index_from(const Samples& samples, double t, std::size_t from,
                                TimeOf time_of) {
  const std::size_t n = std::size(samples);
  if (n < 2) return from;
  const std::size_t last = n - 2;
  while (from < last && time_of(samples[from + 1]) <= t) ++from;
  return from;
}

}  // namespace fraccol::risk
