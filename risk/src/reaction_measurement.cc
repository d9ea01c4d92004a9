#include "fraccol/risk/reaction_measurement.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "fraccol/risk/minimise.h"

namespace fraccol::risk {

std::string_view to_string(Unusable why) {
  switch (why) {
    case Unusable::kNone: return "usable";
    case Unusable::kNotReacted: return "not_reacted";
    case Unusable::kBrakingAtPor: return "braking_at_por";
    case Unusable::kRampNotCompleted: return "ramp_not_completed";
    case Unusable::kPoorFit: return "poor_fit";
  }
  return "usable";
}

namespace {

struct Point {
  double t, v;
};

// The profile's speed drop below v_PoR per unit of D at time t: 0 before t_r, τ²/(2T) on the
// ramp, T/2 + (τ − T) on the plateau.
double drop_per_decel(double t, double t_r, double ramp) {
  const double tau = t - t_r;
  if (tau <= 0) return 0;
  if (tau <= ramp) return tau * tau / (2 * ramp);
  return 0.5 * ramp + (tau - ramp);
}

struct Fit {
  double t_r = 0, ramp = 0, decel = 0, sse = std::numeric_limits<double>::infinity();
};

// D in closed form (least squares, D ≥ 0) for one (t_r, T), and the sum of squared residuals.
Fit fit_at(const std::vector<Point>& points, double v_por, double t_r, double ramp) {
  Fit f{t_r, ramp, 0, 0};
  if (!(ramp > 0)) {
    f.sse = std::numeric_limits<double>::infinity();
    return f;
  }
  double gy = 0, gg = 0;
  for (const Point& p : points) {
    const double g = drop_per_decel(p.t, t_r, ramp);
    gy += g * (v_por - p.v);
    gg += g * g;
  }
  f.decel = gg > 0 ? std::max(0.0, gy / gg) : 0.0;
  for (const Point& p : points) {
    const double r = (v_por - p.v) - f.decel * drop_per_decel(p.t, t_r, ramp);
    f.sse += r * r;
  }
  return f;
}

}  // namespace

ReactionMeasurement measure_reaction(const Trajectory& responder, double por,
                                     std::optional<double> contact) {
  ReactionMeasurement m;
  m.v_por = responder.state_at(por).speed;
  const double end = std::min({contact.value_or(std::numeric_limits<double>::infinity()), responder.t_end(), por + kWindow});
  // The window's speed samples: the PoR itself, then every logged sample after it up to the
  // end, stopping before the first one below the stop speed.
  std::vector<Point> points{{por, m.v_por}};
  for (const AgentState& s : responder.samples) {
    if (s.t <= por || s.t > end) continue;
    if (s.speed < kStopSpeed) break;
    points.push_back({s.t, s.speed});
  }
  m.window_end = std::min(end, points.back().t);
  m.samples = static_cast<int>(points.size());

  // Braking at the PoR: the logged interval that ends at (or holds) the PoR.
  for (std::size_t i = 1; i < responder.samples.size(); ++i) {
    const AgentState& a = responder.samples[i - 1];
    const AgentState& b = responder.samples[i];
    if (a.t < por && b.t >= por) {
      if ((a.speed - m.v_por) / (por - a.t) >= kOnsetThreshold) {
        m.onset = Unusable::kBrakingAtPor;
        return m;
      }
      break;
    }
  }
  std::size_t onset = 0;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    if ((points[k].v - points[k + 1].v) / (points[k + 1].t - points[k].t) >= kOnsetThreshold) {
      onset = k + 1;
      break;
    }
  }
  if (onset == 0) {
    m.onset = Unusable::kNotReacted;
    return m;
  }
  // The fit covers the build-up and the steady phase after it, not the approach to a stop.
  const double fit_end = points[onset].t + kFitWindow;
  std::erase_if(points, [&](const Point& p) { return p.t > fit_end; });
  // t_r lies in the detected interval or up to kOnsetLead before it (a slow build-up stays
  // below the threshold's mean for a while: at 1 m/s³, 1 s).
  const double hi = points[onset].t, lo = std::max(por, points[onset - 1].t - kOnsetLead);
  Fit best;
  for (int i = 0; i <= 80; ++i) {
    const double t_r = lo + (hi - lo) * i / 80.0;
    for (int k = 0; k <= 200; ++k) {
      const Fit f = fit_at(points, m.v_por, t_r, kMinRamp + (kMaxRamp - kMinRamp) * k / 200.0);
      if (f.sse < best.sse) best = f;
    }
  }
  const Minimum refined = nelder_mead(
      [&](const std::vector<double>& x) {
        if (x[0] < lo || x[0] > hi || x[1] < kMinRamp || x[1] > kMaxRamp) {
          return std::numeric_limits<double>::infinity();
        }
        return fit_at(points, m.v_por, x[0], x[1]).sse;
      },
      {best.t_r, best.ramp}, {(hi - lo) / 80.0, kMaxRamp / 200.0}, 1e-12);
  if (refined.value < best.sse) best = fit_at(points, m.v_por, refined.x[0], refined.x[1]);

  m.fitted_decel = best.decel;
  m.fitted_jerk = best.decel / best.ramp;
  m.rms = std::sqrt(best.sse / static_cast<double>(points.size()));
  if (m.rms > kMaxRms) {
    // Not the profile: its onset is no more trustworthy than its jerk and deceleration.
    m.onset = m.profile = Unusable::kPoorFit;
    return m;
  }
  m.hrt = best.t_r - por;
  const auto after_ramp = std::count_if(points.begin(), points.end(), [&](const Point& p) {
    return p.t > best.t_r + best.ramp;
  });
  if (after_ramp < kMinPlateauSamples) {
    m.profile = Unusable::kRampNotCompleted;
  } else {
    m.jerk = m.fitted_jerk;
    m.decel = m.fitted_decel;
  }
  return m;
}

}  // namespace fraccol::risk
