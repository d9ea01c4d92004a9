#include "fraccol/sumo/sumo_session.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <libsumo/libsumo.h>

#include "fraccol/scenario/sumo_outputs.h"

namespace fraccol::sumo_bridge {
namespace {

std::string join(const std::vector<std::filesystem::path>& files) {
  std::string out;
  for (const auto& f : files) {
    if (!out.empty()) out += ',';
    out += f.string();
  }
  return out;
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

}  // namespace

std::vector<std::string> sumo_command(const Scenario& scenario, double end,
                                      const std::filesystem::path& out_dir) {
  std::vector<std::string> cmd{"sumo"};
  if (scenario.sumocfg) {
    cmd.insert(cmd.end(), {"-c", scenario.sumocfg->string()});
  } else {
    cmd.insert(cmd.end(), {"-n", scenario.net.string()});
    if (!scenario.routes.empty()) cmd.insert(cmd.end(), {"-r", join(scenario.routes)});
  }
  const RedirectedInputs inputs = redirect_outputs(scenario.sumocfg, scenario.additional, out_dir);
  if (!inputs.additional.empty()) cmd.insert(cmd.end(), {"-a", join(inputs.additional)});
  cmd.insert(cmd.end(), inputs.options.begin(), inputs.options.end());
  cmd.insert(cmd.end(),
             {"--step-length", number(scenario.step_length), "--seed",
              std::to_string(scenario.seed), "--end", number(end), "--time-to-teleport", "-1",
              "--collision.action", "warn", "--collision.check-junctions", "true",
              "--collision.mingap-factor", "0", "--collision-output",
              (out_dir / "sumo-collisions.xml.part").string(), "--error-log",
              (out_dir / "sumo-errors.log").string(), "--no-step-log", "true",
              "--duration-log.disable", "true", "--no-warnings", "true"});
  cmd.insert(cmd.end(), scenario.sumo_args.begin(), scenario.sumo_args.end());
  // A scripted lane change takes its duration only in SUMO's continuous lane change, which
  // --lanechange.duration > 0 turns on (for every vehicle; the scripted ones get their own
  // lateral speed, sumo_actors.cc). Unless the user chose a value, the longest scripted one.
  double longest = 0;
  for (const ScriptedInitiator& s : scenario.initiators) {
    if (s.action.lane_change) longest = std::max(longest, s.action.lane_change_duration);
  }
  if (longest > 0 && std::find(scenario.sumo_args.begin(), scenario.sumo_args.end(),
                               "--lanechange.duration") == scenario.sumo_args.end()) {
    cmd.insert(cmd.end(), {"--lanechange.duration", number(longest)});
  }
  return cmd;
}

std::string sumo_error_message(const std::filesystem::path& error_log,
                               const std::string& fallback) {
  std::ifstream in(error_log);
  std::string line, message;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (!message.empty()) message += "; ";
    message += line;
  }
  return message.empty() ? fallback : message;
}

SumoSession::SumoSession(const std::vector<std::string>& command,
                         const std::filesystem::path& error_log)
    : error_log_(error_log) {
  try {
    libsumo::Simulation::start(command);
  } catch (const std::exception& e) {
    // libsumo throws both TraCIException and ProcessError; SUMO wrote the cause to its log.
    throw SumoError("SUMO failed to start: " + sumo_error_message(error_log_, e.what()));
  }
}

SumoSession::~SumoSession() {
  try {
    libsumo::Simulation::close();
  } catch (const std::exception&) {
    // Already closed by a failure; nothing left to release.
  }
}

void SumoSession::load(const std::vector<std::string>& command) {
  try {
    // load() takes the options without the program name.
    libsumo::Simulation::load(std::vector<std::string>(command.begin() + 1, command.end()));
  } catch (const std::exception& e) {
    throw SumoError("SUMO failed to load: " + sumo_error_message(error_log_, e.what()));
  }
}

void SumoSession::step() {
  const double t = time();
  try {
    libsumo::Simulation::step();
  } catch (const std::exception& e) {
    throw SumoError("SUMO failed after t = " + number(t) + ": " +
                    sumo_error_message(error_log_, e.what()));
  }
}

double SumoSession::time() const { return libsumo::Simulation::getTime(); }

std::string SumoSession::version() const { return libsumo::Simulation::getVersion().second; }

}  // namespace fraccol::sumo_bridge
