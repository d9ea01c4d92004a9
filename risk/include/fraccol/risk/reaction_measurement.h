#pragma once
// The responder's reaction after the PoR, measured from its logged speed (`fraccol
// calibrate`, README "Calibrating the responder model"): brake onset (HRT), jerk of the
// build-up and steady deceleration — the three parameters of the closed-form profile the
// scorer assumes of a reacting human (responder_motion.h: speed held to the onset t_r,
// deceleration ramping with constant jerk j to the steady value D, held until the stop).
//
// Method, in order:
//   window   from the PoR to the first of: the logged first contact, the first sample below
//            kStopSpeed, the end of the log, PoR + kWindow;
//   onset    the first sample interval in the window whose mean deceleration
//            −Δv/Δt reaches kOnsetThreshold; none → not reacted (censored at the window's
//            end); already reached in the interval holding the PoR → braking at the PoR;
//   fit      least squares of the profile v(t) = v_PoR − D·g(t; t_r, T), T = D/j the ramp
//            duration, to the speed samples of the fitting window — the window's samples up
//            to kFitWindow after the detected onset interval (the build-up and the steady
//            phase, not the approach to a stop): D in closed form for each (t_r, T), (t_r, T)
//            on a grid (t_r from kOnsetLead before the detected interval to its end, T from
//            kMinRamp to kMaxRamp) refined by Nelder–Mead; HRT = t_r − PoR;
//   usable   nothing when the fit's root-mean-square residual exceeds kMaxRms (the braking
//            is not the profile: poor fit); else the HRT, and jerk and deceleration when
//            the fitted ramp ends inside the window with at least kMinPlateauSamples
//            samples after it.
#include <optional>
#include <string_view>

#include "fraccol/risk/trajectory.h"

namespace fraccol::risk {

inline constexpr double kOnsetThreshold = 0.5;  ///< brake onset: mean decel ≥ this [m/s²]
inline constexpr double kStopSpeed = 0.1;       ///< the window ends below this speed [m/s]
inline constexpr double kWindow = 10.0;          ///< the window ends by PoR + this [s]
inline constexpr double kFitWindow = 3.0;  ///< fitted after the onset interval [s]
inline constexpr double kMinRamp = 0.05;   ///< shortest jerk ramp fitted [s] (½ sample step)
inline constexpr double kMaxRamp = 3.0;    ///< longest jerk ramp fitted [s]
inline constexpr double kOnsetLead = 1.0;  ///< t_r searched up to this before the onset interval [s]
inline constexpr int kMinPlateauSamples = 2;     ///< samples after the ramp for D and j
inline constexpr double kMaxRms = 0.25;          ///< profile fit accepted up to this [m/s]

/// Why a conflict gives no HRT, or no jerk and deceleration.
enum class Unusable {
  kNone,              ///< usable
  kNotReacted,        ///< no onset in the window: the HRT is right-censored at its end
  kBrakingAtPor,      ///< already braking at the PoR: no onset to measure
  kRampNotCompleted,  ///< contact, stop or log end before the ramp ended (jerk, decel only)
  kPoorFit,           ///< the profile does not describe the braking: nothing measured
};
std::string_view to_string(Unusable why);

struct ReactionMeasurement {
  double window_end = 0;      ///< absolute time [s]
  double v_por = 0;           ///< speed at the PoR [m/s]
  Unusable onset = Unusable::kNone;  ///< kNone, kNotReacted, kBrakingAtPor or kPoorFit
  std::optional<double> hrt;  ///< t_r − PoR [s]
  /// The ramp and plateau: kNone, kRampNotCompleted or kPoorFit (meaningful with an onset).
  Unusable profile = Unusable::kNone;
  std::optional<double> jerk;   ///< [m/s³], when profile = kNone
  std::optional<double> decel;  ///< [m/s²], when profile = kNone
  double fitted_jerk = 0, fitted_decel = 0;  ///< the fit, usable or not (for the report)
  double rms = 0;     ///< root-mean-square speed residual of the fit [m/s]
  int samples = 0;    ///< speed samples in the window
};

/// Measures the responder's reaction after `por`; `contact` is the logged first contact
/// (absolute time), when there is one.
ReactionMeasurement measure_reaction(const Trajectory& responder, double por,
                                     std::optional<double> contact);

}  // namespace fraccol::risk
