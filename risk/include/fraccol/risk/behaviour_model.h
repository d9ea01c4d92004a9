#pragma once
// Responder behaviour models (paper §3.2): per agent type and conflict group, a joint
// discrete distribution over human reaction time (HRT, from the PoR), brake jerk and steady
// deceleration, optionally mixed with an inattentive component. Read from YAML (format in
// the README and scenarios/models/default.yaml).
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fraccol/risk/agent.h"
#include "fraccol/risk/conflict.h"
#include "fraccol/risk/distribution.h"
#include "fraccol/risk/severity.h"

namespace fraccol::risk {

/// One point of the joint parameter grid.
struct Reaction {
  /// Reaction timing: seconds after PoR (`timing: fixed`), or Markkula-2016's α for
  /// kinematics-dependent timing (brake onset t_B = t_0.2 + α·(t_C − t_0.2)).
  double timing = 0;
  double extra_delay = 0;  ///< inattentive component's extra delay [s], 0 when attentive
  double jerk = 0;         ///< brake jerk magnitude [m/s³], > 0
  double decel = 0;        ///< steady deceleration magnitude [m/s²], > 0
  double weight = 0;       ///< joint probability; a grid's weights sum to 1
};

struct ResponseModel {
  /// Fixed timing: HRT = Reaction::timing. Always present.
  std::vector<Reaction> grid;
  /// Markkula-2016 timing for rear-end conflicts, Reaction::timing = α; used when the
  /// conflict's looming reaches 0.2 s⁻¹ before the no-reaction collision, otherwise `grid`.
  std::optional<std::vector<Reaction>> kinematic_grid;
};

/// The file's `inattentive` mixture, kept so that its share can be varied
/// (model_variation.h): every grid above is already mixed with it.
struct InattentiveMixture {
  double weight = 0;  ///< the inattentive share w
  Pmf extra_delay;    ///< seconds added to the reaction timing; empty when not given
};

struct BehaviourModel {
  std::map<std::pair<AgentType, ConflictGroup>, ResponseModel> responders;
  SeverityConfig severity;
  InattentiveMixture inattentive;

  /// Model for a responder; throws InputError when the file defines nothing for its type.
  const ResponseModel& response(AgentType type, ConflictGroup group) const;
};

/// The inattentive mixture (1 − w)·attentive + w·(attentive delayed by each extra-delay bin),
/// paper §3.2's residual inattentive population: the attentive block first, then one block
/// per bin, weights multiplied. `all_blocks` keeps a component of weight zero (w = 0 or 1)
/// as points of weight 0, so that every share gives the same layout.
std::vector<Reaction> inattentive_mixture(const std::vector<Reaction>& attentive, double w,
                                          const Pmf& extra_delay, bool all_blocks);

/// Parses a model file; InputError names the file, line and key on any problem (unknown
/// key, bad PMF, negative HRT, …).
BehaviourModel load_behaviour_model(const std::filesystem::path& file);
/// Same from YAML text; `name` stands for the file in error messages.
BehaviourModel parse_behaviour_model(const std::string& yaml, const std::string& name);

/// The shipped default model (scenarios/models/default.yaml, embedded at build time).
const std::string& default_model_yaml();

}  // namespace fraccol::risk
