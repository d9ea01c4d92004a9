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

using Walk = TrajectoryWalk;

}  // namespace

AgentState Trajectory::state_at(double t) const {
  if (samples.size() == 1 || t <= t_begin()) return samples.front();
  if (t >= t_end()) return samples.back();
  const std::size_t i = interval_of(samples, t);
  return Walk::interpolate(samples[i], samples[i + 1], t);
}

std::vector<AgentState> Trajectory::states_at(const std::vector<double>& times) const {
  std::vector<AgentState> out;
  out.reserve(times.size());
  Walk walk(*this);
  for (double t : times) out.push_back(walk.state_at(t));
  return out;
}

double Trajectory::acceleration_at(double t) const {
  if (samples.size() < 2) return 0;
  const std::size_t i = interval_of(samples, t);
  return Walk::slope_of_speed(samples[i], samples[i + 1]);
}

double Trajectory::yaw_rate_at(double t) const {
  if (samples.size() < 2) return 0;
  const std::size_t i = interval_of(samples, t);
  return Walk::turn_rate(samples[i], samples[i + 1]);
}

}  // namespace fraccol::risk
