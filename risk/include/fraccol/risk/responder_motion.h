#pragma once
// Longitudinal motion of a counterfactual responder along its logged path (paper §3.2,
// DESIGN.md §5): it follows its logged progress until the reaction time t_r = PoR + HRT,
// then its deceleration ramps with a constant jerk from its current logged deceleration to
// a steady value, which it holds until it stops. A responder never eases off: when the
// logged deceleration at t_r is already harder than the drawn steady value, it holds the
// logged one (no ramp). Closed form, so both rollout kernels evaluate exactly the same
// arclength at any time.
//
// Two special cases share the same form:
//   no-reaction model (NRM): t_r = PoR, no braking at all → keeps its PoR speed;
//   logged outcome: t_r = +∞ → replays its logged progress.
#include <cstddef>
#include <limits>
#include <vector>

namespace fraccol::risk {

/// The responder's logged progress along its path: arclength s [m] and speed v [m/s] at its
/// logged sample times. Beyond the last sample it continues at its last speed.
class LoggedProgress {
 public:
  LoggedProgress(std::vector<double> t, std::vector<double> s, std::vector<double> v);

  double s_at(double t) const;
  /// s_at(t) for each of `times` (non-decreasing), bit for bit, in one forward walk.
  std::vector<double> s_at(const std::vector<double>& times) const;
  double v_at(double t) const;
  /// Deceleration magnitude max(0, −dv/dt) over the sample interval containing t.
  double decel_at(double t) const;
  /// Largest speed at or after t (the logged samples ahead, then the last speed held).
  double max_speed_from(double t) const;

  /// The three at once (one search), as a reaction at time t starts from them.
  struct Point {
    double s, v, decel;
  };
  Point at(double t) const { return {s_at(t), v_at(t), decel_at(t)}; }

 private:
  std::size_t interval(double t) const;
  double s_on(std::size_t i, double t) const;  ///< s_at(t) on interval i, inside the log
  std::vector<double> t_, s_, v_;
};

/// The reaction parameters of one rollout.
struct Response {
  double t_react = std::numeric_limits<double>::infinity();  ///< absolute time [s]
  double jerk = 1;   ///< [m/s³], > 0
  double decel = 0;  ///< drawn steady deceleration [m/s²], ≥ 0
  /// Reacting responders hold at least their logged deceleration at t_react; the
  /// no-reaction model does not brake at all (no_reaction()).
  bool hold_logged = true;
};

/// The no-reaction model: from the PoR on, the responder keeps its PoR speed.
inline Response no_reaction(double por) { return Response{por, 1.0, 0.0, false}; }

/// A response evaluated against a logged progress: the braking phase in closed form.
/// τ = t − t_react; ramp (τ ≤ ramp): a(τ) = a0 + jerk·τ; then a = decel until v = 0.
struct ResponderMotion {
  double t_react;  ///< reaction time [s]; +∞ for the logged outcome
  double s0;       ///< arclength at t_react [m]
  double v0;       ///< speed at t_react [m/s], ≥ 0
  double a0;       ///< deceleration at t_react [m/s²]: the logged one (0 for the NRM)
  double jerk;     ///< [m/s³]
  double decel;    ///< steady deceleration [m/s²]: max(drawn, a0) (0 for the NRM)
  double t_ramp;   ///< absolute end of the jerk ramp [s]
  double s1, v1;   ///< arclength and speed at t_ramp (or at the stop if it comes first)
  double t_stop;   ///< absolute stop time [s]; +∞ when decel = 0
  double s_stop;   ///< arclength once stopped [m]
};

ResponderMotion make_motion(const LoggedProgress& logged, const Response& response);
/// The same from the logged state at response.t_react (computed once for many responses).
ResponderMotion make_motion(const LoggedProgress::Point& at_react, const Response& response);

/// Speed and distance after τ seconds of the jerk ramp a(τ) = a0 + j·τ.
inline double ramp_v(const ResponderMotion& m, double tau) {
  return m.v0 - m.a0 * tau - 0.5 * m.jerk * tau * tau;
}
inline double ramp_s(const ResponderMotion& m, double tau) {
  return m.s0 + m.v0 * tau - 0.5 * m.a0 * tau * tau - m.jerk * tau * tau * tau / 6.0;
}

/// Arclength [m] at time t; `s_logged` = logged.s_at(t), passed in so that callers
/// evaluating many rollouts at one time compute it once. (Inline, with motion_v: the
/// kernels evaluate them for every candidate sample of every rollout.)
inline double motion_s(const ResponderMotion& m, double t, double s_logged) {
  if (t <= m.t_react) return s_logged;
  if (t >= m.t_stop) return m.s_stop;
  if (t <= m.t_ramp) return ramp_s(m, t - m.t_react);
  const double tau = t - m.t_ramp;
  return m.s1 + m.v1 * tau - 0.5 * m.decel * tau * tau;
}
/// Speed [m/s] at time t.
inline double motion_v(const ResponderMotion& m, double t, const LoggedProgress& logged) {
  if (t <= m.t_react) return logged.v_at(t);
  if (t >= m.t_stop) return 0;
  if (t <= m.t_ramp) return ramp_v(m, t - m.t_react);
  return m.v1 - m.decel * (t - m.t_ramp);
}

}  // namespace fraccol::risk
