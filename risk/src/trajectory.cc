#include "fraccol/risk/trajectory.h"

#include <algorithm>

#include "fraccol/risk/geometry.h"
#include "fraccol/risk/interval_search.h"

namespace fraccol::risk {
namespace {

// Index i of the interval [samples[i], samples[i+1]] containing t (clamped to the ends).
std::size_t interval_of(const std::vector<AgentState>& s, double t) {
  return interval_index(s, t, [](const AgentState& a) { return a.t; });
}

// interval_of for each of `times` (non-decreasing), walking forward instead of searching.
template <class F>
std::vector<double> per_interval(const std::vector<AgentState>& s,
                                 const std::vector<double>& times, F f) {
  std::vector<double> out;
  out.reserve(times.size());
  if (s.size() < 2) {
    out.assign(times.size(), 0.0);
    return out;
  }
  std::size_t i = 0;
  for (double t : times) {
    std::size_t at = 0;
    if (t >= s.back().t) {
      at = s.size() - 2;
    } else if (t > s.front().t) {
      while (s[i + 1].t <= t) ++i;  // the interval with s[i].t <= t < s[i+1].t
      at = i;
    }
    out.push_back(f(s[at], s[at + 1]));
  }
  return out;
}

double slope_of_speed(const AgentState& a, const AgentState& b) {
  return (b.speed - a.speed) / (b.t - a.t);
}

double heading_change(const AgentState& a, const AgentState& b) {
  return wrap_angle(b.heading - a.heading);
}

double turn_rate(const AgentState& a, const AgentState& b) {
  return heading_change(a, b) / (b.t - a.t);
}

}  // namespace

namespace {

// Linear interpolation at t between two samples (heading along the shorter arc).
AgentState interpolate(const AgentState& a, const AgentState& b, double t) {
  const double u = (t - a.t) / (b.t - a.t);
  AgentState out;
  out.t = t;
  out.x = a.x + u * (b.x - a.x);
  out.y = a.y + u * (b.y - a.y);
  out.heading = wrap_angle(a.heading + u * heading_change(a, b));
  out.speed = a.speed + u * (b.speed - a.speed);
  return out;
}

}  // namespace

AgentState Trajectory::state_at(double t) const {
  if (samples.size() == 1 || t <= t_begin()) return samples.front();
  if (t >= t_end()) return samples.back();
  const std::size_t i = interval_of(samples, t);
  return interpolate(samples[i], samples[i + 1], t);
}

std::vector<AgentState> Trajectory::states_at(const std::vector<double>& times) const {
  std::vector<AgentState> out;
  out.reserve(times.size());
  std::size_t i = 0;
  for (double t : times) {
    if (samples.size() == 1 || t <= t_begin()) {
      out.push_back(samples.front());
    } else if (t >= t_end()) {
      out.push_back(samples.back());
    } else {
      while (samples[i + 1].t <= t) ++i;  // the interval with samples[i].t <= t < samples[i+1].t
      out.push_back(interpolate(samples[i], samples[i + 1], t));
    }
  }
  return out;
}

double Trajectory::acceleration_at(double t) const {
  if (samples.size() < 2) return 0;
  const std::size_t i = interval_of(samples, t);
  return slope_of_speed(samples[i], samples[i + 1]);
}

double Trajectory::yaw_rate_at(double t) const {
  if (samples.size() < 2) return 0;
  const std::size_t i = interval_of(samples, t);
  return turn_rate(samples[i], samples[i + 1]);
}

// (Lambdas, not the functions' pointers: per_interval then inlines them.)
std::vector<double> Trajectory::accelerations_at(const std::vector<double>& times) const {
  return per_interval(samples, times,
                      [](const AgentState& a, const AgentState& b) { return slope_of_speed(a, b); });
}

std::vector<double> Trajectory::yaw_rates_at(const std::vector<double>& times) const {
  return per_interval(samples, times,
                      [](const AgentState& a, const AgentState& b) { return turn_rate(a, b); });
}

}  // namespace fraccol::risk
