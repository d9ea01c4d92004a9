#pragma once
// Logged motion of one agent. World frame, SI units: x, y of the box centre in metres,
// heading in radians counter-clockwise from +x, speed in m/s along the heading, t in s.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fraccol/risk/agent.h"
#include "fraccol/risk/geometry.h"
#include "fraccol/risk/interval_search.h"

namespace fraccol::risk {

struct AgentState {
  double t = 0;        ///< simulation time [s]
  double x = 0;        ///< box centre, world x [m]
  double y = 0;        ///< box centre, world y [m]
  double heading = 0;  ///< [rad], counter-clockwise from +x
  double speed = 0;    ///< [m/s], signed along the heading
};

struct Trajectory {
  std::string id;
  AgentType type = AgentType::kPassenger;
  double length = 0;            ///< box extent along the heading [m], > 0
  double width = 0;             ///< box extent across the heading [m], > 0
  std::optional<double> mass;   ///< [kg]; estimated from the footprint when absent
  std::vector<AgentState> samples;  ///< strictly increasing t, at least one

  double t_begin() const { return samples.front().t; }
  double t_end() const { return samples.back().t; }

  /// Linear interpolation between the samples around `t` (heading along the shorter arc);
  /// clamped to the first/last sample outside [t_begin, t_end].
  AgentState state_at(double t) const;
  /// state_at for each of `times` (non-decreasing) in one pass over the samples.
  std::vector<AgentState> states_at(const std::vector<double>& times) const;
  /// Longitudinal acceleration [m/s²] at `t`: slope of speed over the sample interval that
  /// contains `t` (0 for a single sample).
  double acceleration_at(double t) const;
  /// Yaw rate [rad/s] at `t`: wrapped heading difference over the containing interval.
  double yaw_rate_at(double t) const;
};

/// A trajectory read at non-decreasing times in one forward walk over its samples: states_at
/// is made of it, and a loop that reads a log sample by sample uses it directly (inline, so
/// that such a loop pays no call per sample). One walk serves one sequence of times; its
/// answers are Trajectory's at those times.
class TrajectoryWalk {
 public:
  /// `x` must outlive the walk, its samples unchanged.
  explicit TrajectoryWalk(const Trajectory& x) : s_(x.samples) {}

  /// Trajectory::state_at(t); t no earlier than the time of the walk's previous query.
  AgentState state_at(double t) {
    if (s_.size() == 1 || t <= s_.front().t) return s_.front();
    if (t >= s_.back().t) return s_.back();
    advance(t);
    return interpolate(s_[i_], s_[i_ + 1], t);
  }
  /// Trajectory::acceleration_at(t) and yaw_rate_at(t), of the one interval holding t.
  struct Rates {
    double acceleration = 0;  ///< [m/s²]
    double yaw_rate = 0;      ///< [rad/s]
  };
  Rates rates_at(double t) {
    if (s_.size() < 2) return {};
    const std::size_t i = interval_at(t);
    return {slope_of_speed(s_[i], s_[i + 1]), turn_rate(s_[i], s_[i + 1])};
  }

  /// Linear interpolation at t between two samples (heading along the shorter arc).
  static AgentState interpolate(const AgentState& a, const AgentState& b, double t) {
    const double u = (t - a.t) / (b.t - a.t);
    AgentState out;
    out.t = t;
    out.x = a.x + u * (b.x - a.x);
    out.y = a.y + u * (b.y - a.y);
    out.heading = wrap_angle(a.heading + u * heading_change(a, b));
    out.speed = a.speed + u * (b.speed - a.speed);
    return out;
  }
  static double slope_of_speed(const AgentState& a, const AgentState& b) {
    return (b.speed - a.speed) / (b.t - a.t);
  }
  static double heading_change(const AgentState& a, const AgentState& b) {
    return wrap_angle(b.heading - a.heading);
  }
  static double turn_rate(const AgentState& a, const AgentState& b) {
    return heading_change(a, b) / (b.t - a.t);
  }

 private:
  // The walk's interval: the one with s[i].t <= t < s[i+1].t, for t inside the log.
  void advance(double t) {
    i_ = interval_index_from(s_, t, i_, [](const AgentState& a) { return a.t; });
  }
  // Index of the interval holding t, clamped to the first and last; two samples at least.
  std::size_t interval_at(double t) {
    if (t >= s_.back().t) return s_.size() - 2;
    if (!(t > s_.front().t)) return 0;
    advance(t);
    return i_;
  }

  std::span<const AgentState> s_;  // (a copy of the view: no reload of the vector per query)
  std::size_t i_ = 0;
};

}  // namespace fraccol::risk
