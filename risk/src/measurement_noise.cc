#include "fraccol/risk/measurement_noise.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

#include "fraccol/risk/geometry.h"

namespace fraccol::risk {
namespace {

constexpr double kEqualSteps = 1e-6;  // relative: steps this close count as equal
constexpr double kKernelReach = 3.0;  // the Gaussian kernel is cut at ±3h
constexpr double kStraightStep = 0.005;  // [rad] a step turning by less is straight
constexpr std::size_t kMinSteps = 10;     // straight steps needed to judge a log
constexpr double kMovingStep = 0.2;       // [m] a step this long has a direction to compare

double median(std::vector<double> values) {
  if (values.empty()) return 0;
  auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// σ̂ of one column from the third differences of runs of equally spaced samples.
double column_noise(const std::vector<AgentState>& s, const std::function<double(std::size_t)>& v) {
  std::vector<double> d3;
  for (std::size_t i = 0; i + 3 < s.size(); ++i) {
    const double step = s[i + 1].t - s[i].t;
    bool equal = true;
    for (std::size_t j = i + 1; j < i + 3; ++j) {
      equal &= std::abs((s[j + 1].t - s[j].t) - step) <= kEqualSteps * step;
    }
    if (equal) d3.push_back(std::abs(v(i + 3) - 3 * v(i + 2) + 3 * v(i + 1) - v(i)));
  }
  return 1.4826 * median(std::move(d3)) / std::sqrt(20.0);
}

std::vector<double> unwrapped_headings(const std::vector<AgentState>& s) {
  std::vector<double> h{s.front().heading};
  for (std::size_t i = 1; i < s.size(); ++i) {
    h.push_back(h.back() + wrap_angle(s[i].heading - s[i - 1].heading));
  }
  return h;
}

// Each step i → i + 1 to `visit(d, u, turn, i)` until it returns false: its displacement d,
// the unit vector u of its mean heading and the wrapped heading change `turn` (one sine and
// cosine while the mean heading repeats, as it does on a straight road).
template <class Visit>
void for_each_step(const std::vector<AgentState>& s, Visit visit) {
  double h = std::numeric_limits<double>::quiet_NaN();
  Vec2 u = Vec2::Zero();
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    const double turn = wrap_angle(s[i + 1].heading - s[i].heading);
    if (const double mean = s[i].heading + turn / 2; mean != h) {
      h = mean;
      u = direction(h);
    }
    if (!visit(Vec2(s[i + 1].x - s[i].x, s[i + 1].y - s[i].y), u, turn, i)) return;
  }
}

// Whether more than half of the votes can still be ayes, `ayes` of `votes` cast and at most
// `left` to come: the count of a log's steps that says yes or no is decided once it is not.
bool majority_open(std::size_t ayes, std::size_t votes, std::size_t left) {
  return ayes + left > (votes + left) / 2;  // the most ayes there can be, against their half
}

// Each straight step's displacement sideways of its mean heading, to `visit(sideways, left)`
// (left: the steps of the log after it) until it returns false: the steps that
// turn by at most kStraightStep. A simulator moves a vehicle along its heading — on a
// straight step by exactly nothing sideways, whatever its speed or its lane's length
// scaling — but for the jump of a lane change, rare enough for the median; a bend is left
// out, where the box's reference point moves across the chord. Noise in the positions
// leaves √2·σ sideways. Returns the number of steps visited.
template <class Visit>
std::size_t sideways_steps(const std::vector<AgentState>& s, Visit visit) {
  std::size_t steps = 0;
  for_each_step(s, [&](const Vec2& d, const Vec2& u, double turn, std::size_t i) {
    if (std::abs(turn) > kStraightStep) return true;
    ++steps;
    return visit(std::abs(u.x() * d.y() - u.y() * d.x()), s.size() - 2 - i);
  });
  return steps;
}

// σ̂ of the positions sideways of the log's own heading; nullopt with fewer than kMinSteps
// straight steps.
std::optional<double> kinematic_noise(const std::vector<AgentState>& s) {
  std::vector<double> sideways;
  const auto keep = [&](double d, std::size_t) {
    sideways.push_back(d);
    return true;
  };
  if (sideways_steps(s, keep) < kMinSteps) return std::nullopt;
  return 1.4826 * median(std::move(sideways)) / std::sqrt(2.0);
}

// Whether kinematic_noise(s) > kNoisyPosition, without sorting: more than half of the
// straight steps move sideways by more than the median that σ̂ = kNoisyPosition means.
bool moves_sideways(const std::vector<AgentState>& s) {
  constexpr double kMedian = kNoisyPosition * 1.4142135623730951 / 1.4826;
  std::size_t above = 0, steps = 0;
  // (Stopped once decided: then above <= steps / 2, and the answer is no either way.)
  sideways_steps(s, [&](double d, std::size_t left) {
    above += d > kMedian;
    return majority_open(above, ++steps, left);
  });
  return steps >= kMinSteps && above > steps / 2;
}

double median_step(const std::vector<AgentState>& s) {
  std::vector<double> steps;
  for (std::size_t i = 1; i < s.size(); ++i) steps.push_back(s[i].t - s[i - 1].t);
  return median(std::move(steps));
}

// Local quadratic regression of `values` at every sample time, Gaussian weights of width h.
std::vector<double> smoothed(const std::vector<AgentState>& s, const std::vector<double>& values,
                             double h) {
  std::vector<double> out(values.size());
  std::size_t lo = 0, hi = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const double t0 = s[k].t;
    while (s[lo].t < t0 - kKernelReach * h) ++lo;
    while (hi + 1 < s.size() && s[hi + 1].t <= t0 + kKernelReach * h) ++hi;
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (std::size_t i = lo; i <= hi; ++i) {
      const double dt = s[i].t - t0;
      const double w = std::exp(-0.5 * dt * dt / (h * h));
      const Eigen::Vector3d basis(1, dt, dt * dt);
      normal += w * basis * basis.transpose();
      rhs += w * values[i] * basis;
    }
    // Fewer than three samples in reach (or all at one time) cannot fit a quadratic.
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(normal);
    out[k] = lu.rank() == 3 ? lu.solve(rhs)(0) : values[k];
  }
  return out;
}

}  // namespace

NoiseEstimate estimate_noise(const Trajectory& x) {
  const std::vector<AgentState>& s = x.samples;
  if (s.size() < 4) return {};
  const std::vector<double> heading = unwrapped_headings(s);
  return NoiseEstimate{
      std::max(column_noise(s, [&](std::size_t i) { return s[i].x; }),
               column_noise(s, [&](std::size_t i) { return s[i].y; })),
      column_noise(s, [&](std::size_t i) { return heading[i]; }),
      column_noise(s, [&](std::size_t i) { return s[i].speed; }),
      kinematic_noise(s).value_or(0)};
}

double smoothing_width(double sigma, double step, double rate_noise) {
  // The analysis reads a rate as the difference of two consecutive smoothed values over the
  // step. On equally spaced samples the smoothed value is Σ ℓⱼ yⱼ (the local quadratic's
  // equivalent kernel); the next one is ℓ shifted by a sample, so the rate's noise is
  // σ·‖ℓ(j − 1) − ℓ(j)‖ / step.
  for (double h = step / 2; h < kMaxSmoothingWidth; h += step / 2) {
    const int reach = static_cast<int>(std::floor(kKernelReach * h / step));
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    for (int j = -reach; j <= reach; ++j) {
      const double t = j * step;
      const Eigen::Vector3d basis(1, t, t * t);
      normal += std::exp(-0.5 * t * t / (h * h)) * basis * basis.transpose();
    }
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(normal);
    if (lu.rank() < 3) continue;
    const Eigen::Vector3d row = lu.inverse().row(0).transpose();
    const auto kernel = [&](int j) {
      if (j < -reach || j > reach) return 0.0;
      const double t = j * step;
      return std::exp(-0.5 * t * t / (h * h)) * row.dot(Eigen::Vector3d(1, t, t * t));
    };
    double sum = 0;
    for (int j = -reach; j <= reach + 1; ++j) {
      const double d = kernel(j - 1) - kernel(j);
      sum += d * d;
    }
    if (sigma * std::sqrt(sum) / step <= rate_noise) return h;
  }
  return kMaxSmoothingWidth;
}

std::optional<double> heading_disagreement(const Trajectory& x, double threshold) {
  const std::vector<AgentState>& s = x.samples;
  // Each step at least `moving` long, with the direction the log says it travels: along
  // its mean heading, backwards when reversing.
  const auto steps = [&](double moving, auto visit) {
    std::size_t n = 0;
    for_each_step(s, [&](const Vec2& d, const Vec2& u, double, std::size_t i) {
      if (d.squaredNorm() < moving * moving) return true;
      ++n;
      return visit(d, s[i].speed + s[i + 1].speed < 0 ? Vec2(-u) : u, s.size() - 2 - i);
    });
    return n;
  };
  // More than half of the steps beyond `threshold`: the dot product decides, no arctangent.
  const double cos_threshold = std::cos(threshold);
  const auto disagrees = [&](double moving) {
    std::size_t beyond = 0;
    std::size_t seen = 0;
    // (Stopped once decided: then beyond <= n / 2, and the answer is no either way.)
    const std::size_t n = steps(moving, [&](const Vec2& d, const Vec2& u, std::size_t left) {
      const double along = d.dot(u);  // beyond: along < cos·|d|, without the square root
      beyond += along < 0 || along * along < cos_threshold * cos_threshold * d.squaredNorm();
      return majority_open(beyond, ++seen, left);
    });
    return n >= kMinSteps && beyond > n / 2;
  };
  if (s.size() < 4 || !disagrees(kMovingStep)) return std::nullopt;
  // A step compared must be long against the noise of its ends (σ̂ from third differences,
  // which a wrong heading does not touch): at 10σ̂ the noise turns it by ≈ 8° at most.
  const double moving = std::max(kMovingStep, 10 * estimate_noise(x).position);
  if (!disagrees(moving)) return std::nullopt;
  std::vector<double> angles;
  steps(moving, [&](const Vec2& d, const Vec2& u, std::size_t) {
    angles.push_back(std::atan2(std::abs(u.x() * d.y() - u.y() * d.x()), d.dot(u)));
    return true;
  });
  return median(std::move(angles));
}

std::optional<Trajectory> denoised(const Trajectory& x, const RateNoise& rate_noise) {
  // A log its own kinematics explain is a simulator's, whatever its step: not measured.
  // (Decided first and alone: every clean log of a scene file pays only for this.)
  if (!moves_sideways(x.samples)) return std::nullopt;
  const NoiseEstimate noise = estimate_noise(x);
  Trajectory out = x;
  std::vector<AgentState>& s = out.samples;
  const double step = median_step(s);
  const auto column = [&](auto get) {
    std::vector<double> v;
    for (const AgentState& a : s) v.push_back(get(a));
    return v;
  };
  {
    const double h = smoothing_width(noise.kinematic, step, rate_noise.position);
    const std::vector<double> xs = smoothed(s, column([](const AgentState& a) { return a.x; }), h);
    const std::vector<double> ys = smoothed(s, column([](const AgentState& a) { return a.y; }), h);
    for (std::size_t i = 0; i < s.size(); ++i) {
      s[i].x = xs[i];
      s[i].y = ys[i];
    }
  }
  if (noise.heading > kNoisyHeading) {
    const double h = smoothing_width(noise.heading, step, rate_noise.heading);
    const std::vector<double> hs = smoothed(s, unwrapped_headings(s), h);
    for (std::size_t i = 0; i < s.size(); ++i) s[i].heading = wrap_angle(hs[i]);
  }
  if (noise.speed > kNoisySpeed) {
    const double h = smoothing_width(noise.speed, step, rate_noise.speed);
    const std::vector<double> vs =
        smoothed(s, column([](const AgentState& a) { return a.speed; }), h);
    for (std::size_t i = 0; i < s.size(); ++i) s[i].speed = vs[i];
  }
  return out;
}

}  // namespace fraccol::risk
