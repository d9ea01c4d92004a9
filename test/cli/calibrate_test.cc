// `fraccol calibrate` end to end on hand-built scenes whose responders brake with reactions
// drawn from known distributions (seeded): the fitted model recovers them, loads with
// risk::load_behaviour_model and scores; unusable conflicts are counted by reason; bad input
// exits 2 with nothing written.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "fraccol/risk/behaviour_model.h"
#include "fraccol_process.h"
#include "risk/scene_builders.h"
#include "test_dir.h"

namespace {

namespace fs = std::filesystem;
using fraccol::test::profile_speed;
using fraccol::test::run_fraccol;
using fraccol::test::slurp;

// Scenes of two cars: an initiator 30 m to the side (never in contact) and a responder at
// 20 m/s along +x whose speed is `v(t)`; logged every 0.1 s over 0 … 10 s, PoR 2 s.
class SceneSet {
 public:
  void add(const std::string& id, const std::string& type, const std::function<double(double)>& v) {
    double x = 0;
    for (int k = 0; k <= 100; ++k) {
      const double t = k * 0.1;
      if (k > 0) x += 0.05 * (v(t - 0.1) + v(t));
      scenes_ << id << ",init,passenger," << t << ',' << 20 + 20 * t << ",30,0,20,4.5,1.8\n";
      scenes_ << id << ",resp,passenger," << t << ',' << x << ",0,0," << v(t) << ",4.5,1.8\n";
    }
    meta_ << id << ",init,resp,2," << type << ",none\n";
  }
  void write(const fs::path& dir) const {
    std::ofstream(dir / "scenes.csv")
        << "scene_id,agent_id,agent_type,t,x,y,heading,speed,length,width\n" << scenes_.str();
    std::ofstream(dir / "meta.csv")
        << "scene_id,initiator,responder,por,conflict_type,gt_severity\n" << meta_.str();
  }

 private:
  std::ostringstream scenes_, meta_;
};

// Explicit draws (platform-independent): uniform from the top 53 bits, Box–Muller normals.
struct Draws {
  std::mt19937_64 engine{2026};
  double uniform() { return (static_cast<double>(engine() >> 11) + 0.5) * 0x1.0p-53; }
  double normal() {
    return std::sqrt(-2 * std::log(uniform())) * std::cos(2 * std::numbers::pi * uniform());
  }
  // Rejection to [lo, hi] of N(mu, sigma) in the family's space (log: lognormal).
  double truncated(double mu, double sigma, double lo, double hi, bool log) {
    for (;;) {
      const double y = mu + sigma * normal();
      const double x = log ? std::exp(y) : y;
      if (x >= lo && x <= hi) return x;
    }
  }
};

// Mean and sd of a truncated family by quadrature (100,000 midpoints over the clip).
std::pair<double, double> truncated_moments(double mu, double sigma, double lo, double hi,
                                            bool log) {
  double m0 = 0, m1 = 0, m2 = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double x = lo + (hi - lo) * (i + 0.5) / n;
    const double y = log ? std::log(x) : x;
    const double z = (y - mu) / sigma;
    const double f = std::exp(-0.5 * z * z) / (log ? x : 1.0);
    m0 += f, m1 += f * x, m2 += f * x * x;
  }
  const double mean = m1 / m0;
  return {mean, std::sqrt(m2 / m0 - mean * mean)};
}

// Mean and sd of one parameter of a model's grid (its marginal).
std::pair<double, double> grid_moments(const std::vector<fraccol::risk::Reaction>& grid,
                                       double fraccol::risk::Reaction::*field) {
  double m1 = 0, m2 = 0;
  for (const auto& r : grid) m1 += r.weight * (r.*field), m2 += r.weight * (r.*field) * (r.*field);
  return {m1, std::sqrt(m2 - m1 * m1)};
}

// The generating model: HRT LN(0.1, 0.4) in [0.3, 3] s, jerk LN(2.4, 0.3) in [4, 25] m/s³,
// decel N(6.5, 1.3) in [3, 9.5] m/s² — every draw within the 8 s after the PoR.
constexpr double kHrtMu = 0.1, kHrtSigma = 0.4, kJerkMu = 2.4, kJerkSigma = 0.3;
constexpr double kDecelMu = 6.5, kDecelSigma = 1.3;

SceneSet known_reactions(int n) {
  SceneSet set;
  Draws d;
  for (int i = 0; i < n; ++i) {
    const double hrt = d.truncated(kHrtMu, kHrtSigma, 0.3, 3.0, true);
    const double jerk = d.truncated(kJerkMu, kJerkSigma, 4.0, 25.0, true);
    const double decel = d.truncated(kDecelMu, kDecelSigma, 3.0, 9.5, false);
    set.add(std::string("s").append(std::to_string(i)), "cut_in",
            [=](double t) { return profile_speed(t, 20.0, 2.0 + hrt, jerk, decel); });
  }
  return set;
}

TEST(Calibrate, RecoversTheGeneratingDistributionsAndTheModelScores) {
  const fs::path dir = fraccol::test::fresh_test_dir("calibrate");
  SceneSet set = known_reactions(600);
  // Four unusable ones: already braking at the PoR, never braking, and a braking that the
  // closed-form profile does not describe (two).
  set.add("braking", "cut_in", [](double t) { return t < 1.0 ? 20.0 : 20.0 - (t - 1.0); });
  set.add("cruising", "cut_in", [](double) { return 20.0; });
  for (const char* id : {"pumping1", "pumping2"}) {
    set.add(id, "cut_in", [](double t) {
      return t <= 3.0 ? 20.0 : 20.0 - (t - 3.0) - 1.5 * std::sin(3.0 * (t - 3.0));
    });
  }
  set.write(dir);
  ASSERT_EQ(run_fraccol("calibrate --scenes " + (dir / "scenes.csv").string() + " --meta " +
                            (dir / "meta.csv").string() + " --out " + (dir / "model.yaml").string(),
                        dir),
            0)
      << slurp(dir / "stderr.txt");
  const auto report = nlohmann::json::parse(slurp(dir / "calibration.json"));
  EXPECT_EQ(report["counts"]["scenes"], 604);
  EXPECT_EQ(report["counts"]["onset"]["braking_at_por"], 1);
  EXPECT_EQ(report["counts"]["onset"]["not_reacted"], 1);
  EXPECT_EQ(report["counts"]["onset"]["poor_fit"], 2);
  EXPECT_EQ(report["counts"]["profile"]["usable"], 600);
  for (const auto& c : report["conflicts"]) {
    if (c["scene_id"] == "cruising") {
      EXPECT_DOUBLE_EQ(c["hrt_censored_at"].get<double>(), 8.0);
    }
    if (c["scene_id"] == "braking") {
      EXPECT_TRUE(c["hrt"].is_null());
    }
  }
  EXPECT_FALSE(report["inattentive"]["chosen"]);

  // The written model: the grids' means within 5 % and spreads within 15 % of the
  // generating truncated distributions'.
  const auto model = fraccol::risk::load_behaviour_model(dir / "model.yaml");
  const auto& grid =
      model.response(fraccol::risk::AgentType::kPassenger, fraccol::risk::ConflictGroup::kCutIn).grid;
  const struct {
    double fraccol::risk::Reaction::*field;
    std::pair<double, double> truth;
  } checks[] = {
      {&fraccol::risk::Reaction::timing, truncated_moments(kHrtMu, kHrtSigma, 0.3, 3.0, true)},
      {&fraccol::risk::Reaction::jerk, truncated_moments(kJerkMu, kJerkSigma, 4.0, 25.0, true)},
      {&fraccol::risk::Reaction::decel, truncated_moments(kDecelMu, kDecelSigma, 3.0, 9.5, false)},
  };
  for (const auto& c : checks) {
    const auto [mean, sd] = grid_moments(grid, c.field);
    EXPECT_NEAR(mean, c.truth.first, 0.05 * c.truth.first);
    EXPECT_NEAR(sd, c.truth.second, 0.15 * c.truth.second);
  }
  // Every number is tagged with its source. The cruising responder's HRT is censored at
  // 8 s, beyond every observed onset: it says nothing inside the clip and is left out.
  const std::string yaml = slurp(dir / "model.yaml");
  EXPECT_NE(yaml.find("      # [C] this data set: n 600, lnL"), std::string::npos) << yaml;
  for (const auto& f : report["fits"]) {
    if (f["group"] == "default" && f["parameter"] == "hrt") {
      EXPECT_EQ(f["candidates"][0]["censored_left_out"], 1) << f;
    }
  }
  // And the model scores.
  EXPECT_EQ(run_fraccol("score --scenes " + (dir / "scenes.csv").string() + " --meta " +
                            (dir / "meta.csv").string() + " --model " +
                            (dir / "model.yaml").string() + " --out " +
                            (dir / "results.csv").string(),
                        dir),
            0)
      << slurp(dir / "stderr.txt");
}

TEST(Calibrate, AGroupWithTooFewConflictsIsReportedNotFitted) {
  const fs::path dir = fraccol::test::fresh_test_dir("calibrate");
  SceneSet set = known_reactions(40);
  Draws d;
  for (int i = 0; i < 5; ++i) {
    const double hrt = d.truncated(kHrtMu, kHrtSigma, 0.3, 3.0, true);
    set.add(std::string("x").append(std::to_string(i)), "straight_crossing_path",
            [=](double t) { return profile_speed(t, 20.0, 2.0 + hrt, 10.0, 6.0); });
  }
  set.write(dir);
  ASSERT_EQ(run_fraccol("calibrate --scenes " + (dir / "scenes.csv").string() + " --meta " +
                            (dir / "meta.csv").string() + " --out " +
                            (dir / "m.yaml").string() + " --report " +
                            (dir / "r.json").string() + " --inattentive none",
                        dir),
            0)
      << slurp(dir / "stderr.txt");
  const auto report = nlohmann::json::parse(slurp(dir / "r.json"));
  int too_few = 0;
  for (const auto& f : report["fits"]) {
    if (f["group"] == "crossing") {
      EXPECT_EQ(f["status"].get<std::string>().rfind("too_few: 5 uncensored", 0), 0u) << f;
      ++too_few;
    }
  }
  EXPECT_EQ(too_few, 3);  // hrt, jerk, decel
  const std::string yaml = slurp(dir / "m.yaml");
  EXPECT_EQ(yaml.find("crossing:"), std::string::npos);
  EXPECT_NE(yaml.find("cut_in:"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "calibration.json"));
}

TEST(Calibrate, NoReactingRespondersIsBadInputAndWritesNothing) {
  const fs::path dir = fraccol::test::fresh_test_dir("calibrate");
  SceneSet set;
  for (int i = 0; i < 50; ++i) set.add(std::string("c").append(std::to_string(i)), "cut_in", [](double) { return 20.0; });
  set.write(dir);
  const std::string args = "calibrate --scenes " + (dir / "scenes.csv").string() + " --meta " +
                           (dir / "meta.csv").string() + " --out " + (dir / "m.yaml").string();
  EXPECT_EQ(run_fraccol(args, dir), 2);
  const std::string err = slurp(dir / "stderr.txt");
  EXPECT_NE(err.find("scenes.csv"), std::string::npos) << err;
  EXPECT_NE(err.find("not_reacted 50"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "m.yaml"));
  EXPECT_FALSE(fs::exists(dir / "calibration.json"));
}

// A parameter's marginal over a grid: value → summed weight.
std::map<double, double> marginal(const std::vector<fraccol::risk::Reaction>& grid,
                                  double fraccol::risk::Reaction::*field) {
  std::map<double, double> m;
  for (const fraccol::risk::Reaction& r : grid) m[r.*field] += r.weight;
  return m;
}

void expect_same_marginal(const std::map<double, double>& a, const std::map<double, double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (auto i = a.begin(), j = b.begin(); i != a.end(); ++i, ++j) {
    EXPECT_DOUBLE_EQ(i->first, j->first);
    EXPECT_NEAR(i->second, j->second, 1e-12);
  }
}

// --keep jerk --keep decel: the timing is fitted as without it, the braking magnitude is
// the literature model's (its own bins where its family has none: the truck's deceleration
// is N(4.7, 1.44) in 10 bins, the file's `bins: 10`), and the fits stay in the report.
TEST(Calibrate, KeepWritesTheLiteratureBrakingAndFitsTheTiming) {
  using fraccol::risk::Reaction;
  const fs::path dir = fraccol::test::fresh_test_dir("calibrate");
  known_reactions(40).write(dir);
  {
    std::string scenes = slurp(dir / "scenes.csv");
    for (std::size_t at; (at = scenes.find(",resp,passenger,")) != std::string::npos;) {
      scenes.replace(at, 16, ",resp,truck,");
    }
    std::ofstream(dir / "scenes.csv") << scenes;
  }
  const std::string in = "calibrate --scenes " + (dir / "scenes.csv").string() + " --meta " +
                         (dir / "meta.csv").string() + " --inattentive none --out ";
  ASSERT_EQ(run_fraccol(in + (dir / "fitted.yaml").string(), dir), 0) << slurp(dir / "stderr.txt");
  ASSERT_EQ(run_fraccol(in + (dir / "kept.yaml").string() + " --report " +
                            (dir / "kept.json").string() + " --keep jerk --keep decel",
                        dir),
            0)
      << slurp(dir / "stderr.txt");
  const auto truck = fraccol::risk::AgentType::kTruck;
  const auto group = fraccol::risk::ConflictGroup::kCutIn;
  const auto fitted_model = fraccol::risk::load_behaviour_model(dir / "fitted.yaml");
  const auto kept_model = fraccol::risk::load_behaviour_model(dir / "kept.yaml");
  const auto& fitted = fitted_model.response(truck, group).grid;
  const auto& kept = kept_model.response(truck, group).grid;
  const auto literature =
      fraccol::risk::parse_behaviour_model(fraccol::risk::default_model_yaml(), "default");
  const auto& lit = literature.response(truck, group).grid;
  expect_same_marginal(marginal(kept, &Reaction::timing), marginal(fitted, &Reaction::timing));
  expect_same_marginal(marginal(kept, &Reaction::jerk), marginal(lit, &Reaction::jerk));
  expect_same_marginal(marginal(kept, &Reaction::decel), marginal(lit, &Reaction::decel));
  EXPECT_EQ(marginal(kept, &Reaction::decel).size(), 10u);
  const std::string yaml = slurp(dir / "kept.yaml");
  EXPECT_NE(yaml.find("# [L] not fitted (--keep decel): the embedded literature model's "
                      "responders.truck.default.decel"),
            std::string::npos)
      << yaml;
  int reported = 0;
  const auto report = nlohmann::json::parse(slurp(dir / "kept.json"));
  for (const auto& f : report["fits"]) {
    if (f["parameter"] == "jerk" || f["parameter"] == "decel") {
      EXPECT_EQ(f["status"], "fitted") << f;
      EXPECT_TRUE(f.contains("written")) << f;
      ++reported;
    }
  }
  EXPECT_EQ(reported, 4);  // default and cut_in
}

TEST(Calibrate, BadArgumentsAndRowsExit2) {
  const fs::path dir = fraccol::test::fresh_test_dir("calibrate");
  known_reactions(40).write(dir);
  const std::string in = "calibrate --scenes " + (dir / "scenes.csv").string() + " --meta " +
                         (dir / "meta.csv").string();
  const auto expect_bad = [&](const std::string& args, const std::string& needle) {
    EXPECT_EQ(run_fraccol(in + " " + args, dir), 2) << args;
    EXPECT_NE(slurp(dir / "stderr.txt").find(needle), std::string::npos)
        << args << ": " << slurp(dir / "stderr.txt");
    EXPECT_FALSE(fs::exists(dir / "m.yaml"));
  };
  const std::string out = " --out " + (dir / "m.yaml").string();
  expect_bad("--family jerk=gamma" + out, "unknown family 'gamma'");
  expect_bad("--family speed=normal" + out, "unknown parameter 'speed'");
  expect_bad("--family jerk" + out, "not PARAM=FAMILY");
  expect_bad("--keep hrt" + out, "unknown parameter 'hrt' (allowed: jerk, decel)");
  expect_bad("--out " + (dir / "meta.csv").string(), "--out");
  // A meta row for a scene the scene file lacks: the meta file, its row, the field.
  std::ofstream(dir / "meta.csv", std::ios::app) << "ghost,init,resp,2,cut_in,none\n";
  expect_bad(out, "meta.csv:42");
}

}  // namespace
