#include "fraccol/assessment/budget.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string_view>

#include "fraccol/risk/error.h"
#include "fraccol/risk/message_text.h"
#include "fraccol/risk/nearest_names.h"
#include "fraccol/corpus/corpus.h"
#include "fraccol/assessment/prior_summary.h"

namespace fraccol::sumo_bridge {
namespace {

using nlohmann::ordered_json;
using risk::InputError;

constexpr std::string_view kField = "--budget";
constexpr std::size_t kCulpritsShown = 10;

// The top-level numbers and objects of a run's summary.json (run_outputs.h).
constexpr std::array<std::string_view, 17> kRoots = {
    "conflicts",     "filtered_out",   "fc",          "p_none",    "p_unresolved", "ads_initiated",
    "agent_initiated", "by_type",      "by_role",     "ads_distance_km", "sim_seconds",
    "step_length",   "teleports",      "sumo_collisions", "ads", "logged_collisions",
    "ads_logged_collisions"};

constexpr std::string_view kOperators = "<=, <, >=, >, ==";

[[noreturn]] void bad_budget(const std::string& text, const std::string& what) {
  throw InputError("", 0, std::string(kField), fmt::format("budget '{}': {}", text, what));
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

std::string joined(const std::vector<std::string>& path, std::size_t n) {
  std::string out;
  for (std::size_t i = 0; i < n; ++i) out += (i ? "." : "") + path[i];
  return out;
}

std::vector<std::string> split_path(const std::string& text, std::string_view path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string_view part = path.substr(start, dot - start);
    if (part.empty()) bad_budget(text, fmt::format("empty part in the path '{}'", path));
    parts.emplace_back(part);
    if (dot == std::string_view::npos) return parts;
    start = dot + 1;
  }
}

// The fc sum key's level: L0, L1, L2, or total (nullopt); anything else is no group.
std::optional<std::optional<risk::Level>> fc_level(const std::string& name) {
  if (name == "total") return std::optional<risk::Level>();
  const auto level = risk::parse_level(name);
  if (!level || *level == risk::Level::kNone) return std::nullopt;
  return level;
}

// The group behind a path (see budget.h), nullopt for a number that sums no conflicts.
// Names of types and roles are already checked.
std::optional<BudgetGroup> group_of_path(const std::vector<std::string>& path) {
  BudgetGroup g;
  std::size_t rest = 1;  // where "count" or the fc key is
  std::string fc_key = "fc";
  const std::string& root = path[0];
  if (root == "conflicts" && path.size() == 1) {
    g.count = true;
    return g;
  } else if (root == "fc") {
    rest = 0;
  } else if (root == "ads_initiated") {
    g.conflicts.roles = {AdsRole::kInitiator};
  } else if (root == "agent_initiated") {
    g.conflicts.roles = {AdsRole::kResponder};
    fc_key = "fc_human";
  } else if (root == "by_type" && path.size() > 1) {
    g.conflicts.types = {*risk::parse_conflict_type(path[1])};
    rest = 2;
  } else if (root == "by_role" && path.size() > 1) {
    g.conflicts.roles = {*parse_ads_role(path[1])};
    rest = 2;
  } else {
    return std::nullopt;
  }
  if (path.size() == rest + 1 && path[rest] == "count" && rest > 0) {
    g.count = true;
    return g;
  }
  if (path.size() == rest + 2 && path[rest] == fc_key) {
    if (const auto level = fc_level(path[rest + 1])) {
      g.level = *level;
      return g;
    }
  }
  return std::nullopt;
}

// A number of the summary that sums no conflicts.
bool is_plain_number(const std::vector<std::string>& path) {
  static const std::vector<std::vector<std::string>> kPlain = {
      {"conflicts"}, {"filtered_out"}, {"p_none"}, {"p_unresolved"}, {"ads_distance_km"},
      {"sim_seconds"}, {"step_length"}, {"teleports"}, {"sumo_collisions"}, {"ads", "insertion_delay"},
      {"logged_collisions"}, {"ads_logged_collisions"},
      {"agent_initiated", "human_better"}};
  if (path.size() == 3 && path[0] == "agent_initiated" && path[1] == "ads_outcomes") {
    return risk::parse_level(path[2]).has_value();
  }
  return std::find(kPlain.begin(), kPlain.end(), path) != kPlain.end();
}

void check_names(const std::string& text, const std::vector<std::string>& path) {
  if (std::find(kRoots.begin(), kRoots.end(), path[0]) == kRoots.end()) {
    bad_budget(text, fmt::format("unknown path root '{}'; the roots of summary.json are {}{}",
                                 path[0], risk::join_names(kRoots),
                                 risk::did_you_mean(path[0], kRoots)));
  }
  if (path.size() < 2) return;
  if (path[0] == "by_type" && !risk::parse_conflict_type(path[1])) {
    bad_budget(text, fmt::format("unknown conflict type '{}' (the 32 snake_case types of "
                                 "taxonomy.md, e.g. cut_in, rear_end_lead_stopped){}",
                                 path[1], risk::did_you_mean(path[1], risk::conflict_type_names())));
  }
  if (path[0] == "by_role" && !parse_ads_role(path[1])) {
    static constexpr std::array<std::string_view, 3> kRoles = {"initiator", "responder", "neither"};
    bad_budget(text, fmt::format("unknown ADS role '{}' (initiator, responder, neither){}", path[1],
                                 risk::did_you_mean(path[1], kRoles)));
  }
}

// The operator at the first '<', '>' or '=' of the text; its length in `length`.
BudgetOp parse_operator(const std::string& text, std::size_t at, std::size_t& length) {
  const char c = text[at];
  const bool equals_next = at + 1 < text.size() && text[at + 1] == '=';
  length = equals_next ? 2 : 1;
  if (c == '<') return equals_next ? BudgetOp::kLessEqual : BudgetOp::kLess;
  if (c == '>') return equals_next ? BudgetOp::kGreaterEqual : BudgetOp::kGreater;
  if (!equals_next) bad_budget(text, fmt::format("'=' is not an operator; use one of {}", kOperators));
  return BudgetOp::kEqual;
}

double parse_limit(const std::string& text, std::string_view number) {
  double value = 0;
  const char* end = number.data() + number.size();
  const auto [ptr, ec] = std::from_chars(number.data(), end, value);
  if (number.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) {
    bad_budget(text, fmt::format("the limit '{}' is not a number", number));
  }
  return value;
}

// The quantile to suggest for `name`: for q followed by a percentage (q91, q5, q090) the
// numerically nearest of kPriorQuantiles, else the nearest spelling.
std::string nearest_quantile(std::string_view name) {
  unsigned percent = 0;
  const char* end = name.data() + name.size();
  if (name.size() >= 2 && name[0] == 'q' &&
      std::from_chars(name.data() + 1, end, percent).ptr == end) {
    const auto distance = [&](std::string_view q) {
      return std::abs(static_cast<int>(*prior_quantile(q) * 100 + 0.5) - static_cast<int>(percent));
    };
    const auto best = std::min_element(
        kPriorQuantiles.begin(), kPriorQuantiles.end(),
        [&](std::string_view a, std::string_view b) { return distance(a) < distance(b); });
    return fmt::format("; did you mean '{}'?", *best);
  }
  return risk::did_you_mean(name, kPriorQuantiles);
}

// fc.X.qNN: a quantile of Σ over a prior's drawn models (prior_summary.h). true when the path
// is one; a path fc.X.NAME whose NAME is no quantile is refused with the nearest.
bool is_prior_quantile(const std::string& text, const std::vector<std::string>& path) {
  if (path.size() != 3 || path[0] != "fc" || !fc_level(path[1])) return false;
  if (prior_quantile(path[2])) return true;
  bad_budget(text, fmt::format("'{}' is not a quantile over a prior's drawn models; "
                               "fc.{}.QUANTILE takes one of {}{}",
                               path[2], path[1], risk::join_names(kPriorQuantiles),
                               nearest_quantile(path[2])));
}

Budget parse_budget(const std::string& given) {
  Budget b;
  b.text = std::string(trim(given));
  const std::size_t at = b.text.find_first_of("<>=");
  if (at == std::string::npos) {
    bad_budget(b.text, fmt::format("no operator; expected PATH OP NUMBER with OP one of {}, "
                                   "e.g. fc.total<=1.0",
                                   kOperators));
  }
  std::size_t length = 0;
  b.op = parse_operator(b.text, at, length);
  const std::string_view path = trim(std::string_view(b.text).substr(0, at));
  if (path.empty()) bad_budget(b.text, "no path before the operator, e.g. fc.total<=1.0");
  b.path = split_path(b.text, path);
  check_names(b.text, b.path);
  b.over_prior = is_prior_quantile(b.text, b.path);
  b.group = b.over_prior ? std::nullopt : group_of_path(b.path);
  if (!b.group && !b.over_prior && !is_plain_number(b.path)) {
    bad_budget(b.text, fmt::format("'{}' is not a number of a run's summary.json; e.g. "
                                   "fc.total, fc.L0, ads_initiated.fc.L1, "
                                   "agent_initiated.fc_human.total, by_type.cut_in.count, "
                                   "by_role.responder.fc.L2, conflicts, teleports",
                                   path));
  }
  b.limit = parse_limit(b.text, trim(std::string_view(b.text).substr(at + length)));
  return b;
}

// A by_type entry with no conflicts, as RunSummary would write it.
ordered_json empty_tally() {
  return {{"count", 0}, {"fc", {{"L0", 0.0}, {"L1", 0.0}, {"L2", 0.0}, {"total", 0.0}}}};
}

std::string keys_of(const ordered_json& object) {
  std::string out;
  for (const auto& item : object.items()) out += (out.empty() ? "" : ", ") + item.key();
  return out;
}

std::string path_text(const Budget& b) { return joined(b.path, b.path.size()); }

ordered_json read_summary(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw InputError(file.string(), 0, "",
                     "cannot open the run's summary.json (not a run directory, or the run "
                     "did not finish)");
  }
  try {
    return ordered_json::parse(in);
  } catch (const ordered_json::exception& e) {
    throw InputError(file.string(), 0, "", std::string("not JSON: ") + e.what());
  }
}

// " (over the 200 models drawn from prior.yaml)" for a quantile budget, else "".
std::string drawn_from(const Budget& b, const ordered_json& summary) {
  if (!b.over_prior) return "";
  const ordered_json& prior = summary["prior"];
  return fmt::format(" (over the {} models drawn from {})", prior.value("draws", 0),
                     prior.value("file", std::string("the prior")));
}

JunitFailure failure_of(const Budget& b, double value, const std::vector<Culprit>& culprits,
                        const std::string& drawn) {
  const std::string what =
      fmt::format("{} broken: {} = {:.6g}{}", b.text, path_text(b), value, drawn);
  JunitFailure f;
  f.message = culprits.empty() ? what : what + "; conflicts: " + culprit_list(culprits, kCulpritsShown);
  f.text = fmt::format("budget {}: {} = {:.17g} (limit {}){}\n", b.text, path_text(b), value,
                       risk::number_text(b.limit), drawn);
  if (!culprits.empty()) {
    f.text += fmt::format("{} conflicts (scene id, type, ADS role, contribution), largest first:\n  ",
                          culprits.size()) +
              culprit_list(culprits, kCulpritsShown, "\n  ") + "\n";
  }
  return f;
}

}  // namespace

std::vector<Budget> parse_budgets(const std::vector<std::string>& texts) {
  std::vector<Budget> out;
  for (const std::string& text : texts) out.push_back(parse_budget(text));
  return out;
}

void require_prior_for_quantiles(const std::vector<Budget>& budgets, bool have_prior) {
  if (have_prior) return;
  for (const Budget& b : budgets) {
    if (!b.over_prior) continue;
    throw InputError("", 0, "--prior",
                     fmt::format("budget '{}' bounds a quantile over the models a prior draws; "
                                 "give the prior with --prior FILE",
                                 b.text));
  }
}

double budget_value(const Budget& b, const ordered_json& summary, const std::string& file) {
  const auto not_there = [&](const std::string& why) -> InputError {
    return InputError(file, 0, std::string(kField),
                      fmt::format("budget '{}': {} {}", b.text, path_text(b), why));
  };
  const ordered_json empty = empty_tally();
  const ordered_json* node = &summary;
  if (b.over_prior) {
    const auto prior = summary.find("prior");
    if (prior == summary.end() || !prior->is_object()) {
      throw not_there("is not in the summary (it has no prior block: run with --prior FILE)");
    }
    node = &*prior;
  }
  for (std::size_t i = 0; i < b.path.size(); ++i) {
    if (!node->is_object()) {
      throw not_there(fmt::format("is not in the summary ('{}' is not an object)", joined(b.path, i)));
    }
    const auto it = node->find(b.path[i]);
    if (it != node->end()) {
      node = &*it;
    } else if (i == 1 && b.path[0] == "by_type") {
      node = &empty;  // a type the run never saw
    } else {
      throw not_there(fmt::format("is not in the summary (no '{}' in '{}'; there: {})", b.path[i],
                                  i ? joined(b.path, i) : std::string("the summary"),
                                  keys_of(*node)));
    }
  }
  if (!node->is_number()) {
    throw not_there(fmt::format("is not a number in the summary (it is {})", node->type_name()));
  }
  return node->get<double>();
}

bool budget_holds(const Budget& b, double value) {
  switch (b.op) {
    case BudgetOp::kLessEqual: return value <= b.limit;
    case BudgetOp::kLess: return value < b.limit;
    case BudgetOp::kGreaterEqual: return value >= b.limit;
    case BudgetOp::kGreater: return value > b.limit;
    case BudgetOp::kEqual: return value == b.limit;
  }
  return false;
}

std::vector<Culprit> group_culprits(const BudgetGroup& group,
                                    const std::vector<ConflictRecord>& conflicts) {
  std::vector<Culprit> out;
  for (const ConflictRecord& r : conflicts) {
    if (!group.conflicts.keeps(r)) continue;
    const double contribution = group.level && !group.count ? r.score.pmf[*group.level]
                                                            : r.score.pmf.fc();
    if (group.count || contribution > 0) {
      out.push_back({r.scene_id, r.conflict.type, r.ads_role, contribution});
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const Culprit& a, const Culprit& b) {
    return a.contribution > b.contribution;
  });
  return out;
}

std::string culprit_list(const std::vector<Culprit>& culprits, std::size_t shown,
                         const std::string& separator) {
  if (culprits.empty()) return "none";
  std::string out;
  const std::size_t n = std::min(shown, culprits.size());
  for (std::size_t i = 0; i < n; ++i) {
    const Culprit& c = culprits[i];
    out += fmt::format("{}{} {} ({}) {:.4g}", i ? separator : "", c.scene_id,
                       risk::to_string(c.type), to_string(c.ads_role), c.contribution);
  }
  if (culprits.size() > n) out += fmt::format("{}and {} more", separator, culprits.size() - n);
  return out;
}

JunitCase gate_run(const std::filesystem::path& run_dir, const std::vector<Budget>& budgets) {
  const std::filesystem::path file = run_dir / "summary.json";
  const ordered_json summary = read_summary(file);
  JunitCase c;
  c.name = summary.value("run_id", run_dir.filename().string());
  c.classname = summary.value("scenario", std::string());
  std::optional<std::vector<ConflictRecord>> conflicts;  // read when first needed
  for (const Budget& b : budgets) {
    const double value = budget_value(b, summary, file.string());
    if (budget_holds(b, value)) continue;
    std::vector<Culprit> culprits;
    if (b.group && value > b.limit) {  // an upper bound broken: the conflicts that add up
      if (!conflicts) {
        conflicts = Corpus(run_dir / "corpus.sqlite", Corpus::Mode::kReadOnly)
                        .conflicts(c.name, Corpus::Detail::kWithoutSamples);
      }
      culprits = group_culprits(*b.group, *conflicts);
    }
    c.failures.push_back(failure_of(b, value, culprits, drawn_from(b, summary)));
  }
  return c;
}

}  // namespace fraccol::sumo_bridge
