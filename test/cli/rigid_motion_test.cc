// Rigid motions and rounding (issue 10): every shipped example scene, rotated by any angle,
// moved anywhere and written with 9 significant digits — about 10 µm of rounding at a few
// kilometres, far below any measurement — scores the same probabilities within 1e-6 and the
// same no-reaction and logged levels through `fraccol score`.
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_dir.h"

namespace {

namespace fs = std::filesystem;

const std::string kExamples = std::string(FRACCOL_SOURCE_DIR) + "/scenarios/examples/";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

std::string g9(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// The example scenes rotated by `angle` about the origin, shifted by (dx, dy), every number
// written with 9 significant digits; each position moved by Gaussian noise of `noise` metres
// per axis (seeded) when `noise` > 0.
std::string transformed_scenes(double angle, double dx, double dy, double noise = 0,
                               unsigned seed = 0) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0, noise > 0 ? noise : 1);
  const auto jitter = [&] { return noise > 0 ? gauss(rng) : 0.0; };
  std::istringstream in(slurp(kExamples + "scenes.csv"));
  std::string header, line;
  std::getline(in, header);
  const std::vector<std::string> names = split(header);
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < names.size(); ++i) col[names[i]] = i;
  std::ostringstream out;
  out << header << '\n';
  const double c = std::cos(angle), s = std::sin(angle);
  while (std::getline(in, line)) {
    std::vector<std::string> cells = split(line);
    const double x = std::stod(cells[col.at("x")]), y = std::stod(cells[col.at("y")]);
    cells[col.at("x")] = g9(c * x - s * y + dx + jitter());
    cells[col.at("y")] = g9(s * x + c * y + dy + jitter());
    cells[col.at("heading")] = g9(std::stod(cells[col.at("heading")]) + angle);
    for (const char* name : {"t", "speed", "length", "width"}) {
      cells[col.at(name)] = g9(std::stod(cells[col.at(name)]));
    }
    for (std::size_t i = 0; i < cells.size(); ++i) out << (i ? "," : "") << cells[i];
    out << '\n';
  }
  return out.str();
}

struct Row {
  std::vector<double> p;  // p_L0, p_L1, p_L2, p_none
  std::string nrm, logged, type, initiator;
  double por = 0;
};

std::map<std::string, Row> read_results(const fs::path& file) {
  std::istringstream in(slurp(file));
  std::string header, line;
  std::getline(in, header);
  const std::vector<std::string> names = split(header);
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < names.size(); ++i) col[names[i]] = i;
  std::map<std::string, Row> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    Row r;
    for (const char* name : {"p_L0", "p_L1", "p_L2", "p_none"}) {
      r.p.push_back(std::stod(cells[col.at(name)]));
    }
    r.nrm = cells[col.at("nrm_severity")];
    r.logged = cells[col.at("logged_severity")];
    r.type = cells[col.at("conflict_type")];
    r.initiator = cells[col.at("initiator")];
    r.por = std::stod(cells[col.at("por")]);
    rows[cells[col.at("scene_id")]] = r;
  }
  return rows;
}

class RigidMotion : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fraccol::test::fresh_test_dir("fraccol");  // its own: ctest runs the tests at once
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::map<std::string, Row> score(const std::string& scenes_text, const std::string& name,
                                   const std::string& meta = kExamples + "meta.csv") {
    const fs::path scenes = dir_ / (name + "_scenes.csv"), out = dir_ / (name + "_results.csv");
    std::ofstream(scenes, std::ios::binary) << scenes_text;
    const std::string cmd = std::string(FRACCOL_BINARY) + " score --scenes " + scenes.string() +
                            " --meta " + meta + " --out " + out.string() +
                            " >/dev/null 2>" + (dir_ / "stderr.txt").string();
    const int status = std::system(cmd.c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(dir_ / "stderr.txt");
    return read_results(out);
  }

  fs::path dir_;
};

TEST_F(RigidMotion, ExampleScenesScoreTheSameMovedRotatedAndRounded) {
  const std::map<std::string, Row> base = score(slurp(kExamples + "scenes.csv"), "base");
  ASSERT_EQ(base.size(), 6u);
  constexpr double kPi = std::numbers::pi;
  const struct {
    double angle, dx, dy;
  } motions[] = {{0, 0, 0},          {1e-3, 0, 0},           {kPi / 2, 0, 0},
                 {kPi, 1000, -2000}, {-kPi / 2, -3500, 800}, {0.7, 1234.5678, -987.6543},
                 {1.3, -4321.1, 55}, {2.5, 2718.28, 3141.59}, {-1.0, 0.123456789, -0.987654321},
                 {-2.2, -1500, -1500}, {0.3, 4999.9, 4999.9}, {3.0, -77.7, 4444.4}};
  for (const auto& m : motions) {
    SCOPED_TRACE("angle " + std::to_string(m.angle) + " shift " + std::to_string(m.dx) + ", " +
                 std::to_string(m.dy));
    const std::map<std::string, Row> moved = score(transformed_scenes(m.angle, m.dx, m.dy), "moved");
    ASSERT_EQ(moved.size(), base.size());
    for (const auto& [id, row] : base) {
      const Row& other = moved.at(id);
      for (std::size_t i = 0; i < row.p.size(); ++i) {
        EXPECT_NEAR(other.p[i], row.p[i], 1e-6) << id << " probability " << i;
      }
      EXPECT_EQ(other.nrm, row.nrm) << id;
      EXPECT_EQ(other.logged, row.logged) << id;
      EXPECT_EQ(other.type, row.type) << id;
      EXPECT_EQ(other.initiator, row.initiator) << id;
    }
  }
}

TEST_F(RigidMotion, ExampleScenesWithFiveCentimetresOfNoiseKeepTypeRolesPorAndScore) {
  // Measurement noise of 5 cm per axis on every position (README "Noisy logs"): every log is
  // smoothed (the warning says so); each scene keeps its type and initiator and its PoR
  // within two samples (0.2 s). With the clean scene's PoR given, its fractional collision
  // moves by at most 0.05 (read raw, over 8 seeds, the pedestrian's moved by 0.21). The
  // PoR itself is a cue crossing on the 0.1 s samples: where the clean one lies at a sample
  // boundary (the pedestrian's, 2.5 s) noise moves it by one sample, and this scene's
  // fractional collision by up to 0.17 with it.
  const std::map<std::string, Row> base = score(slurp(kExamples + "scenes.csv"), "base");
  const fs::path fixed_por = dir_ / "fixed_por_meta.csv";
  {
    std::ofstream meta(fixed_por);
    meta << "scene_id,initiator,responder,por,conflict_type,gt_severity\n";
    for (const auto& [id, row] : base) meta << id << ",,," << row.por << ",,\n";
  }
  for (unsigned seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const std::string scenes = transformed_scenes(0, 0, 0, 0.05, seed);
    const std::map<std::string, Row> noisy = score(scenes, "noisy");
    EXPECT_NE(slurp(dir_ / "stderr.txt").find("12 of 12 agents' logs have measurement noise"),
              std::string::npos)
        << slurp(dir_ / "stderr.txt");
    const std::map<std::string, Row> at_por = score(scenes, "noisy_at_por", fixed_por.string());
    for (const auto& [id, row] : base) {
      EXPECT_EQ(noisy.at(id).type, row.type) << id;
      EXPECT_EQ(noisy.at(id).initiator, row.initiator) << id;
      EXPECT_LE(std::abs(noisy.at(id).por - row.por), 0.2 + 1e-9) << id;
      const Row& other = at_por.at(id);
      EXPECT_NEAR(other.p[0] + other.p[1] + other.p[2], row.p[0] + row.p[1] + row.p[2], 0.05) << id;
    }
  }
}

}  // namespace
