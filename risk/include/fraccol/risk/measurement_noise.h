#pragma once
// Measurement noise in a logged trajectory, and the copy the conflict analysis reads when
// there is some. The analysis's cues are rates (lateral speed toward the other's path,
// longitudinal acceleration, yaw rate) taken over one sample interval: a position noise of
// σ makes the lateral speed noisy by √2·σ/Δt — 0.7 m/s at σ = 5 cm and 10 Hz, above the
// 0.3 m/s cue — so on a noisy log the point of reaction and the type follow the noise.
//
// Estimate: per column (x and y, heading unwrapped, speed), the third difference of
// consecutive, equally spaced samples is 4.47σ of white noise (√20) and jerk·Δt³ of the
// motion; 1.4826 × its median absolute value over √20 is σ̂, robust to the few samples where
// a manoeuvre begins. That alone cannot tell noise from a simulator's coarse steps: SUMO's
// dawdling drivers give σ̂ up to 0.27 m and 1.1 m/s on A10KW at 0.5 s. So a log counts as
// measured with noise only when its positions move sideways of its own heading on straight
// steps (`kinematic` above kNoisyPosition): SUMO moves a vehicle along it, a measurement's
// noise does not. In such a log a column is smoothed when its σ̂ is above its kNoisy* (the
// positions by `kinematic`); noise in heading or speed alone is not detected.
//
// Smoothing: a noisy column is replaced by a local quadratic regression (Savitzky–Golay with
// Gaussian weights, the symmetric kernel of trajectory reconstruction, e.g. Thiemann,
// Treiber & Kesting 2008, TRR 2088) whose width h is the smallest for which the noise left
// in the rate is within what the caller allows (the analysis: a sixth of each rate's cue),
// at most kMaxSmoothingWidth. A quadratic keeps constant
// acceleration and a steady turn unbiased; a manoeuvre's onset is spread over about h.
// Scoring reads the logs as given: only the analysis (type, roles, PoR) reads the copy.
#include <optional>

#include "fraccol/risk/trajectory.h"

namespace fraccol::risk {

inline constexpr double kNoisyPosition = 0.01;  ///< σ̂ above which x and y are smoothed [m]
inline constexpr double kNoisyHeading = 0.002;  ///< [rad]
inline constexpr double kNoisySpeed = 0.15;     ///< [m/s]
inline constexpr double kMaxSmoothingWidth = 1.0;  ///< Gaussian σ of the kernel, at most [s]

struct NoiseEstimate {
  double position = 0;   ///< the larger of x's and y's σ̂ [m]
  double heading = 0;    ///< [rad]
  double speed = 0;      ///< [m/s]
  double kinematic = 0;  ///< σ̂ of the positions sideways of the log's own heading [m]
};

/// σ̂ of each column; 0 where fewer than four equally spaced samples follow each other.
NoiseEstimate estimate_noise(const Trajectory& x);

/// The smoothing width for a column with noise `sigma` sampled every `step` seconds whose
/// rate noise must stay within `rate_noise` [column unit/s]: the smallest h on a ladder of
/// step/2 that meets it, kMaxSmoothingWidth if none does.
double smoothing_width(double sigma, double step, double rate_noise);

/// The median angle between each step's displacement (of steps at least 0.2 m and 10 σ̂
/// long, σ̂ the position's third-difference noise) and the direction the log's heading and
/// speed give it — along the heading, or against it where the speed is negative
/// (reversing) [rad, 0 … π], when that median is above `threshold`; nullopt when it is not,
/// or with fewer than ten such steps. Noise of a few centimetres moves it by a few degrees;
/// a heading in degrees or as a compass bearing, or an unsigned speed while reversing, by
/// tens. A log that agrees costs one pass without trigonometry but where its heading changes.
std::optional<double> heading_disagreement(const Trajectory& x, double threshold);

/// The noise each rate may keep after smoothing (the caller's cues over six).
struct RateNoise {
  double position;  ///< [m/s]
  double heading;   ///< [rad/s]
  double speed;     ///< [m/s²]
};

/// The trajectory with its noisy columns smoothed; nullopt when no column is noisy.
std::optional<Trajectory> denoised(const Trajectory& x, const RateNoise& rate_noise);

}  // namespace fraccol::risk
