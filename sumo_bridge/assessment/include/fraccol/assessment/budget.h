#pragma once
// CI budgets (README "The CI gate"): `PATH OP NUMBER`, PATH a dotted path to a number in a
// run's summary.json, OP one of <= < >= > ==, e.g. `ads_initiated.fc.L1<=0.2`,
// `fc.total<=1.0`, `agent_initiated.fc_human.total<0.5`, `by_type.cut_in.fc.L0<=0`,
// `conflicts<=20`. A budget holds when `value OP NUMBER` is true. When one of a group's
// sums breaks an upper bound, the conflicts that make it up are named ("culprits"):
//   fc.X, conflicts                       every conflict
//   ads_initiated.{fc.X,count}            ADS role initiator
//   agent_initiated.{fc_human.X,count}    ADS role responder
//   by_type.<type>.{fc.X,count}           that conflict type
//   by_role.<role>.{fc.X,count}           that ADS role
// with X one of L0, L1, L2 (contribution P(X)) or total (contribution fc); for a count,
// every conflict counted (contribution fc). Other numbers (teleports, human_better, …) can
// be budgeted; they name no conflicts. `fc.X.qNN` (qNN one of kPriorQuantiles,
// prior_summary.h) bounds a quantile of Σ over the models a prior draws: the number at
// prior.fc.X.qNN of a summary written with `--prior`; it names no conflicts either.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fraccol/risk/conflict.h"
#include "fraccol/risk/severity.h"
#include "fraccol/corpus/conflict_filter.h"
#include "fraccol/corpus/conflict_record.h"
#include "fraccol/assessment/junit.h"

namespace fraccol::sumo_bridge {

enum class BudgetOp { kLessEqual, kLess, kGreaterEqual, kGreater, kEqual };

/// The conflicts behind a group's sum, and what each adds to it.
struct BudgetGroup {
  ConflictFilter conflicts;          ///< which conflicts the sum runs over
  bool count = false;                ///< the sum counts them (contribution: fc, zeros kept)
  std::optional<risk::Level> level;  ///< else P(level) of each; nullopt: fc (the total)
};

struct Budget {
  std::string text;               ///< as given, blanks around it removed
  std::vector<std::string> path;  ///< {"ads_initiated", "fc", "L1"}
  BudgetOp op = BudgetOp::kLessEqual;
  double limit = 0;
  std::optional<BudgetGroup> group;  ///< set when the path is a group's count or fc sum
  bool over_prior = false;  ///< fc.X.qNN: read at prior.fc.X.qNN (a run or sweep with --prior)
};

/// Parses `--budget` texts (blanks allowed around the parts). risk::InputError, field
/// "--budget", naming the text and what is wrong: no operator, no path, an unknown path
/// root, an unknown conflict type or ADS role, a path that is no number of a run's
/// summary.json (e.g. fc.totl), a quantile that is not one of kPriorQuantiles (with the
/// nearest), a limit that is not a finite number.
std::vector<Budget> parse_budgets(const std::vector<std::string>& texts);

/// risk::InputError (field "--prior") naming the first quantile budget when there is one and
/// `have_prior` is false: a quantile over drawn models needs `--prior FILE`.
void require_prior_for_quantiles(const std::vector<Budget>& budgets, bool have_prior);

/// The number at the budget's path in a summary.json document. A by_type entry of a type
/// the run never saw reads as 0 (the summary lists only the types present). risk::InputError
/// (`file`, field "--budget") naming the budget when the path is not a number there.
double budget_value(const Budget& budget, const nlohmann::ordered_json& summary,
                    const std::string& file = "summary.json");
/// `value OP limit`.
bool budget_holds(const Budget& budget, double value);

/// One conflict behind a broken budget.
struct Culprit {
  std::string scene_id;
  risk::ConflictType type = risk::ConflictType::kOther;
  AdsRole ads_role = AdsRole::kNeither;
  double contribution = 0;  ///< what it adds to the budgeted sum (see BudgetGroup)
};

/// The conflicts of `group` with their contributions, largest first (ties in the given
/// order); conflicts contributing 0 are left out unless the group counts them.
std::vector<Culprit> group_culprits(const BudgetGroup& group,
                                    const std::vector<ConflictRecord>& conflicts);
/// "c000004 left_turn_across_path_opposite (initiator) 0.61" for the first `shown`, joined
/// by `separator`, then "and k more"; "none" for an empty list.
std::string culprit_list(const std::vector<Culprit>& culprits, std::size_t shown = 10,
                         const std::string& separator = ", ");

/// Gates a run directory: reads run_dir/summary.json (and run_dir/corpus.sqlite when a
/// group budget is broken). name = run id, classname = scenario; one failure per broken
/// budget naming the budget, the value and the culprits (at most 10 listed, "and k more").
/// risk::InputError when summary.json is missing or unreadable, or a budget's path is not
/// in it.
JunitCase gate_run(const std::filesystem::path& run_dir, const std::vector<Budget>& budgets);

}  // namespace fraccol::sumo_bridge
