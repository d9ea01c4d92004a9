// The sweep plan once read: the matrix order, shards, a run's `fraccol run` arguments, and
// materialise_run, which generates a run's inputs and writes its scenario file.
#include "fraccol/campaign/sweep_plan.h"

#include <charconv>
#include <stdexcept>

#include "fraccol/risk/error.h"
#include "fraccol/common/atomic_file.h"
#include "fraccol/scenario/scenario.h"
#include "fraccol/campaign/sweep_axes.h"
#include "fraccol/campaign/sweep_inputs.h"
#include "fraccol/scenario/scenario_fields.h"

namespace fraccol::sumo_bridge {
namespace {

namespace fs = std::filesystem;

bool whole(std::string_view text, std::size_t& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return !text.empty() && error == std::errc{} && end == text.data() + text.size();
}

}  // namespace

std::vector<SweepRun> expand_matrix(const SweepAxes& axes) {
  std::vector<SweepRun> runs;
  for (const NetworkDef& network : axes.networks) {
    for (std::size_t d : network.demand) {
      for (std::size_t m : network.mixes) {
        for (const ReleaseDef& release : axes.releases) {
          for (std::uint64_t seed : axes.seeds) {
            SweepRun run;
            run.index = runs.size();
            run.network = network.name;
            run.demand = axes.demand[d].name;
            run.mix = axes.mixes[m].name;
            run.release = release.name;
            run.seed = seed;
            run.scenario = run.network + "-" + run.demand + "-" + run.mix;
            run.run_id = run.scenario + "-" + run.release + "-s" + std::to_string(seed);
            runs.push_back(std::move(run));
          }
        }
      }
    }
  }
  return runs;
}

Shard parse_shard(std::string_view text) {
  const auto bad = [&](const std::string& message) {
    return risk::InputError("", 0, "--shard", message + ", got '" + std::string(text) + "'");
  };
  const std::size_t slash = text.find('/');
  Shard shard;
  if (slash == std::string_view::npos || !whole(text.substr(0, slash), shard.index) ||
      !whole(text.substr(slash + 1), shard.count)) {
    throw bad("expected I/N, two whole numbers (shard I of N, numbered from 0)");
  }
  if (shard.count == 0) throw bad("N must be at least 1");
  if (shard.index >= shard.count) throw bad("I must be below N (shards are numbered 0 to N-1)");
  return shard;
}

std::vector<std::size_t> shard_runs(std::size_t run_count, Shard shard) {
  std::vector<std::size_t> out;
  for (std::size_t i = shard.index; i < run_count; i += shard.count) out.push_back(i);
  return out;
}

fs::path materialise_run(const SweepPlan& plan, const SweepRun& run, const fs::path& inputs_dir,
                         const fs::path& run_dir) {
  const SweepAxes& axes = *plan.axes;
  const NetworkDef& network = named(axes.networks, run.network);
  const DemandDef& demand = named(axes.demand, run.demand);
  const fs::path inputs = fs::weakly_canonical(fs::absolute(inputs_dir));

  CellInputs cell;
  switch (network.source) {
    case NetworkDef::Source::kFile:
      cell.net = network.file;
      break;
    case NetworkDef::Source::kScenario:
      cell.net = network.scenario->net;
      break;
    case NetworkDef::Source::kGenerate:
      cell.net = inputs / (network.name + ".net.xml");
      ensure_network({network.kind, network.generate_seed, network.options}, cell.net);
      break;
  }
  if (demand.period) {
    cell.routes = inputs / (run.network + "-" + run.demand + "-s" + std::to_string(run.seed) +
                            ".rou.xml");
    ensure_demand(cell.net, {*demand.period, plan.end, run.seed}, *cell.routes);
  }
  if (!network.scenario) {
    // load_sweep allows only generated demand here, so the routes exist.
    cell.ads_route = network.ads_route.empty() ? longest_route(*cell.routes) : network.ads_route;
  }
  const std::string text = scenario_yaml(cell_scenario(plan, run, cell));
  fs::create_directories(run_dir);
  const fs::path file = run_dir / "scenario.yaml";
  AtomicFile out(file);
  out.stream() << text;
  out.commit();
  return file;
}

std::vector<std::string> run_arguments(const SweepPlan& plan, const SweepRun& /*run*/,
                                       const fs::path& run_dir) {
  std::vector<std::string> args = {"--out", run_dir.string(), "--end", exact_number_text(plan.end)};
  const ConflictFilterText& keep = plan.axes->filter_text;
  for (const std::string& type : keep.types) args.insert(args.end(), {"--keep-type", type});
  for (const std::string& role : keep.roles) args.insert(args.end(), {"--keep-role", role});
  if (keep.min_fc) args.insert(args.end(), {"--keep-min-fc", exact_number_text(*keep.min_fc)});
  return args;
}

}  // namespace fraccol::sumo_bridge
