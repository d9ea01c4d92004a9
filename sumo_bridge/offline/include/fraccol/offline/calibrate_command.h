#pragma once
// `fraccol calibrate --scenes S --meta M --out MODEL.yaml [--report FILE] [--family P=F ...]
// [--bins N] [--min-conflicts N] [--inattentive auto|none] [--keep jerk|decel ...]`: the
// responder model fitted to
// the reactions in labelled conflicts (README "Calibrating the responder model").
//
// Each scene is read and analysed as `fraccol score` does (its meta row's roles, PoR and
// type; the logged first contact and the no-reaction collision by the embedded default
// model's geometry), its responder's reaction measured (risk/reaction_measurement.h), and the
// measurements fitted per agent type and group (risk/calibration.h): `default` of a type
// pools its conflicts (for the HRT, those with fixed timing), a group gets its own key for
// each parameter with at least
// --min-conflicts uncensored measurements; rear-end conflicts whose looming reaches
// 0.2 s⁻¹ before the no-reaction collision give Markkula 2016's α = (t_B − t_0.2) /
// (t_C − t_0.2) instead of a fixed HRT for their group. A parameter in --keep (jerk, decel:
// the braking magnitude) is measured and fitted for the report but written as the embedded
// literature model has it, for the type's default and every group the literature model
// gives its own. Writes MODEL.yaml
// (calibrated_model.h) and the report (default: calibration.json beside it), each complete
// or absent.
#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>

namespace fraccol::sumo_bridge {

struct CalibrateArgs {
  std::filesystem::path scenes;
  std::filesystem::path meta;
  std::filesystem::path out;
  std::optional<std::filesystem::path> report;  ///< nullopt: out's directory/calibration.json
  /// Family per parameter (hrt, jerk, decel, alpha): auto (normal or lognormal, the lower
  /// AIC; alpha: normal; the PMF when neither has an interior maximum), normal, lognormal or
  /// pmf.
  std::map<std::string, std::string> families;
  std::size_t bins = 20;           ///< bins of every written distribution
  std::size_t min_conflicts = 30;  ///< uncensored measurements a fit needs
  std::string inattentive = "auto";  ///< auto (BIC decides) or none
  /// Parameters written from the embedded literature model instead of fitted: jerk, decel.
  std::set<std::string> keep;
};

/// Throws risk::InputError (exit 2) on bad input — including no agent type with enough
/// usable reactions to fit its hrt, jerk and decel — with nothing written. Returns a JSON
/// summary for stdout.
std::string run_calibrate(const CalibrateArgs& args);

}  // namespace fraccol::sumo_bridge
