#include "fraccol/offline/calibrate_command.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "fraccol/risk/behaviour_model.h"
#include "fraccol/risk/calibration.h"
#include "fraccol/risk/error.h"
#include "fraccol/risk/message_text.h"
#include "fraccol/risk/reaction_measurement.h"
#include "fraccol/risk/rollout.h"
#include "fraccol/risk/scorer.h"
#include "fraccol/common/atomic_file.h"
#include "fraccol/corpus/results_csv.h"
#include "fraccol/offline/calibrated_model.h"
#include "fraccol/offline/score_command.h"

namespace fraccol::sumo_bridge {
namespace {

using risk::InputError;
using risk::Observation;
using json = nlohmann::ordered_json;

constexpr double kQuantile9999 = 3.719;  // Φ⁻¹(0.9999), as distribution.h's unclipped range
constexpr std::array<std::string_view, 4> kParameters = {"hrt", "jerk", "decel", "alpha"};
constexpr std::array<std::string_view, 4> kFamilies = {"auto", "normal", "lognormal", "pmf"};
constexpr std::array<std::string_view, 2> kKeepable = {"jerk", "decel"};

// One conflict's measurement, with Markkula's timing points where the looming onset exists.
struct Record {
  std::string scene_id;
  risk::AgentType type;
  risk::ConflictGroup group;
  risk::ConflictType conflict_type;
  double por = 0;
  std::optional<double> contact;
  risk::ReactionMeasurement m;
  std::optional<double> t02, tc;  ///< absolute [s]
};

std::optional<Observation> hrt_observation(const Record& r) {
  if (r.m.hrt) return Observation{*r.m.hrt, false};
  if (r.m.onset == risk::Unusable::kNotReacted) return Observation{r.m.window_end - r.por, true};
  return std::nullopt;
}

std::optional<Observation> alpha_observation(const Record& r) {
  if (!r.t02) return std::nullopt;
  const std::optional<Observation> h = hrt_observation(r);
  if (!h) return std::nullopt;
  return Observation{(r.por + h->value - *r.t02) / (*r.tc - *r.t02), h->censored};
}

// Observations by (agent type, key, parameter); key "default" pools the type's conflicts
// (its HRT: those with fixed timing).
using Key = std::tuple<risk::AgentType, std::string, std::string>;

std::map<Key, std::vector<Observation>> collect(const std::vector<Record>& records) {
  std::map<Key, std::vector<Observation>> obs;
  for (const Record& r : records) {
    const std::string group(risk::to_string(r.group));
    const auto add = [&](const std::string& key, const char* p, Observation o) {
      obs[{r.type, key, p}].push_back(o);
    };
    // A conflict with Markkula timing gives α, not a fixed-timing HRT.
    if (const std::optional<Observation> a = alpha_observation(r)) {
      add(group, "alpha", *a);
    } else if (const std::optional<Observation> h = hrt_observation(r)) {
      add("default", "hrt", *h);
      add(group, "hrt", *h);
    }
    if (r.m.jerk) {
      for (const std::string& key : {std::string("default"), group}) {
        add(key, "jerk", {*r.m.jerk, false});
        add(key, "decel", {*r.m.decel, false});
      }
    }
  }
  return obs;
}

std::size_t uncensored(const std::vector<Observation>& obs) {
  return static_cast<std::size_t>(
      std::count_if(obs.begin(), obs.end(), [](const Observation& o) { return !o.censored; }));
}

json fit_json(const risk::DistributionFit& f) {
  json j = {{"family", risk::to_string(f.family)}, {"n", f.n}, {"censored", f.censored},
            {"censored_left_out", f.left_out}};
  if (f.family == risk::FitFamily::kPmf) {
    j["values"] = f.pmf.values;
    j["probs"] = f.pmf.probs;
  } else {
    j["mu"] = f.mu;
    j["sigma"] = f.sigma;
    j["clip"] = f.clip ? json::array({f.clip->first, f.clip->second}) : json(nullptr);
  }
  j["loglik"] = f.loglik;
  j["parameters"] = f.parameters;
  j["aic"] = f.aic;
  j["bic"] = f.bic;
  j["ks"] = f.ks ? json(*f.ks) : json(nullptr);
  return j;
}

// The fit of one parameter by the family asked for; `tried` gets every candidate.
std::optional<ParameterFit> fit_parameter(const std::vector<Observation>& obs,
                                          const std::string& parameter, const std::string& family,
                                          std::size_t bins, json& tried) {
  std::vector<risk::DistributionFit> candidates;
  // α's clip is open above: a rear-end responder that has not braked by the collision
  // (censored at α = 1, beyond every observed onset) is the upper tail α describes; the
  // written clip ends at the 99.99 % quantile. An HRT censored beyond every observed onset
  // (no braking in the whole window) may have had no reason to brake: left out.
  std::optional<std::pair<double, double>> clip = risk::observed_range(obs);
  const bool open_above = parameter == "alpha" && clip;
  if (open_above) clip->second = std::numeric_limits<double>::infinity();
  const auto family_fit = [&](risk::FitFamily f) {
    std::optional<risk::DistributionFit> fit = risk::fit_family(obs, f, clip);
    if (!fit) return;
    if (open_above) {
      const double q = fit->mu + kQuantile9999 * fit->sigma;
      fit->clip->second =
          std::max(risk::observed_range(obs)->second, f == risk::FitFamily::kLognormal ? std::exp(q) : q);
    }
    candidates.push_back(*fit);
  };
  if (family == "pmf") {
    if (auto fit = risk::fit_pmf(obs, bins)) candidates.push_back(*fit);
  } else if (family == "normal" || (family == "auto" && parameter == "alpha")) {
    family_fit(risk::FitFamily::kNormal);
  } else if (family == "lognormal") {
    family_fit(risk::FitFamily::kLognormal);
  } else {
    family_fit(risk::FitFamily::kNormal);
    family_fit(risk::FitFamily::kLognormal);
  }
  // auto: when neither family has an interior maximum, the explicit PMF.
  if (candidates.empty() && family == "auto") {
    if (auto fit = risk::fit_pmf(obs, bins)) candidates.push_back(*fit);
  }
  for (const risk::DistributionFit& c : candidates) tried.push_back(fit_json(c));
  if (candidates.empty()) return std::nullopt;
  const auto best = std::min_element(candidates.begin(), candidates.end(),
                                     [](const auto& a, const auto& b) { return a.aic < b.aic; });
  ParameterFit p{parameter, *best, ""};
  for (const risk::DistributionFit& c : candidates) {
    if (&c != &*best) p.note = fmt::format("{} AIC {:.2f}", risk::to_string(c.family), c.aic);
  }
  if (!p.note.empty()) p.note = "lower AIC than " + p.note;
  if (family == "auto" && best->family == risk::FitFamily::kPmf) {
    p.note = "neither normal nor lognormal has an interior maximum";
  }
  if (family != "auto" && !(parameter == "alpha" && family == "normal")) {
    p.note = "family " + family + " asked for";
  }
  return p;
}

json record_json(const Record& r) {
  const risk::ReactionMeasurement& m = r.m;
  const auto opt = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
  const bool fitted = m.hrt || m.onset == risk::Unusable::kPoorFit;
  json j = {{"scene_id", r.scene_id},
            {"agent_type", risk::to_string(r.type)},
            {"group", risk::to_string(r.group)},
            {"conflict_type", risk::to_string(r.conflict_type)},
            {"por", r.por},
            {"logged_contact", opt(r.contact)},
            {"v_por", m.v_por},
            {"window_end", m.window_end},
            {"samples", m.samples},
            {"onset", risk::to_string(m.onset)},
            {"hrt", opt(m.hrt)},
            {"hrt_censored_at",
             m.onset == risk::Unusable::kNotReacted ? json(m.window_end - r.por) : json(nullptr)},
            {"profile", m.hrt ? json(risk::to_string(m.profile)) : json(nullptr)},
            {"note", m.onset == risk::Unusable::kPoorFit
                         ? json("the closed-form profile does not describe this braking")
                         : json(nullptr)},
            {"jerk", opt(m.jerk)},
            {"decel", opt(m.decel)},
            {"fitted_jerk", fitted ? json(m.fitted_jerk) : json(nullptr)},
            {"fitted_decel", fitted ? json(m.fitted_decel) : json(nullptr)},
            {"rms", fitted ? json(m.rms) : json(nullptr)},
            {"t_looming_0_2", opt(r.t02)},
            {"t_collision_no_reaction", opt(r.tc)}};
  const std::optional<Observation> a = alpha_observation(r);
  j["alpha"] = a && !a->censored ? json(a->value) : json(nullptr);
  j["alpha_censored_at"] = a && a->censored ? json(a->value) : json(nullptr);
  return j;
}

// The literature model's distribution of `parameter` for (type, key), as it writes it; for
// a group key only when the literature model gives that group its own.
std::optional<KeptParameter> literature_parameter(const YAML::Node& literature,
                                                  risk::AgentType type, const std::string& key,
                                                  const std::string& parameter) {
  const std::string type_name(risk::to_string(type));
  const YAML::Node group = literature["responders"][type_name][key];
  if (!group || !group[parameter]) return std::nullopt;
  // A family without its own bins has the literature file's, not this file's.
  YAML::Node spec = YAML::Clone(group[parameter]);
  if (spec.IsMap() && !spec["values"] && !spec["bins"] && literature["bins"]) {
    spec["bins"] = literature["bins"];
  }
  YAML::Emitter flow;
  flow << YAML::Flow << spec;
  return KeptParameter{parameter, flow.c_str(),
                       fmt::format("the embedded literature model's responders.{}.{}.{}",
                                   type_name, key, parameter)};
}

void check_args(const CalibrateArgs& args) {
  for (const auto& [p, f] : args.families) {
    if (std::find(kParameters.begin(), kParameters.end(), p) == kParameters.end()) {
      throw InputError("", 0, "--family",
                       "unknown parameter '" + p + "' (allowed: " + risk::join_names(kParameters) +
                           ")");
    }
    if (std::find(kFamilies.begin(), kFamilies.end(), f) == kFamilies.end()) {
      throw InputError("", 0, "--family",
                       "unknown family '" + f + "' for " + p +
                           " (allowed: " + risk::join_names(kFamilies) + ")");
    }
    if (p == "alpha" && f == "lognormal") {
      throw InputError("", 0, "--family", "alpha can be negative: normal, pmf or auto");
    }
  }
  for (const std::string& p : args.keep) {
    if (std::find(kKeepable.begin(), kKeepable.end(), p) == kKeepable.end()) {
      throw InputError("", 0, "--keep",
                       "unknown parameter '" + p + "' (allowed: " + risk::join_names(kKeepable) +
                           ")");
    }
  }
  if (args.bins < 1 || args.bins > 10000) {
    throw InputError("", 0, "--bins", "must be in 1 … 10000");
  }
  if (args.min_conflicts < 3) throw InputError("", 0, "--min-conflicts", "must be at least 3");
  if (args.inattentive != "auto" && args.inattentive != "none") {
    throw InputError("", 0, "--inattentive", "must be auto or none, not '" + args.inattentive + "'");
  }
}

std::vector<Record> measure_all(const CalibrateArgs& args) {
  ScoreInputs inputs;
  inputs.scenes = args.scenes;
  inputs.meta = args.meta;
  std::vector<Record> records;
  score_scenes(inputs, [&](const risk::ConflictCase& c, const risk::ConflictScore& score,
                           const risk::SceneMeta*) {
    Record r{c.scene_id, c.responder.type, risk::group_of(c.type), c.type, c.por, std::nullopt,
             {}, std::nullopt, std::nullopt};
    if (score.logged.collision) r.contact = score.logged.t_contact;
    r.m = risk::measure_reaction(c.responder, c.por, r.contact);
    if (r.group == risk::ConflictGroup::kRearEnd && score.nrm.collision) {
      const risk::RolloutSetup setup = risk::make_rollout_setup(c, risk::RolloutOptions{});
      const risk::ResponderMotion nrm =
          risk::make_motion(setup.logged, risk::no_reaction(c.por));
      const double t02 = risk::markkula_t02(setup, nrm, score.nrm.t_contact);
      if (t02 >= 0 && score.nrm.t_contact > t02) {
        r.t02 = t02;
        r.tc = score.nrm.t_contact;
      }
    }
    records.push_back(std::move(r));
  });
  return records;
}

}  // namespace

std::string run_calibrate(const CalibrateArgs& args) {
  check_args(args);
  const std::filesystem::path report =
      args.report ? *args.report : args.out.parent_path() / "calibration.json";
  require_not_an_input(args.out, "--out", {&args.scenes, &args.meta});
  require_not_an_input(report, "--report", {&args.scenes, &args.meta, &args.out});

  const std::vector<Record> records = measure_all(args);
  const std::map<Key, std::vector<Observation>> obs = collect(records);
  const auto family_of = [&](const std::string& p) {
    const auto it = args.families.find(p);
    return it == args.families.end() ? std::string("auto") : it->second;
  };

  // Counts by reason.
  std::map<std::string, std::size_t> onset_counts, profile_counts;
  for (const Record& r : records) {
    ++onset_counts[std::string(risk::to_string(r.m.onset))];
    if (r.m.hrt) ++profile_counts[std::string(risk::to_string(r.m.profile))];
  }

  const YAML::Node literature = YAML::Load(risk::default_model_yaml());
  CalibratedModel model;
  model.bins = args.bins;
  model.severity = risk::parse_behaviour_model(risk::default_model_yaml(), "<default model>").severity;
  json fits = json::array();
  json not_written = json::array();
  // HRT components of the inattentive mixture: the written fits and their observations.
  struct HrtSlot {
    std::size_t type, group, param;
    std::vector<Observation> obs;
  };
  std::vector<HrtSlot> hrt_slots;
  for (risk::AgentType type : risk::kAllAgentTypes) {
    TypeFits t{type, {}};
    std::vector<std::string> keys{"default"};
    for (risk::ConflictGroup g : risk::kAllConflictGroups) keys.emplace_back(risk::to_string(g));
    bool any = false;
    for (const std::string& key : keys) {
      GroupFits g{key, false, {}, {}};
      for (std::string_view pv : kParameters) {
        const std::string p(pv);
        const auto it = obs.find({type, key, p});
        if (it == obs.end()) continue;
        any = true;
        json entry = {{"agent_type", risk::to_string(type)}, {"group", key}, {"parameter", p},
                      {"uncensored", uncensored(it->second)},
                      {"censored", it->second.size() - uncensored(it->second)}};
        json tried = json::array();
        std::optional<ParameterFit> fit;
        if (uncensored(it->second) < args.min_conflicts) {
          entry["status"] = fmt::format("too_few: {} uncensored measurements, --min-conflicts {}",
                                        uncensored(it->second), args.min_conflicts);
        } else {
          fit = fit_parameter(it->second, p, family_of(p), args.bins, tried);
          entry["status"] = fit ? "fitted"
                                : "not_fittable: fewer than two distinct values, or no interior "
                                  "maximum of the family asked for";
        }
        entry["candidates"] = tried;
        if (fit && args.keep.count(p)) {
          entry["chosen"] = risk::to_string(fit->fit.family);
          entry["written"] = fmt::format("no: --keep {}, the literature model's value is written", p);
        } else if (fit) {
          entry["chosen"] = risk::to_string(fit->fit.family);
          if (p == "alpha") g.markkula = true;
          if (p == "hrt") hrt_slots.push_back({model.types.size(), t.groups.size(), g.params.size(), it->second});
          g.params.push_back(*fit);
        }
        fits.push_back(entry);
      }
      for (const std::string& p : args.keep) {
        if (auto k = literature_parameter(literature, type, key, p)) g.kept.push_back(*k);
      }
      if (!g.params.empty() || !g.kept.empty() || key == "default") t.groups.push_back(std::move(g));
    }
    if (!any) continue;
    const GroupFits& d = t.groups.front();
    const auto has = [&](const char* p) {
      return std::any_of(d.params.begin(), d.params.end(),
                         [&](const ParameterFit& f) { return f.parameter == p; }) ||
             std::any_of(d.kept.begin(), d.kept.end(),
                         [&](const KeptParameter& k) { return k.parameter == p; });
    };
    if (!has("hrt") || !has("jerk") || !has("decel")) {
      not_written.push_back({{"agent_type", risk::to_string(type)},
                             {"reason", "its default needs hrt, jerk and decel, fitted or "
                                        "(--keep) in the literature model"}});
      while (!hrt_slots.empty() && hrt_slots.back().type == model.types.size()) hrt_slots.pop_back();
      continue;
    }
    model.types.push_back(std::move(t));
  }
  if (model.types.empty()) {
    std::vector<std::string> parts;
    for (const auto& [why, n] : onset_counts) parts.push_back(fmt::format("{} {}", why, n));
    for (const auto& [why, n] : profile_counts) parts.push_back(fmt::format("profile {} {}", why, n));
    std::vector<std::string> needed;
    for (const char* p : {"hrt", "jerk", "decel"}) {
      if (!args.keep.count(p)) needed.emplace_back(p);
    }
    throw InputError(args.scenes.string(), 0, "speed",
                     fmt::format("no agent type has {} usable reactions for each of {} ({} "
                                 "scenes: {}); nothing written",
                                 args.min_conflicts, fmt::join(needed, ", "), records.size(),
                                 fmt::join(parts, ", ")));
  }

  // The inattentive mixture over the written HRT fits; the default of a type whose groups
  // have their own HRT fits pools observations the groups hold too, so it is refitted
  // under the chosen (w, δ) rather than entered as a component.
  json mixture_json = {{"assessed", false}};
  bool families_only = !hrt_slots.empty();
  for (const HrtSlot& s : hrt_slots) {
    const ParameterFit& p = model.types[s.type].groups[s.group].params[s.param];
    families_only = families_only && p.fit.family != risk::FitFamily::kPmf;
  }
  if (args.inattentive == "auto" && families_only) {
    std::vector<std::vector<Observation>> groups;
    std::vector<risk::DistributionFit> singles;
    std::vector<const HrtSlot*> components;
    for (const HrtSlot& s : hrt_slots) {
      const bool pooled_default = s.group == 0 && std::any_of(
          hrt_slots.begin(), hrt_slots.end(),
          [&](const HrtSlot& o) { return o.type == s.type && o.group != 0; });
      if (pooled_default) continue;
      groups.push_back(s.obs);
      singles.push_back(model.types[s.type].groups[s.group].params[s.param].fit);
      components.push_back(&s);
    }
    risk::MixtureFit mix = risk::fit_inattentive_mixture(groups, singles);
    mixture_json = {{"assessed", true}, {"criterion", "BIC"}, {"chosen", mix.chosen},
                    {"weight", mix.weight}, {"extra_delay", mix.delay}, {"n", mix.n},
                    {"loglik", mix.loglik}, {"bic", mix.bic},
                    {"single_loglik", mix.single_loglik}, {"single_bic", mix.single_bic}};
    if (mix.chosen) {
      for (const HrtSlot& s : hrt_slots) {
        ParameterFit& p = model.types[s.type].groups[s.group].params[s.param];
        const auto c = std::find(components.begin(), components.end(), &s);
        if (c != components.end()) {
          p.fit = mix.components[static_cast<std::size_t>(c - components.begin())];
        } else if (auto refit = risk::fit_family(s.obs, p.fit.family, p.fit.clip, mix.weight,
                                                 mix.delay)) {
          p.fit = *refit;
        }
        p.note = fmt::format("attentive component of the inattentive mixture (w {:.3f}, delay "
                             "{:.3f} s)", mix.weight, mix.delay);
      }
    }
    model.inattentive = mix;
  } else {
    mixture_json["reason"] =
        args.inattentive == "none" ? "--inattentive none" : "an HRT fit is a PMF";
  }

  model.header = {
      "Responder behaviour model fitted by `fraccol calibrate` (README \"Calibrating the",
      "responder model\"): maximum likelihood on the reactions measured in",
      "  " + args.scenes.string() + " with " + args.meta.string(),
      fmt::format("({} conflicts; per-conflict measurements and goodness of fit in {}).",
                  records.size(), report.filename().string()),
      "[C] = calibrated on this data set: n measurements used (right-censored: no brake onset",
      "before the window ended), lnL log-likelihood, AIC/BIC, KS Kolmogorov-Smirnov distance.",
      "Clips are the observed ranges (the maximum-likelihood truncation). A type or group",
      "without enough measurements is not written: it falls back on `default` or is absent."};
  if (!args.keep.empty()) {
    model.header.push_back(fmt::format(
        "[L] = not fitted (--keep {}): the embedded literature model's value, for `default` and",
        fmt::join(args.keep, ", ")));
    model.header.push_back("every group it gives its own; the fits are in the report.");
  }

  json counts = {{"scenes", records.size()}, {"onset", onset_counts},
                 {"profile", profile_counts}};
  json conflicts = json::array();
  for (const Record& r : records) conflicts.push_back(record_json(r));
  json method = {{"onset_threshold_m_s2", risk::kOnsetThreshold},
                 {"stop_speed_m_s", risk::kStopSpeed},
                 {"window_s", risk::kWindow},
                 {"fit_window_s", risk::kFitWindow},
                 {"min_ramp_s", risk::kMinRamp},
                 {"max_ramp_s", risk::kMaxRamp},
                 {"onset_lead_s", risk::kOnsetLead},
                 {"min_plateau_samples", risk::kMinPlateauSamples},
                 {"max_rms_m_s", risk::kMaxRms},
                 {"min_conflicts", args.min_conflicts},
                 {"keep", args.keep},
                 {"bins", args.bins}};
  json out = {{"scenes", args.scenes.string()}, {"meta", args.meta.string()},
              {"model", args.out.string()}, {"method", method}, {"counts", counts},
              {"fits", fits}, {"types_not_written", not_written},
              {"inattentive", mixture_json}, {"conflicts", conflicts}};

  AtomicFile yaml(args.out);
  yaml.stream() << calibrated_model_yaml(model);
  AtomicFile report_file(report);
  report_file.stream() << out.dump(2) << '\n';
  yaml.commit();
  report_file.commit();
  json summary = {{"scenes", records.size()}, {"counts", counts},
                  {"types", json::array()}, {"inattentive", mixture_json},
                  {"model", args.out.string()}, {"report", report.string()}};
  for (const TypeFits& t : model.types) summary["types"].push_back(risk::to_string(t.type));
  return summary.dump(2) + "\n";
}

}  // namespace fraccol::sumo_bridge
