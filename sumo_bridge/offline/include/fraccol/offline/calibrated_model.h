#pragma once
// The behaviour-model YAML that `fraccol calibrate` writes (the format of
// scenarios/models/default.yaml, read back by risk::load_behaviour_model): fitted
// distributions per agent type and group, each number followed by a comment saying where it
// comes from (this data set, n, fit statistics), the inattentive mixture when it was
// chosen, and the severity settings of the model the ground truth is scored with.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "fraccol/risk/agent.h"
#include "fraccol/risk/calibration.h"
#include "fraccol/risk/severity.h"

namespace fraccol::sumo_bridge {

struct ParameterFit {
  std::string parameter;  ///< hrt, jerk, decel or alpha
  risk::DistributionFit fit;
  std::string note;  ///< how the family was chosen (e.g. the other family's AIC)
};

/// A parameter written as the literature model has it (`calibrate --keep`), not fitted.
struct KeptParameter {
  std::string parameter;  ///< jerk or decel
  std::string yaml;       ///< its distribution as the literature model writes it (flow style)
  std::string source;     ///< where it was taken from, for the comment
};

struct GroupFits {
  std::string key;  ///< "default" or a group name (rear_end, cut_in, …)
  bool markkula = false;  ///< write `timing: markkula2016` (an alpha fit is among params)
  std::vector<ParameterFit> params;
  std::vector<KeptParameter> kept;  ///< written after params
};

struct TypeFits {
  risk::AgentType type = risk::AgentType::kPassenger;
  std::vector<GroupFits> groups;  ///< "default" first
};

struct CalibratedModel {
  std::vector<std::string> header;  ///< comment lines at the top (without "# ")
  std::size_t bins = 20;
  risk::SeverityConfig severity;
  std::optional<risk::MixtureFit> inattentive;  ///< written when chosen
  std::vector<TypeFits> types;
};

/// The YAML text of the model.
std::string calibrated_model_yaml(const CalibratedModel& model);

/// The one-line provenance of a fit: "[C] this data set: n 212 (31 censored), lnL …".
std::string fit_provenance(const risk::DistributionFit& fit);

}  // namespace fraccol::sumo_bridge
