#include "fraccol/risk/scene_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "fraccol/risk/csv.h"
#include "fraccol/risk/error.h"

#include "test_dir.h"

namespace fraccol::risk {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kHeader =
    "scene_id,agent_id,agent_type,t,x,y,heading,speed,length,width";
constexpr std::string_view kMetaHeader =
    "scene_id,initiator,responder,por,conflict_type,gt_severity";

// Writes `text` verbatim (binary, so CRLF survives) into a directory private to this test.
fs::path write_file(const std::string& name, const std::string& text) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() / (std::string("fraccol_scene_reader_") +
                                                    info->test_suite_name() + "_" + info->name());
  if (fs::create_directories(dir)) fraccol::test::remove_when_passed(dir);
  const fs::path path = dir / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// Header line then rows, LF-terminated.
std::string lines(std::string_view header, std::initializer_list<std::string_view> rows) {
  std::string out(header);
  out += '\n';
  for (std::string_view row : rows) (out += row) += '\n';
  return out;
}

std::vector<Scene> read_all(const fs::path& file) {
  SceneReader reader(file);
  std::vector<Scene> out;
  while (std::optional<Scene> scene = reader.next()) out.push_back(std::move(*scene));
  return out;
}

// Both scenes hold the same agents with the same samples.
void expect_same_scene(const Scene& a, const Scene& b) {
  EXPECT_EQ(b.id, a.id);
  ASSERT_EQ(b.agents.size(), a.agents.size());
  for (std::size_t k = 0; k < a.agents.size(); ++k) {
    const Trajectory& p = a.agents[k];
    const Trajectory& q = b.agents[k];
    EXPECT_EQ(q.id, p.id);
    EXPECT_EQ(q.type, p.type);
    EXPECT_EQ(q.length, p.length);
    EXPECT_EQ(q.width, p.width);
    EXPECT_EQ(q.mass, p.mass);
    ASSERT_EQ(q.samples.size(), p.samples.size());
    for (std::size_t i = 0; i < p.samples.size(); ++i) {
      const AgentState& u = p.samples[i];
      const AgentState& v = q.samples[i];
      EXPECT_TRUE(u.t == v.t && u.x == v.x && u.y == v.y && u.heading == v.heading &&
                  u.speed == v.speed)
          << "scene " << a.id << " agent " << p.id << " sample " << i;
    }
  }
}

template <typename Read>
InputError error_of(Read&& read) {
  try {
    read();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError";
  return InputError("", 0, "", "no error");
}

// The error names the file, the line and the field, and its message holds every phrase.
void expect_error(const InputError& e, const fs::path& file, std::size_t line,
                  const std::string& field, std::initializer_list<std::string_view> phrases) {
  const std::string what = e.what();
  EXPECT_EQ(e.file(), file.string()) << what;
  EXPECT_EQ(e.line(), line) << what;
  EXPECT_EQ(e.field(), field) << what;
  std::string where = file.string();
  if (line > 0) {
    where += ':';
    where += std::to_string(line);
  }
  where += ": ";
  EXPECT_EQ(what.rfind(where, 0), 0u) << what;
  if (!field.empty()) {
    EXPECT_NE(what.find("field '" + field + "'"), std::string::npos) << what;
  }
  for (std::string_view phrase : phrases) {
    EXPECT_NE(what.find(phrase), std::string::npos) << "missing '" << phrase << "' in: " << what;
  }
}

void expect_scene_error(std::string_view header, std::initializer_list<std::string_view> rows,
                        std::size_t line, const std::string& field,
                        std::initializer_list<std::string_view> phrases) {
  const fs::path file = write_file("SCENES.csv", lines(header, rows));
  expect_error(error_of([&] { read_all(file); }), file, line, field, phrases);
}

void expect_meta_error(std::string_view header, std::initializer_list<std::string_view> rows,
                       std::size_t line, const std::string& field,
                       std::initializer_list<std::string_view> phrases) {
  const fs::path file = write_file("META.csv", lines(header, rows));
  expect_error(error_of([&] { read_meta(file); }), file, line, field, phrases);
}

std::vector<double> times(const Trajectory& trajectory) {
  std::vector<double> out;
  for (const AgentState& s : trajectory.samples) out.push_back(s.t);
  return out;
}

// ---- positive cases ----

TEST(SceneReader, ParsesInterleavedRowsOfTwoScenes) {
  const fs::path file = write_file(
      "SCENES.csv",
      lines(std::string(kHeader) + ",mass",
            {"s1,ego,passenger,0,0,0,0,10,4.5,1.8,1500",
             "s1,ped,pedestrian,0,20,-3,1.5707963267948966,1.4,0.5,0.6,",
             "s1,ped,pedestrian,0.1,20,-2.86,1.5707963267948966,1.4,0.5,0.6,",
             "s1,ego,passenger,0.1,1,0,0,10,4.5,1.8,1500",
             "s1,ego,passenger,0.2,2,0.01,-0.05,9.5,4.5,1.8,1500",
             "s2,car,passenger,5,-1e2,3.25,3.14159,-2,4.2,1.7,",
             "s2,truck1,truck,5,0,0,0,8,12,2.5,1.2e4", "s2,truck1,truck,5.5,4,0,0,8,12,2.5,1.2e4",
             "s2,car,passenger,5.5,-101,3.25,3.14159,-2,4.2,1.7,"}));
  const std::vector<Scene> scenes = read_all(file);
  ASSERT_EQ(scenes.size(), 2u);

  const Scene& s1 = scenes[0];
  EXPECT_EQ(s1.id, "s1");
  EXPECT_EQ(s1.first_line, 2u);
  ASSERT_EQ(s1.agents.size(), 2u);
  const Trajectory& ego = s1.agents[0];
  const Trajectory& ped = s1.agents[1];
  EXPECT_EQ(ego.id, "ego");
  EXPECT_EQ(ego.type, AgentType::kPassenger);
  EXPECT_EQ(ego.length, 4.5);
  EXPECT_EQ(ego.width, 1.8);
  EXPECT_EQ(ego.mass, std::optional<double>(1500));
  EXPECT_EQ(times(ego), (std::vector<double>{0, 0.1, 0.2}));
  EXPECT_EQ(ego.samples[2].x, 2);
  EXPECT_EQ(ego.samples[2].y, 0.01);
  EXPECT_EQ(ego.samples[2].heading, -0.05);
  EXPECT_EQ(ego.samples[2].speed, 9.5);
  EXPECT_EQ(ped.id, "ped");
  EXPECT_EQ(ped.type, AgentType::kPedestrian);
  EXPECT_EQ(ped.mass, std::nullopt);
  EXPECT_EQ(times(ped), (std::vector<double>{0, 0.1}));
  EXPECT_EQ(ped.samples[1].y, -2.86);
  EXPECT_EQ(ped.samples[1].heading, 1.5707963267948966);

  const Scene& s2 = scenes[1];
  EXPECT_EQ(s2.id, "s2");
  EXPECT_EQ(s2.first_line, 7u);
  ASSERT_EQ(s2.agents.size(), 2u);
  EXPECT_EQ(s2.agents[0].id, "car");  // order of first appearance
  EXPECT_EQ(s2.agents[0].samples[0].x, -100);
  EXPECT_EQ(s2.agents[0].samples[1].x, -101);
  EXPECT_EQ(s2.agents[0].samples[0].speed, -2);
  EXPECT_EQ(s2.agents[1].id, "truck1");
  EXPECT_EQ(s2.agents[1].type, AgentType::kTruck);
  EXPECT_EQ(s2.agents[1].mass, std::optional<double>(12000));
  EXPECT_EQ(times(s2.agents[1]), (std::vector<double>{5, 5.5}));
}

TEST(SceneReader, LeavesMassUnsetWithoutMassColumn) {
  const fs::path file = write_file(
      "SCENES.csv", lines(kHeader, {"s,a,bus,0,0,0,0,5,12,2.5", "s,b,motorcycle,0,9,1,0,5,2,0.8"}));
  const std::vector<Scene> scenes = read_all(file);
  ASSERT_EQ(scenes.size(), 1u);
  ASSERT_EQ(scenes[0].agents.size(), 2u);
  EXPECT_EQ(scenes[0].agents[0].type, AgentType::kBus);
  EXPECT_EQ(scenes[0].agents[0].mass, std::nullopt);
  EXPECT_EQ(scenes[0].agents[1].type, AgentType::kMotorcycle);
  EXPECT_EQ(scenes[0].agents[1].mass, std::nullopt);
}

TEST(SceneReader, ReadsColumnsInAnyOrderTheSame) {
  const fs::path canonical = write_file(
      "canonical.csv",
      lines(std::string(kHeader) + ",mass",
            {"s,a,passenger,0,1,2,0.3,4,4.5,1.8,1400", "s,b,bicycle,0,5,6,0.7,8,1.8,0.6,90",
             "s,a,passenger,0.1,1.4,2,0.3,4,4.5,1.8,1400"}));
  const fs::path shuffled = write_file(
      "shuffled.csv",
      lines("width,mass,speed,heading,y,x,t,agent_type,agent_id,scene_id,length",
            {"1.8,1400,4,0.3,2,1,0,passenger,a,s,4.5", "0.6,90,8,0.7,6,5,0,bicycle,b,s,1.8",
             "1.8,1400,4,0.3,2,1.4,0.1,passenger,a,s,4.5"}));
  const std::vector<Scene> a = read_all(canonical);
  const std::vector<Scene> b = read_all(shuffled);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  ASSERT_EQ(b[0].agents.size(), 2u);
  expect_same_scene(a[0], b[0]);
  EXPECT_EQ(b[0].agents[1].type, AgentType::kBicycle);
  EXPECT_EQ(b[0].agents[1].samples[0].x, 5);
}

TEST(SceneReader, ReadsQuotedCellsCrlfBomAndBlankLines) {
  const std::string text = "\xEF\xBB\xBF" + std::string(kHeader) + "\r\n" +
                           "\r\n"
                           "\"s,1\",\"a \"\"x\"\"\",passenger,0,0,0,0,\"10\",4.5,1.8\r\n"
                           "\"s,1\",b,\"pedestrian\",0,5,5,0,1,0.5,0.5\r\n"
                           "\r\n"
                           "s2,c,truck,1,0,0,0,0,10,2.5\r\n"
                           "s2,d,truck,1,30,0,3.14,0,10,2.5";  // no final line end
  const fs::path file = write_file("SCENES.csv", text);
  const std::vector<Scene> scenes = read_all(file);
  ASSERT_EQ(scenes.size(), 2u);
  EXPECT_EQ(scenes[0].id, "s,1");
  EXPECT_EQ(scenes[0].first_line, 3u);  // header, blank line, then the first row
  EXPECT_EQ(scenes[0].agents[0].id, "a \"x\"");
  EXPECT_EQ(scenes[0].agents[0].samples[0].speed, 10);
  EXPECT_EQ(scenes[0].agents[0].width, 1.8);  // no '\r' left on the last cell
  EXPECT_EQ(scenes[0].agents[1].type, AgentType::kPedestrian);
  EXPECT_EQ(scenes[1].id, "s2");
  EXPECT_EQ(scenes[1].first_line, 6u);
  EXPECT_EQ(scenes[1].agents[1].samples[0].heading, 3.14);
}

// The reader splits eight bytes at a time: commas and quotes must be found at every offset
// within a word and in the line's tail, whether the ids are plain or quoted.
TEST(SceneReader, SplitsCellsWhereverTheirCommasAndQuotesFall) {
  for (std::size_t n = 1; n <= 20; ++n) {
    for (const bool quoted : {false, true}) {
      const std::string id(n, 'q');
      const std::string cell = quoted ? "\"" + id + "\"" : id;
      const std::string agent(21 - n, 'b');
      const std::string width = n > 1 ? "2." + std::string(n - 1, '0') : "2";  // 2 as n bytes
      const std::string text = std::string(kHeader) + "\n" + cell +
                               ",a,passenger,0,1.5,0,0,1,4,2\n" + cell + "," + agent +
                               ",passenger,0,-2.25,0,0,1,4," + width + "\n";
      const std::vector<Scene> scenes = read_all(write_file("SCENES.csv", text));
      ASSERT_EQ(scenes.size(), 1u) << n;
      EXPECT_EQ(scenes[0].id, id) << n << quoted;
      EXPECT_EQ(scenes[0].agents[0].samples[0].x, 1.5) << n << quoted;
      EXPECT_EQ(scenes[0].agents[1].id, agent) << n << quoted;
      EXPECT_EQ(scenes[0].agents[1].samples[0].x, -2.25) << n << quoted;
      EXPECT_EQ(scenes[0].agents[1].width, 2.0) << n << quoted;
    }
  }
}

TEST(SceneReader, CountsPhysicalLinesInsideQuotedLineBreaks) {
  // The quoted agent id spans lines 2-3, so the bad row after it is on line 5.
  expect_scene_error(kHeader,
                     {"s,\"two\nlines\",passenger,0,0,0,0,1,4,2", "s,b,passenger,0,9,0,0,1,4,2",
                      "s,b,passenger,oops,9,0,0,1,4,2"},
                     5, "t", {"value 'oops' is not a number"});
}

TEST(SceneReader, StreamsTwentyThousandScenes) {
  constexpr int kScenes = 20000;
  std::string text = std::string(kHeader) + "\n";
  for (int i = 0; i < kScenes; ++i) {
    const std::string id = "scene" + std::to_string(i);
    const std::string a0 = id + ",a,passenger,0," + std::to_string(i) + ",0,0,1,4.5,1.8\n";
    const std::string a1 = id + ",a,passenger,0.1," + std::to_string(i) + ",0,0,1,4.5,1.8\n";
    const std::string y = std::to_string(2 * i) + ".5";
    const std::string b0 = id + ",b,bicycle,0,0," + y + ",0,1,1.8,0.6\n";
    const std::string b1 = id + ",b,bicycle,0.1,0," + y + ",0,1,1.8,0.6\n";
    // Odd scenes list agent b first, and interleave the rows.
    text += (i % 2 == 1) ? b0 + a0 + b1 + a1 : a0 + b0 + a1 + b1;
  }
  const fs::path file = write_file("SCENES.csv", text);

  SceneReader reader(file);
  int count = 0;
  double sum_x = 0;  // agent a: x = i on both samples
  double sum_y = 0;  // agent b: y = 2i + 0.5 on both samples
  bool order_ok = true;
  while (std::optional<Scene> scene = reader.next()) {
    const bool b_first = count % 2 == 1;
    const Trajectory& a = scene->agents[b_first ? 1 : 0];
    const Trajectory& b = scene->agents[b_first ? 0 : 1];
    order_ok = order_ok && a.id == "a" && b.id == "b" && a.samples.size() == 2 &&
               b.samples.size() == 2 && scene->id == "scene" + std::to_string(count);
    for (const AgentState& s : a.samples) sum_x += s.x;
    for (const AgentState& s : b.samples) sum_y += s.y;
    ++count;
  }
  EXPECT_EQ(count, kScenes);
  EXPECT_TRUE(order_ok);
  // Σ_i 2i = N(N−1) and Σ_i 2(2i + 0.5) = 2N(N−1) + N; exact in double at this size.
  const double n = kScenes;
  EXPECT_EQ(sum_x, n * (n - 1));
  EXPECT_EQ(sum_y, 2 * n * (n - 1) + n);
  EXPECT_EQ(reader.next(), std::nullopt);  // stays at end of file
  fs::remove(file);
}

// ---- header errors ----

TEST(SceneReader, RejectsMissingColumn) {
  expect_scene_error("scene_id,agent_id,agent_type,t,x,y,heading,length,width", {}, 1, "speed",
                     {"required column 'speed' is missing"});
}

TEST(SceneReader, RejectsUnknownColumn) {
  expect_scene_error(
      std::string(kHeader) + ",colour", {}, 1, "colour",
      {"unknown column 'colour'", "known columns: scene_id, agent_id", "mass (optional)"});
}

TEST(SceneReader, MisspeltColumnSuggestsTheNearest) {
  expect_scene_error(std::string(kHeader) + ",mas", {}, 1, "mas",
                     {"unknown column 'mas'", "; did you mean 'mass'?"});
}

TEST(SceneReader, RejectsDuplicatedColumn) {
  expect_scene_error(std::string(kHeader) + ",x", {}, 1, "x",
                     {"column 'x' appears twice", "header cells 5 and 11"});
}

TEST(SceneReader, RejectsEmptyFileAsNoScenes) {
  const fs::path file = write_file("SCENES.csv", "");
  expect_error(error_of([&] { SceneReader reader(file); }), file, 0, "", {"empty", "no scenes"});
}

TEST(SceneReader, RejectsHeaderWithoutRowsAsNoScenes) {
  expect_scene_error(kHeader, {}, 1, "", {"no data rows", "no scenes"});
}

TEST(SceneReader, RejectsMissingFile) {
  const fs::path file = fs::temp_directory_path() / "fraccol_no_such_dir" / "SCENES.csv";
  expect_error(error_of([&] { SceneReader reader(file); }), file, 0, "", {"cannot open"});
}

// ---- row shape and cell errors ----

TEST(SceneReader, RejectsRowWithFewerCellsThanHeader) {
  expect_scene_error(kHeader, {"s,a,passenger,0,0,0,0,1,4", "s,b,passenger,0,9,0,0,1,4,2"}, 2,
                     "width", {"row has 9 cells but the header has 10 columns"});
}

TEST(SceneReader, RejectsRowWithMoreCellsThanHeader) {
  expect_scene_error(kHeader, {"s,a,passenger,0,0,0,0,1,4,2", "s,b,passenger,0,9,0,0,1,4,2,7"}, 3,
                     "", {"row has 11 cells but the header has 10 columns", "extra cell is '7'"});
}

TEST(SceneReader, RejectsNonNumericCell) {
  expect_scene_error(kHeader, {"s,a,passenger,0,abc,0,0,1,4,2"}, 2, "x",
                     {"value 'abc' is not a number"});
}

TEST(SceneReader, RejectsNumberWithTrailingJunk) {
  expect_scene_error(kHeader, {"s,a,passenger,0,0,1.5m,0,1,4,2"}, 2, "y",
                     {"value '1.5m' is not a number"});
}

TEST(SceneReader, RejectsEmptyNumericCell) {
  expect_scene_error(kHeader, {"s,a,passenger,0,0,0,0,,4,2"}, 2, "speed", {"value is empty"});
}

TEST(SceneReader, RejectsNan) {
  expect_scene_error(kHeader, {"s,a,passenger,0,0,0,nan,1,4,2"}, 2, "heading",
                     {"value 'nan' is not a finite number"});
}

TEST(SceneReader, RejectsInfinity) {
  expect_scene_error(kHeader, {"s,a,passenger,-inf,0,0,0,1,4,2"}, 2, "t",
                     {"value '-inf' is not a finite number"});
}

TEST(SceneReader, RejectsOutOfRangeNumber) {
  expect_scene_error(kHeader, {"s,a,passenger,0,1e999,0,0,1,4,2"}, 2, "x", {"out of range"});
}

TEST(SceneReader, RejectsEmptySceneId) {
  expect_scene_error(kHeader, {",a,passenger,0,0,0,0,1,4,2"}, 2, "scene_id", {"cell is empty"});
}

TEST(SceneReader, RejectsEmptyAgentId) {
  expect_scene_error(kHeader, {"s,,passenger,0,0,0,0,1,4,2"}, 2, "agent_id", {"cell is empty"});
}

TEST(SceneReader, RejectsUnknownAgentTypeListingAllowed) {
  expect_scene_error(kHeader, {"s,a,car,0,0,0,0,1,4,2"}, 2, "agent_type",
                     {"unknown agent type 'car'",
                      "allowed: passenger, truck, bus, motorcycle, bicycle, pedestrian"});
}

TEST(SceneReader, MisspeltAgentTypeAndColumnSuggestTheNearest) {
  expect_scene_error(kHeader, {"s,a,pasenger,0,0,0,0,1,4,2"}, 2, "agent_type",
                     {"unknown agent type 'pasenger'", "; did you mean 'passenger'?"});
}

TEST(SceneReader, RejectsZeroLength) {
  expect_scene_error(kHeader, {"s,a,passenger,0,0,0,0,1,0,2"}, 2, "length", {"must be in [0.1, 50] m, got 0"});
}

TEST(SceneReader, RejectsNegativeWidth) {
  expect_scene_error(kHeader, {"s,a,passenger,0,0,0,0,1,4,-1.8"}, 2, "width",
                     {"must be in [0.1, 10] m, got -1.8"});
}

TEST(SceneReader, RejectsZeroMass) {
  expect_scene_error(std::string(kHeader) + ",mass", {"s,a,passenger,0,0,0,0,1,4,2,0"}, 2, "mass",
                     {"must be in [1, 100000] kg, got 0"});
}

TEST(SceneReader, RejectsNegativeMass) {
  expect_scene_error(std::string(kHeader) + ",mass", {"s,a,passenger,0,0,0,0,1,4,2,-1500"}, 2,
                     "mass", {"must be in [1, 100000] kg, got -1500"});
}

// Finite numbers that no road user has (issue: 1e300 kg gave a NaN injury risk and an L2
// for a 10 m/s crash): each physical column is bounded (plausible.h), the field named.
TEST(SceneReader, RejectsImplausibleMass) {
  expect_scene_error(std::string(kHeader) + ",mass", {"s,a,passenger,0,0,0,0,1,4,2,1e300"}, 2,
                     "mass", {"must be in [1, 100000] kg, got 1e+300"});
}

TEST(SceneReader, RejectsImplausibleSpeed) {
  expect_scene_error(kHeader, {"s,a,passenger,0,0,0,0,1e200,4,2"}, 2, "speed",
                     {"must be in [-100, 100] m/s, got 1e+200"});
}

TEST(SceneReader, RejectsImplausibleLength) {
  expect_scene_error(kHeader, {"s,a,passenger,0,0,0,0,1,1e308,2"}, 2, "length",
                     {"must be in [0.1, 50] m, got 1e+308"});
}

TEST(SceneReader, RejectsImplausiblePosition) {
  expect_scene_error(kHeader, {"s,a,passenger,0,1e300,0,0,1,4,2"}, 2, "x",
                     {"must be in [-1e+08, 1e+08] m, got 1e+300"});
}

TEST(SceneReader, RejectsImplausibleTime) {
  expect_scene_error(kHeader, {"s,a,passenger,1e300,0,0,0,1,4,2"}, 2, "t",
                     {"must be in [-1e+07, 1e+07] s, got 1e+300"});
}

// The reader's own path for plain decimals must give exactly what std::from_chars gives, on
// every shape of cell: signs, leading zeros, 1-32 digits, 0-24 fraction digits (those past
// its limits go to from_chars), and integers; in mid-line (eight bytes read at a time) and
// as the line's last cell (the bytes left one at a time).
TEST(SceneReader, ReadsEveryDecimalAsFromCharsDoes) {
  std::mt19937_64 rng(14);
  std::vector<std::string> cells;
  for (int i = 0; i < 20000; ++i) {
    const int int_digits = static_cast<int>(rng() % 9);  // |x| < 1e8 (plausible positions)
    const int frac_digits = static_cast<int>(rng() % 25);
    std::string cell = rng() % 2 ? "-" : "";
    for (int d = 0; d < std::max(int_digits, 1); ++d) cell += static_cast<char>('0' + rng() % 10);
    if (frac_digits > 0) {
      cell += '.';
      for (int d = 0; d < frac_digits; ++d) cell += static_cast<char>('0' + rng() % 10);
    }
    cells.push_back(cell);
  }
  for (const bool last : {false, true}) {
    std::string text = last ? "scene_id,agent_id,agent_type,t,y,heading,speed,length,width,x\n"
                            : std::string(kHeader) + "\n";
    for (std::size_t i = 0; i < cells.size(); ++i) {
      text += "s,a,passenger," + std::to_string(i) +
              (last ? ",0,0,0,4,2," + cells[i] : "," + cells[i] + ",0,0,0,4,2") + "\n";
    }
    text += last ? "s,b,passenger,0,0,0,0,4,2,0\n" : "s,b,passenger,0,0,0,0,0,4,2\n";
    const std::vector<Scene> scenes = read_all(write_file("SCENES.csv", text));
    ASSERT_EQ(scenes.size(), 1u);
    const std::vector<AgentState>& samples = scenes[0].agents[0].samples;
    ASSERT_EQ(samples.size(), cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
      double expected = 0;
      std::from_chars(cells[i].data(), cells[i].data() + cells[i].size(), expected);
      ASSERT_EQ(std::bit_cast<std::uint64_t>(samples[i].x), std::bit_cast<std::uint64_t>(expected))
          << cells[i] << (last ? " (last cell)" : "");
    }
  }
}

// csv::plain_decimal against its contract, on every shape of text and every distance to the
// end of what it may read (its fast path loads whole words, so a number near the end takes
// the other path): it reads the longest -?d+(.d+)? at the start exactly when that has at
// most 19 digits forming an integer m <= 2^53, returning its end and from_chars's value for
// it bit for bit; nullptr otherwise. Random texts (0-24 integer digits, 0-26 fraction
// digits, a sign, leading zeros, a point without digits, something after the number) and
// the edges: 2^53 and 2^53 + 1, 19 and 20 digits, 7 and 8 integer digits, 7, 8, 15, 16 and
// 22 fraction digits, zeros with a sign.
TEST(PlainDecimal, ReadsExactlyWhatItsContractSaysAsFromCharsDoes) {
  // The contract, from the text alone: the end of the plain decimal at the start of `text`
  // and its m, or nullopt when there is none or it is past the limits.
  const auto expected_end = [](std::string_view text) -> std::optional<std::size_t> {
    std::size_t i = text.starts_with('-') ? 1 : 0;
    std::uint64_t m = 0;  // of the first 19 digits: more are refused by count
    std::size_t count = 0;
    const auto digits = [&] {
      const std::size_t from = i;
      for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i) {
        if (++count <= 19) m = m * 10 + static_cast<std::uint64_t>(text[i] - '0');
      }
      return i - from;
    };
    if (digits() == 0) return std::nullopt;
    if (i < text.size() && text[i] == '.') {
      ++i;
      if (digits() == 0) return std::nullopt;
    }
    if (count > 19 || m > (std::uint64_t{1} << 53)) return std::nullopt;
    return i;
  };
  std::vector<std::string> numbers = {
      "0", "-0", "0.0", "-0.0", "00.000", "1", "-1", "1.", "-.5", ".5", "-", "", "+1", "1e5",
      "1.5e3", "9007199254740992", "9007199254740993", "900719925474099.2",
      "90071992547409.93", "1234567890123456789", "12345678901234567890",
      "1.234567890123456789", "0.0000000000000000001", "0.00000000000000000001",
      "1234567.5", "12345678.5", "1.1234567", "1.12345678", "1.123456789012345",
      "1.1234567890123456", "0.0000000000000000000001", "0.00000000000000000000001",
      "523.307634867", "-111.570438381", "0.955308188", "15.175113915", "4.5", "9.94",
      "1x", "1.x", "1..5", "1.5.5", "--1", "1,5", "1\"5"};
  std::mt19937_64 rng(1414);
  for (int i = 0; i < 30000; ++i) {
    std::string text = rng() % 2 ? "-" : "";
    const int int_digits = static_cast<int>(rng() % 25);
    const int frac_digits = static_cast<int>(rng() % 27);
    const bool zeros = rng() % 4 == 0;  // leading zeros, or a zero m
    for (int d = 0; d < int_digits; ++d) text += static_cast<char>('0' + (zeros ? 0 : rng() % 10));
    if (frac_digits > 0 || rng() % 8 == 0) text += '.';
    for (int d = 0; d < frac_digits; ++d) text += static_cast<char>('0' + rng() % 10);
    numbers.push_back(text);
  }
  const std::vector<std::string> afters = {"", ",", ",1.5,2", "e3", ".", "\"", "0123456789.0123456789"};
  std::size_t accepted = 0;
  for (const std::string& number : numbers) {
    for (const std::string& after : afters) {
      // The number then `after`, cut at every length from the number's end to 24 bytes past.
      const std::string whole = number + after + std::string(24, ',');
      for (std::size_t size = number.size(); size <= number.size() + 24; ++size) {
        // In a buffer of exactly its size, so that a read past its end is one (memcheck).
        const std::unique_ptr<char[]> exact = std::make_unique_for_overwrite<char[]>(size);
        std::copy_n(whole.data(), size, exact.get());
        const std::string_view text(exact.get(), size);
        double value = -1;
        const char* const stop = csv::plain_decimal(text.data(), text.data() + text.size(), value);
        const std::optional<std::size_t> end = expected_end(text);
        ASSERT_EQ(stop != nullptr, end.has_value()) << "'" << text << "'";
        if (!stop) continue;
        ++accepted;
        ASSERT_EQ(static_cast<std::size_t>(stop - text.data()), *end) << "'" << text << "'";
        double from = 0;
        const auto [ptr, ec] = std::from_chars(text.data(), stop, from);
        ASSERT_TRUE(ec == std::errc() && ptr == stop) << "'" << text << "'";
        ASSERT_EQ(std::bit_cast<std::uint64_t>(value), std::bit_cast<std::uint64_t>(from))
            << "'" << text << "'";
      }
    }
  }
  EXPECT_GT(accepted, numbers.size() * 10);  // most texts are plain decimals within the limits
}

// A row's cells that repeat the previous row's text keep its values unread (the reader's
// own path); reading each cell quoted (RFC 4180's path, which reads every cell) must give
// the same scenes, whichever cells repeat: ids, types, every number, an empty mass. The
// file (about 3 MB) is longer than the reader's buffer, which it moves to read on: the line
// before is then read anew, not viewed where it was.
TEST(SceneReader, ReadsRepeatedCellsAsIfEachWereReadAnew) {
  std::mt19937_64 rng(15);
  const auto pick = [&](std::initializer_list<const char*> values) {
    return std::string(*(values.begin() + static_cast<std::ptrdiff_t>(rng() % values.size())));
  };
  std::vector<std::vector<std::string>> rows;
  constexpr int kScenes = 1500;
  for (int scene = 0; scene < kScenes; ++scene) {
    for (const char* agent : {"a", "bb"}) {
      std::vector<std::string> row = {std::to_string(scene), agent, pick({"passenger", "bus"}),
                                      "", "1.5", "-2", "0.25", "3", pick({"4", "4.5"}), "2", ""};
      for (int t = 0; t < 30; ++t) {
        row[3] = std::to_string(t);
        row[3].append(pick({"", ".5"}));
        for (std::size_t c : {4u, 5u, 6u, 7u}) {  // x, y, heading, speed: repeat or change
          if (rng() % 2) row[c] = pick({"1.5", "15", "1.25", "-2", "-20.125", "0.25", "0", "3"});
        }
        if (t == 0) row[10] = pick({"", "1500", "1500.5"});
        rows.push_back(row);
      }
    }
  }
  std::string plain = std::string(kHeader) + ",mass\n";
  std::string quoted = plain;
  for (const std::vector<std::string>& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c) {
        plain += ',';
        quoted += ',';
      }
      plain += row[c];
      quoted.append(1, '"').append(row[c]).append(1, '"');
    }
    plain += "\n";
    quoted += "\n";
  }
  const std::vector<Scene> a = read_all(write_file("plain.csv", plain));
  const std::vector<Scene> b = read_all(write_file("quoted.csv", quoted));
  ASSERT_EQ(a.size(), std::size_t{kScenes});
  ASSERT_GT(plain.size(), std::size_t{3} << 20);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].first_line, b[i].first_line);
    expect_same_scene(a[i], b[i]);
  }
}

// The line before, which a row is compared with, is viewed where the reader read it only
// while its buffer has not moved. Rows of one length (128 KiB and a little) move it every
// eight rows or so, and after a move the bytes where the line before was hold a later row
// whole: with x, heading and speed cycling through 8, 6 and 7 values, one of them is then
// that later row's and this row's but not the row before's, and must still be read.
TEST(SceneReader, ReadsEachRowAnewAfterTheReaderMovesItsBuffer) {
  const std::string id(std::size_t{1} << 17, 'a');
  std::string text = std::string(kHeader) + "\n";
  constexpr int kRows = 100;
  const auto cycle = [](int i, int n) { return std::to_string(i % n); };
  for (int i = 0; i < kRows; ++i) {
    text += "s," + id + ",passenger," + std::to_string(100 + i) + "," + cycle(i, 8) + ",2," +
            cycle(i, 6) + "," + cycle(i, 7) + ",4,2\n";
  }
  text += "s,b,passenger,0,0,0,0,0,4,2\n";
  const std::vector<Scene> scenes = read_all(write_file("SCENES.csv", text));
  ASSERT_EQ(scenes.size(), 1u);
  const std::vector<AgentState>& samples = scenes[0].agents[0].samples;
  ASSERT_EQ(samples.size(), std::size_t{kRows});
  for (int i = 0; i < kRows; ++i) {
    const AgentState& s = samples[static_cast<std::size_t>(i)];
    EXPECT_EQ(s.t, 100 + i);
    EXPECT_EQ(s.x, i % 8) << "row " << i;
    EXPECT_EQ(s.heading, i % 6) << "row " << i;
    EXPECT_EQ(s.speed, i % 7) << "row " << i;
  }
}

// Bounded memory on any input: a file without line ends, or a record of very many cells,
// is an error, not a string that grows until memory runs out (`--scenes /dev/zero`).
TEST(SceneReader, RejectsALineLongerThanOneMebibyte) {
  const fs::path file = write_file("SCENES.csv", std::string(kHeader) + "\n" +
                                                     std::string((1 << 20) + 10, '\0'));
  expect_error(error_of([&] { read_all(file); }), file, 2, "", {"line longer than 1048576 bytes"});
}

// The reader takes its input in blocks of 64 KiB; a line may run across several.
TEST(SceneReader, ReadsALineLongerThanTheBlocksItIsReadIn) {
  const std::string id(300000, 'x');
  const std::vector<Scene> scenes = read_all(write_file(
      "SCENES.csv",
      lines(kHeader, {id + ",a,passenger,0,0,0,0,1,4,2", id + ",b,bus,0,9,0,0,1,12,2.5"})));
  ASSERT_EQ(scenes.size(), 1u);
  EXPECT_EQ(scenes[0].id, id);
  EXPECT_EQ(scenes[0].agents[1].type, AgentType::kBus);
}

TEST(SceneReader, ReadsDevZeroToAnErrorInBoundedMemory) {
  expect_error(error_of([&] { read_all("/dev/zero"); }), "/dev/zero", 1, "",
               {"line longer than 1048576 bytes"});
}

TEST(SceneReader, RejectsARecordOfMoreThan256Cells) {
  expect_scene_error(kHeader, {std::string(300, ',')}, 2, "", {"more than 256 cells in one record"});
}

TEST(SceneReader, RejectsUnterminatedQuote) {
  expect_scene_error(kHeader, {"s,a,passenger,0,0,0,0,1,4,2", "s,\"b,passenger,0,9,0,0,1,4,2"}, 3,
                     "", {"quoted cell 2 has no closing quote"});
}

TEST(SceneReader, RejectsTextAfterClosingQuote) {
  expect_scene_error(kHeader, {"s,\"a\"x,passenger,0,0,0,0,1,4,2"}, 2, "",
                     {"cell 2: unexpected text after a closing quote"});
}

// ---- per-agent consistency ----

TEST(SceneReader, RejectsTimeGoingBackForAnAgent) {
  expect_scene_error(
      kHeader,
      {"s,a,passenger,0.5,0,0,0,1,4,2", "s,b,passenger,0,9,0,0,1,4,2",
       "s,a,passenger,0.25,0,0,0,1,4,2"},
      4, "t", {"agent 'a'", "time 0.25 is not after the agent's previous time 0.5", "on line 2"});
}

TEST(SceneReader, RejectsDuplicateTimeForAnAgent) {
  expect_scene_error(kHeader,
                     {"s,a,passenger,0.1,0,0,0,1,4,2", "s,b,passenger,0.1,9,0,0,1,4,2",
                      "s,b,passenger,0.1,9,1,0,1,4,2"},
                     4, "t", {"agent 'b'", "duplicate time 0.1, already given on line 3"});
}

TEST(SceneReader, RejectsLengthChangingWithinAgent) {
  expect_scene_error(kHeader,
                     {"s,a,passenger,0,0,0,0,1,4.5,2", "s,a,passenger,1,0,0,0,1,4.6,2",
                      "s,b,passenger,0,9,0,0,1,4,2"},
                     3, "length", {"agent 'a'", "length 4.6 differs from 4.5 given on line 2"});
}

// After rows that repeat an agent's cells (read as the previous row's, unread), a change is
// still seen, and so is a quote in a cell read anew.
TEST(SceneReader, RejectsLengthChangingAfterRowsThatRepeatIt) {
  expect_scene_error(kHeader,
                     {"s,a,passenger,0,0,0,0,1,4.5,2", "s,a,passenger,1,0,0,0,1,4.5,2",
                      "s,a,passenger,2,0,0,0,1,4.5,2", "s,a,passenger,3,0,0,0,1,4.6,2",
                      "s,b,passenger,0,9,0,0,1,4,2"},
                     5, "length", {"agent 'a'", "length 4.6 differs from 4.5 given on line 2"});
}

TEST(SceneReader, RejectsAQuoteInsideACellAfterPlainRows) {
  for (const char* row : {"s,a\"x,passenger,2,0,0,0,1,4,2", "s,a,passenger,2,0,0\",0,1,4,2",
                          "s,a,passenger,2,0,0,0\",1,4,2"}) {
    expect_scene_error(kHeader,
                       {"s,a,passenger,0,0,0,0,1,4,2", "s,a,passenger,1,0,0,0,1,4,2", row,
                        "s,b,passenger,0,9,0,0,1,4,2"},
                       4, "", {"stray quote inside an unquoted cell"});
  }
}

TEST(SceneReader, RejectsWidthChangingWithinAgent) {
  expect_scene_error(kHeader,
                     {"s,a,passenger,0,0,0,0,1,4,2", "s,a,passenger,1,0,0,0,1,4,1.9",
                      "s,b,passenger,0,9,0,0,1,4,2"},
                     3, "width", {"width 1.9 differs from 2 given on line 2"});
}

TEST(SceneReader, RejectsTypeChangingWithinAgent) {
  expect_scene_error(
      kHeader,
      {"s,a,passenger,0,0,0,0,1,4,2", "s,b,passenger,0,9,0,0,1,4,2", "s,a,truck,1,0,0,0,1,4,2"}, 4,
      "agent_type", {"type 'truck' differs from 'passenger' given on line 2"});
}

TEST(SceneReader, RejectsMassChangingWithinAgent) {
  expect_scene_error(std::string(kHeader) + ",mass",
                     {"s,a,passenger,0,0,0,0,1,4,2,1500", "s,a,passenger,1,0,0,0,1,4,2,",
                      "s,b,passenger,0,9,0,0,1,4,2,"},
                     3, "mass", {"mass (empty cell) differs from 1500 given on line 2"});
}

// ---- scene-level errors ----

TEST(SceneReader, RejectsSceneWithThreeAgentsAtItsFirstLine) {
  expect_scene_error(kHeader,
                     {"s,a,passenger,0,0,0,0,1,4,2", "s,b,passenger,0,9,0,0,1,4,2",
                      "s,c,passenger,0,19,0,0,1,4,2"},
                     2, "agent_id",
                     {"scene 's' has 3 agents ('a', 'b', 'c')", "exactly two are required"});
}

TEST(SceneReader, RejectsSceneWithOneAgentAfterAGoodScene) {
  const fs::path file =
      write_file("SCENES.csv",
                 lines(kHeader, {"s1,a,passenger,0,0,0,0,1,4,2", "s1,b,passenger,0,9,0,0,1,4,2",
                                 "s2,a,passenger,0,0,0,0,1,4,2", "s2,a,passenger,1,1,0,0,1,4,2"}));
  SceneReader reader(file);
  const std::optional<Scene> first = reader.next();
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->id, "s1");
  expect_error(error_of([&] { reader.next(); }), file, 4, "agent_id",
               {"scene 's2' has 1 agent ('a')"});
}

TEST(SceneReader, RejectsSceneIdReappearingAfterAnotherScene) {
  expect_scene_error(kHeader,
                     {"s1,a,passenger,0,0,0,0,1,4,2", "s1,b,passenger,0,9,0,0,1,4,2",
                      "s2,a,passenger,0,0,0,0,1,4,2", "s2,b,passenger,0,9,0,0,1,4,2",
                      "s1,a,passenger,1,0,0,0,1,4,2", "s1,b,passenger,1,9,0,0,1,4,2"},
                     6, "scene_id",
                     {"scene 's1' reappears after another scene", "first block started on line 2"});
}

// ---- META.csv ----

TEST(ReadMeta, ParsesValuesAndEmptyCellsInAnyColumnOrder) {
  const fs::path file = write_file(
      "META.csv",
      lines("gt_severity,conflict_type,por,responder,initiator,scene_id",
            {"L1,cut_in,2.5,ego,npc,s1", ",,,,,s2", "none,straight_crossing_path,,b,,\"s,3\""}));
  const std::map<std::string, SceneMeta> meta = read_meta(file);
  ASSERT_EQ(meta.size(), 3u);
  const SceneMeta& s1 = meta.at("s1");
  EXPECT_EQ(s1.initiator, std::optional<std::string>("npc"));
  EXPECT_EQ(s1.responder, std::optional<std::string>("ego"));
  EXPECT_EQ(s1.por, std::optional<double>(2.5));
  EXPECT_EQ(s1.conflict_type, std::optional<ConflictType>(ConflictType::kCutIn));
  EXPECT_EQ(s1.gt_severity, std::optional<Level>(Level::kL1));
  EXPECT_EQ(s1.line, 2u);
  const SceneMeta& s2 = meta.at("s2");
  EXPECT_EQ(s2.initiator, std::nullopt);
  EXPECT_EQ(s2.responder, std::nullopt);
  EXPECT_EQ(s2.por, std::nullopt);
  EXPECT_EQ(s2.conflict_type, std::nullopt);
  EXPECT_EQ(s2.gt_severity, std::nullopt);
  EXPECT_EQ(s2.line, 3u);
  const SceneMeta& s3 = meta.at("s,3");
  EXPECT_EQ(s3.responder, std::optional<std::string>("b"));
  EXPECT_EQ(s3.conflict_type, std::optional<ConflictType>(ConflictType::kStraightCrossingPath));
  EXPECT_EQ(s3.gt_severity, std::optional<Level>(Level::kNone));
}

TEST(ReadMeta, ReadsEachAgentsRoadContextWhereGiven) {
  const std::string header = std::string(kMetaHeader) +
                             ",link_dir_1,link_state_1,crossing_1,link_dir_2,link_state_2,crossing_2";
  const fs::path file =
      write_file("META.csv", lines(header, {"s1,,,,,,l,g,0,,G,1", "s2,,,,,,,,,,,", "s3,,,,,,s,,,,,"}));
  const std::map<std::string, SceneMeta> meta = read_meta(file);
  EXPECT_EQ(meta.at("s1").context[0], std::optional<RoadContext>(RoadContext{"l", "g", false}));
  EXPECT_EQ(meta.at("s1").context[1], std::optional<RoadContext>(RoadContext{"", "G", true}));
  EXPECT_FALSE(meta.at("s2").context[0] || meta.at("s2").context[1]);
  EXPECT_EQ(meta.at("s3").context[0], std::optional<RoadContext>(RoadContext{"s", "", false}));
  EXPECT_FALSE(meta.at("s3").context[1]);
  // Without the columns nothing is known.
  const auto plain = read_meta(write_file("META.csv", lines(kMetaHeader, {"s1,a,b,1,cut_in,"})));
  EXPECT_FALSE(plain.at("s1").context[0] || plain.at("s1").context[1]);
}

TEST(ReadMeta, RejectsAnUnknownLinkDirectionStateOrCrossingFlag) {
  const std::string header = std::string(kMetaHeader) + ",link_dir_1,link_state_1,crossing_2";
  expect_meta_error(header, {"s1,,,,,,left,G,0"}, 2, "link_dir_1",
                    {"unknown link direction 'left'", "allowed: s, t, l, r, L, R"});
  expect_meta_error(header, {"s1,,,,,,l,green,0"}, 2, "link_state_1",
                    {"unknown link state 'green'", "SUMO's link states"});
  expect_meta_error(header, {"s1,,,,,,l,G,yes"}, 2, "crossing_2", {"expected 0 or 1", "'yes'"});
}

TEST(ReadMeta, AcceptsHeaderWithoutRows) {
  EXPECT_TRUE(read_meta(write_file("META.csv", lines(kMetaHeader, {}))).empty());
}

TEST(ReadMeta, RejectsMissingColumn) {
  expect_meta_error("scene_id,initiator,responder,conflict_type,gt_severity", {}, 1, "por",
                    {"required column 'por' is missing"});
}

TEST(ReadMeta, RejectsUnknownColumn) {
  expect_meta_error(std::string(kMetaHeader) + ",notes", {}, 1, "notes",
                    {"unknown column 'notes'", "known columns: scene_id, initiator"});
}

TEST(ReadMeta, RejectsDuplicatedColumn) {
  expect_meta_error(std::string(kMetaHeader) + ",por", {}, 1, "por",
                    {"column 'por' appears twice", "header cells 4 and 7"});
}

TEST(ReadMeta, RejectsRowWithWrongCellCount) {
  expect_meta_error(kMetaHeader, {"s1,a,b,1,cut_in"}, 2, "gt_severity",
                    {"row has 5 cells but the header has 6 columns"});
}

TEST(ReadMeta, RejectsUnknownConflictTypeListingSomeAllowed) {
  expect_meta_error(kMetaHeader, {"s1,a,b,1,t_bone,L0"}, 2, "conflict_type",
                    {"unknown conflict type 't_bone'", "rear_end_lead_stopped", "cut_in",
                     "straight_crossing_path"});
}

TEST(ReadMeta, RejectsBadGtSeverity) {
  expect_meta_error(kMetaHeader, {"s1,a,b,1,cut_in,L3"}, 2, "gt_severity",
                    {"unknown severity 'L3'", "allowed: L0, L1, L2, none"});
}

TEST(ReadMeta, MisspeltSeverityAndTypeSuggestTheNearest) {
  expect_meta_error(kMetaHeader, {"s1,a,b,1,cut_in,l1"}, 2, "gt_severity",
                    {"unknown severity 'l1'", "; did you mean 'L1'?"});
  expect_meta_error(kMetaHeader, {"s1,a,b,1,cutin,L1"}, 2, "conflict_type",
                    {"unknown conflict type 'cutin'", "; did you mean 'cut_in'?"});
}

TEST(ReadMeta, RejectsNonNumericPor) {
  expect_meta_error(kMetaHeader, {"s1,a,b,soon,cut_in,L0"}, 2, "por",
                    {"value 'soon' is not a number"});
}

TEST(ReadMeta, RejectsDuplicateSceneId) {
  expect_meta_error(kMetaHeader, {"s1,a,b,1,cut_in,L0", "s2,,,,,", "s1,,,,,"}, 4, "scene_id",
                    {"duplicate scene_id 's1'", "first given on line 2"});
}

TEST(ReadMeta, RejectsEmptySceneId) {
  expect_meta_error(kMetaHeader, {",a,b,1,cut_in,L0"}, 2, "scene_id", {"cell is empty"});
}

TEST(ReadMeta, RejectsEmptyFile) {
  const fs::path file = write_file("META.csv", "");
  expect_error(error_of([&] { read_meta(file); }), file, 0, "", {"file is empty"});
}

}  // namespace
}  // namespace fraccol::risk
