#pragma once
// One model quantity changed at a time (issue 15, `fraccol sensitivity`): the parameters a
// sensitivity sweep can vary, the `--vary PARAM[@TYPE[/GROUP]]=LO:HI:N` text that names one,
// the model's own value of each, and a behaviour model with one of them set to another
// value. Which stage of the scoring a change needs (a reweighting of stored rollout outcomes,
// the severity stage, or the kernel) is part of each parameter's description.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fraccol/risk/agent.h"
#include "fraccol/risk/behaviour_model.h"
#include "fraccol/risk/conflict.h"

namespace fraccol::risk {

enum class ModelParameter {
  kHrtScale,          ///< every fixed-timing HRT × s
  kHrtShift,          ///< every fixed-timing HRT + s [s]
  kDecelScale,        ///< every steady deceleration × s
  kJerkScale,         ///< every brake jerk × s
  kInattentiveShare,  ///< the inattentive mixture's weight w
  kMarkkulaAlpha,     ///< every Markkula-2016 α × s
  kRestitution,       ///< the impact's restitution e
  kMu,                ///< the impact's friction limit μ
  kL0Threshold,       ///< vehicle_l0_mph
  kL1Threshold,       ///< vehicle_l1_mph
  kVruL0Threshold,    ///< vru_l0_mph
  kVruL1Threshold,    ///< vru_l1_mph
  kHrtTilt,           ///< the fixed-timing HRT PMF tilted by exp(θ·hrt) [1/s]
};

/// What a changed value costs: the stored outcomes of the model's rollouts reweighted or
/// re-levelled (no rollout run), the crash severity of every colliding rollout computed
/// again, or every rollout run again (the grid's points move).
enum class Rescoring { kReweight, kSeverity, kKernel };
std::string_view to_string(Rescoring rescoring);  ///< "reweight", "severity", "kernel"

struct ParameterInfo {
  ModelParameter parameter;
  std::string_view name;     ///< as `--vary` spells it
  std::string_view meaning;  ///< one line for --help and the README
  Rescoring rescoring;
};

/// Every parameter, in the order --help lists them.
std::span<const ParameterInfo> model_parameters();
const ParameterInfo& parameter_info(ModelParameter parameter);

/// Which conflicts a variation applies to: those whose responder has this agent type and
/// whose type is in this conflict group (nullopt: any). The model's other conflicts keep
/// the model's values.
struct ParameterScope {
  std::optional<AgentType> responder;
  std::optional<ConflictGroup> group;

  bool covers(AgentType responder_type, ConflictGroup conflict_group) const;
  /// "all", "passenger", "passenger/rear_end" or "*/rear_end".
  std::string text() const;
};

struct Variation {
  ModelParameter parameter = ModelParameter::kHrtScale;
  ParameterScope scope;
  double lo = 0, hi = 0;
  int count = 0;     ///< N ≥ 2 values from lo to hi, equally spaced
  std::string text;  ///< as given

  /// lo + (hi − lo)·i/(N − 1) for i = 0 … N − 1, the last one hi exactly.
  std::vector<double> values() const;
};

/// `PARAM[@TYPE[/GROUP]]` into `parameter` and `scope`; what is wrong with it otherwise
/// ("" when nothing is): an unknown parameter, type or group, with the nearest name.
std::string parse_target(std::string_view target, ModelParameter& parameter, ParameterScope& scope);

/// Parses `PARAM[@TYPE[/GROUP]]=LO:HI:N` (TYPE and GROUP as the model file spells them,
/// `*` for any). InputError with field `field` quoting the text on an unknown parameter,
/// type or group (with the nearest name), a malformed text, LO ≥ HI, N < 2 or N > 1000, or
/// a value outside what the parameter can take whatever the model (a scale ≤ 0, a share or
/// restitution outside [0, 1], a μ or threshold ≤ 0 or negative).
Variation parse_variation(std::string_view text, const std::string& field = "--vary");

/// The model's value of the parameter for the conflicts in `scope`: 1 for a scale, 0 for
/// the shift, else the model's number. InputError (field `field`) when the model has none:
/// μ null (common tangential velocity).
double model_value(const BehaviourModel& model, const Variation& variation,
                   const std::string& field = "--vary");

/// Why `value` cannot be given to this model for the conflicts in `scope` ("" when it can):
/// a shift making an HRT negative, an inattentive share without an extra_delay distribution,
/// a vehicle (VRU) L0 threshold not above (below) the L1 one, and the ranges of
/// parse_variation. The admissible values of every parameter form an interval.
std::string inadmissible(const BehaviourModel& model, ModelParameter parameter,
                         const ParameterScope& scope, double value);

/// Checks the variation's LO and HI (hence every value) against the model; InputError with
/// field `field` quoting the variation's text otherwise.
void check_variation(const BehaviourModel& model, const Variation& variation,
                     const std::string& field = "--vary");

/// The model with the parameter set to `value`: a grid parameter (HRT, jerk, deceleration,
/// α, inattentive share) for the responders in `scope`, a severity setting for the whole
/// model (its scope is the caller's to apply, per conflict). The inattentive share rebuilds
/// each grid as the mixture of its attentive part with the extra delays, as the model file's
/// reader does (and sets the model's share when the scope is all).
BehaviourModel varied_model(const BehaviourModel& model, ModelParameter parameter, double value,
                            const ParameterScope& scope = {});

/// When the model's inattentive share is 0 or 1 its grids lack one component of the
/// mixture: the model whose grids hold only that component (the delayed blocks at share 0,
/// the attentive block at share 1), so that scoring it adds the points every other share
/// weighs; nullopt when the share is strictly between 0 and 1 (every point is there).
std::optional<BehaviourModel> inattentive_carrier(const BehaviourModel& model);

/// The weights under the inattentive share `w` of the mixture's every point made from `grid`
/// (a grid of `model`, fixed or kinematic) — the attentive block, then one block per
/// extra-delay bin —, zero where a component has no weight: the same numbers, in the same
/// order, as varied_model(model, share, w) gives to the points it has.
std::vector<double> mixture_weights(const BehaviourModel& model, const std::vector<Reaction>& grid,
                                    double w);

/// A grid's weights with its HRT PMF tilted (`hrt_tilt` θ [1/s]): each point's weight
/// × exp(θ·timing), divided by their sum over the grid (in grid order), so that the grid
/// still sums to one and, the grid being a product of its marginals, only the HRT marginal
/// changes (the inattentive blocks keep their shares). varied_model gives a fixed-timing
/// grid exactly these weights; `grid` is the reactions in grid order (a score's rollouts'
/// reactions will do).
std::vector<double> tilted_weights(std::span<const Reaction* const> grid, double theta);

}  // namespace fraccol::risk
