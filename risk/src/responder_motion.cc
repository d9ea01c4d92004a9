#include "fraccol/risk/responder_motion.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "fraccol/risk/interval_search.h"

namespace fraccol::risk {

LoggedProgress::LoggedProgress(std::vector<double> t, std::vector<double> s,
                               std::vector<double> v)
    : t_(std::move(t)), s_(std::move(s)), v_(std::move(v)) {
  assert(!t_.empty() && t_.size() == s_.size() && t_.size() == v_.size());
}

std::size_t LoggedProgress::interval(double t) const {
  return interval_index(t_, t, [](double sample_t) { return sample_t; });
}

double LoggedProgress::s_at(double t) const {
  if (t <= t_.front()) return s_.front();
  if (t >= t_.back()) return s_.back() + std::max(v_.back(), 0.0) * (t - t_.back());
  return s_on(interval(t), t);
}

double LoggedProgress::s_on(std::size_t i, double t) const {
  const double u = (t - t_[i]) / (t_[i + 1] - t_[i]);
  return s_[i] + u * (s_[i + 1] - s_[i]);
}

std::vector<double> LoggedProgress::s_at(const std::vector<double>& times) const {
  std::vector<double> out;
  out.reserve(times.size());
  std::size_t i = 0;
  for (double t : times) {
    if (t <= t_.front() || t >= t_.back()) {
      out.push_back(s_at(t));
      continue;
    }
    i = interval_index_from(t_, t, i, [](double x) { return x; });  // interval(t)
    out.push_back(s_on(i, t));
  }
  return out;
}

double LoggedProgress::v_at(double t) const {
  if (t <= t_.front()) return v_.front();
  if (t >= t_.back()) return v_.back();
  const std::size_t i = interval(t);
  const double u = (t - t_[i]) / (t_[i + 1] - t_[i]);
  return v_[i] + u * (v_[i + 1] - v_[i]);
}

double LoggedProgress::decel_at(double t) const {
  if (t_.size() < 2 || t >= t_.back()) return 0;
  const std::size_t i = interval(t);
  return std::max(0.0, -(v_[i + 1] - v_[i]) / (t_[i + 1] - t_[i]));
}

double LoggedProgress::max_speed_from(double t) const {
  double v = v_at(t);
  for (std::size_t i = v_.size(); i-- > 0 && t_[i] > t;) v = std::max(v, v_[i]);
  return v;
}

ResponderMotion make_motion(const LoggedProgress& logged, const Response& response) {
  return make_motion(std::isfinite(response.t_react) ? logged.at(response.t_react)
                                                     : LoggedProgress::Point{0, 0, 0},
                     response);
}

ResponderMotion make_motion(const LoggedProgress::Point& at_react, const Response& response) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  ResponderMotion m{};
  m.t_react = response.t_react;
  m.jerk = response.jerk;
  m.decel = response.decel;
  if (!std::isfinite(m.t_react)) {
    m.t_ramp = m.t_stop = kInf;
    return m;
  }
  m.s0 = at_react.s;
  m.v0 = std::max(0.0, at_react.v);
  // Never eases off: the ramp starts from the logged deceleration and only ever hardens.
  m.a0 = response.hold_logged ? at_react.decel : 0.0;
  m.decel = response.hold_logged ? std::max(m.decel, m.a0) : 0.0;
  const double ramp = (m.decel - m.a0) / m.jerk;
  // Does the responder stop during the ramp? v(τ) = 0 at τ = (−a0 + √(a0² + 2·j·v0)) / j.
  const double tau_stop_ramp = (-m.a0 + std::sqrt(m.a0 * m.a0 + 2.0 * m.jerk * m.v0)) / m.jerk;
  if (tau_stop_ramp <= ramp) {
    m.t_ramp = m.t_stop = m.t_react + tau_stop_ramp;
    m.s1 = m.s_stop = ramp_s(m, tau_stop_ramp);
    m.v1 = 0;
    return m;
  }
  m.t_ramp = m.t_react + ramp;
  m.s1 = ramp_s(m, ramp);
  m.v1 = ramp_v(m, ramp);
  if (m.decel <= 0) {
    m.t_stop = kInf;
    m.s_stop = kInf;
    return m;
  }
  m.t_stop = m.t_ramp + m.v1 / m.decel;
  m.s_stop = m.s1 + 0.5 * m.v1 * m.v1 / m.decel;
  return m;
}

}  // namespace fraccol::risk
