#include "fraccol/scenario/scenario.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <set>
#include <sstream>
#include <string_view>
#include <tuple>
#include <vector>

#include "fraccol/risk/error.h"
#include "fraccol/sumo/runner.h"
#include "fraccol/scenario/xml_scan.h"

namespace fraccol::sumo_bridge {
namespace {

namespace fs = std::filesystem;
using risk::InputError;

// Two normal edges (one with its attributes in another order and quoted with '), one with an
// entity in its id, an internal edge, a crossing and a walking area; an edge in a comment and
// one in a CDATA section are not elements.
constexpr std::string_view kNet = R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- generated for a test; <edge id="commented_out"/> is not an edge -->
<net version="1.9">
    <location netOffset="0.00,0.00"/>
    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" speed="13.89" length="5.00" shape="0,0 5,0"/>
    </edge>
    <edge id=":J_c0" function="crossing" crossingEdges="b_out a_in">
        <lane id=":J_c0_0" index="0" allow="pedestrian" length="8.00" shape="1,1 1,9"/>
    </edge>
    <edge id=":J_w0" function="walkingarea">
        <lane id=":J_w0_0" index="0" allow="pedestrian" length="2.00" shape="0,0 1,1"/>
    </edge>
    <edge function='normal' name="W > J" id='a_in' from="W" to="J">
        <lane id="a_in_0" index="0" speed="13.89" length="100.00" shape="-100,0 0,0"/>
    </edge>
    <edge
        id="b_out" from="J" to="E"/>
    <![CDATA[ <edge id="in_cdata"/> ]]>
    <edge id="c&amp;d" from="J" to="N"/>
</net>
)";

std::string lines(std::initializer_list<std::string_view> text) {
  std::string out;
  for (std::string_view line : text) out += std::string(line) + "\n";
  return out;
}

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A fresh directory with the test network, a route file and an additional file in it.
class TempDir {
 public:
  TempDir() : path_(fs::temp_directory_path() / unique_name()) {
    fs::remove_all(path_);
    fs::create_directories(path_);
    write("net.net.xml", kNet);
    write("bg.rou.xml", "<routes>\n  <vType id=\"av\"/>\n  <vType id=\"car\"/>\n</routes>\n");
    write("extra.add.xml", "<additional/>\n");
  }
  ~TempDir() {
    for (const auto& entry : fs::recursive_directory_iterator(path_)) {
      if (entry.is_directory())
        fs::permissions(entry.path(), fs::perms::owner_all, fs::perm_options::add);
    }
    fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add);
    fs::remove_all(path_);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const fs::path& path() const { return path_; }

  fs::path write(const fs::path& name, std::string_view text) const {
    const fs::path file = path_ / name;
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }

 private:
  /// Per process and test, so that tests may run in parallel.
  static std::string unique_name() {
    std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(test.begin(), test.end(), '/', '_');
    return "fraccol_scenario_test_" + std::to_string(::getpid()) + "_" + test;
  }

  fs::path path_;
};

/// The error `f` throws; a test failure when it throws none.
InputError error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError";
  return InputError("", 0, "", "none thrown");
}

bool contains(const std::string& text, std::string_view part) {
  return text.find(part) != std::string::npos;
}

// ---- every error names the scenario file, the line and the key ------------------------------

struct ErrorCase {
  const char* name;
  std::string yaml;
  std::size_t line;    ///< 1-based; 0 for the whole file
  const char* field;   ///< key path
  const char* phrase;  ///< part of the message
};

// The two lines of a minimal valid scenario: its network and its ADS.
constexpr std::string_view kNetwork = "network: net.net.xml";
constexpr std::string_view kAds = "ads: {route: [a_in, b_out]}";

const ErrorCase kErrorCases[] = {
    // unknown keys, listing the allowed ones
    {"UnknownTopLevelKey", lines({kNetwork, kAds, "stop: 10"}), 3, "stop",
     "unknown key 'stop' (allowed: name, release, network, sumocfg, routes, additional, "
     "step_length, end, seed, ads, sumo_args, initiators)"},
    {"UnknownAdsKey", lines({kNetwork, "ads:", "  route: [a_in]", "  speed: 3"}), 4, "ads.speed",
     "unknown key 'speed' (allowed: id, vtype, route, from, to, depart"},
    {"UnknownActionKey",
     lines({kNetwork, kAds, "initiators:", "  - id: lead", "    route: [a_in, b_out]",
            "    trigger: {time: 1}", "    action: {brake: 5,", "              jerk: 3}"}),
     8, "initiators[0].action.jerk",
     "unknown key 'jerk' (allowed: brake, lane_change, speed, duration)"},
    {"KeyGivenTwice", lines({kNetwork, kAds, "end: 10", "end: 20"}), 4, "end", "given twice"},
    // misspellings: the nearest name is suggested (issue 17), one function for every reader
    {"MisspeltKeySuggestsTheNearest", lines({kNetwork, "ads:", "  route: [a_in]", "  polcy: idm"}),
     4, "ads.polcy", "(allowed: id, vtype, route, from, to, depart, depart_lane, depart_pos, "
     "depart_speed, policy, params, external); did you mean 'policy'?"},
    {"MisspeltTopLevelKeySuggestsTheNearest", lines({kNetwork, kAds, "sed: 3"}), 3, "sed",
     "did you mean 'seed'?"},
    {"MisspeltPolicySuggestsTheNearest",
     lines({kNetwork, "ads:", "  route: [a_in]", "  policy: imd"}), 4, "ads.policy",
     "unknown ADS policy 'imd' (known: external, idm, sumo); did you mean 'idm'?"},
    {"MisspeltAdsParameterSuggestsTheNearest",
     lines({kNetwork, "ads:", "  route: [a_in]", "  policy: idm", "  params:", "    max_acel: 2"}),
     6, "ads.params.max_acel", "parameter 'max_acel' is unknown (allowed: "},
    {"EdgeNotInNetworkListsTheNearest",
     lines({kNetwork, "ads:", "  route: [a_in,", "          b_ot]"}), 4, "ads.route[1]",
     "edge 'b_ot' is not in the network "},
    {"MisspeltDepartLaneSuggestsTheNearest",
     lines({kNetwork, "ads: {route: [a_in, b_out], depart_lane: bset}"}), 2, "ads.depart_lane",
     "got 'bset'; did you mean 'best'?"},
    // wrong types
    {"RootNotAMapping", lines({"- network"}), 0, "", "expected a mapping"},
    {"RoutesNotAList", lines({kNetwork, "routes: bg.rou.xml", kAds}), 2, "routes",
     "expected a list"},
    {"AdsNotAMapping", lines({kNetwork, "ads: [a_in, b_out]"}), 2, "ads", "expected a mapping"},
    {"SumoArgsNotAList", lines({kNetwork, kAds, "sumo_args: --verbose"}), 3, "sumo_args",
     "expected a list"},
    {"PersonNotABoolean",
     lines({kNetwork, kAds, "initiators:", "  - id: p", "    person: maybe", "    route: [a_in]",
            "    trigger: {time: 1}"}),
     5, "initiators[0].person", "expected true or false"},
    {"NameEmpty", lines({"name: ''", kNetwork, kAds}), 1, "name", "expected a string"},
    // numbers
    {"StepLengthNotANumber", lines({kNetwork, kAds, "step_length: fast"}), 3, "step_length",
     "expected a number, got 'fast'"},
    {"StepLengthZero", lines({kNetwork, kAds, "step_length: 0"}), 3, "step_length",
     "must be > 0, got 0"},
    {"StepLengthAboveOne", lines({kNetwork, kAds, "step_length: 1.5"}), 3, "step_length",
     "must be in (0, 1] s, got 1.5"},
    {"EndNotANumber", lines({kNetwork, "end: .nan", kAds}), 2, "end", "expected a finite number"},
    {"EndNegative", lines({kNetwork, "end: -5", kAds}), 2, "end", "must be > 0, got -5"},
    {"SeedNegative", lines({kNetwork, kAds, "seed: -1"}), 3, "seed",
     "must be a whole number ≥ 0, got '-1'"},
    {"SeedFractional", lines({kNetwork, kAds, "seed: 1.5"}), 3, "seed",
     "must be a whole number ≥ 0, got '1.5'"},
    {"DepartNegative", lines({kNetwork, "ads:", "  route: [a_in]", "  depart: -1"}), 4,
     "ads.depart", "must be ≥ 0, got -1"},
    {"DepartAtEnd", lines({kNetwork, "end: 60", "ads:", "  route: [a_in]", "  depart: 60"}), 5,
     "ads.depart", "must be before the end of the run (60 s), got 60"},
    {"BrakeZero",
     lines({kNetwork, kAds, "initiators:", "  - id: lead", "    route: [a_in]",
            "    trigger: {time: 1}", "    action: {brake: 0}"}),
     7, "initiators[0].action.brake", "must be > 0, got 0"},
    {"SpeedNegative",
     lines({kNetwork, kAds, "initiators:", "  - id: lead", "    route: [a_in]",
            "    trigger: {time: 1}", "    action: {speed: -2}"}),
     7, "initiators[0].action.speed", "must be ≥ 0, got -2"},
    {"AdsWithinZero",
     lines({kNetwork, kAds, "initiators:", "  - id: lead", "    route: [a_in]",
            "    trigger: {ads_within: 0}", "    action: {brake: 5}"}),
     6, "initiators[0].trigger.ads_within", "must be > 0, got 0"},
    {"TriggerTimeAfterEnd",
     lines({kNetwork, "end: 30", kAds, "initiators:", "  - id: lead", "    route: [a_in]",
            "    trigger: {time: 45}", "    action: {brake: 5}"}),
     7, "initiators[0].trigger.time", "before the end of the run (30 s), got 45"},
    {"LaneChangeFractional",
     lines({kNetwork, kAds, "initiators:", "  - id: lead", "    route: [a_in]",
            "    trigger: {time: 1}", "    action: {lane_change: 0.5}"}),
     7, "initiators[0].action.lane_change", "whole, non-zero number of lanes"},
    {"LaneChangeZero",
     lines({kNetwork, kAds, "initiators:", "  - id: lead", "    route: [a_in]",
            "    trigger: {time: 1}", "    action: {lane_change: 0}"}),
     7, "initiators[0].action.lane_change", "whole, non-zero number of lanes"},
    {"DurationZero",
     lines({kNetwork, kAds, "initiators:", "  - id: lead", "    route: [a_in]",
            "    trigger: {time: 1}", "    action:", "      lane_change: -1", "      duration: 0"}),
     9, "initiators[0].action.duration", "must be > 0, got 0"},
    {"DurationWithoutLaneChange",
     lines({kNetwork, kAds, "initiators:", "  - id: lead", "    route: [a_in]",
            "    trigger: {time: 1}", "    action: {brake: 3, duration: 2}"}),
     7, "initiators[0].action.duration", "'duration' goes with 'lane_change' only"},
    {"PolicyParameterNotANumber",
     lines(
         {kNetwork, "ads:", "  route: [a_in]", "  policy: idm", "  params:", "    latency: slow"}),
     6, "ads.params.latency", "expected a number, got 'slow'"},
    {"PolicyParameterOutOfRange",
     lines({kNetwork, "ads:", "  route: [a_in]", "  policy: idm", "  params:", "    latency: 0.3",
            "    max_decel: -1"}),
     7, "ads.params.max_decel", "must be > 0, got -1"},
    {"UnknownPolicyParameter",
     lines({kNetwork, "ads:", "  route: [a_in]", "  policy: idm", "  params:", "    latency: 0.3",
            "    reaction: 1"}),
     7, "ads.params.reaction", "parameter 'reaction' is unknown"},
    {"UnknownPolicy", lines({kNetwork, "ads:", "  route: [a_in]", "  policy: magic"}), 4,
     "ads.policy", "unknown ADS policy 'magic'"},
    {"PersonDepartPosNotADistance",
     lines({kNetwork, kAds, "initiators:", "  - id: walker", "    person: true",
            "    route: [a_in]", "    depart_pos: free", "    trigger: {time: 1}"}),
     7, "initiators[0].depart_pos", "a person departs at a distance along its first edge"},
    // exactly one form, required keys
    {"NoNetworkNorSumocfg", lines({kAds}), 0, "network", "give one of: network, sumocfg"},
    {"NetworkAndSumocfg", lines({kNetwork, "sumocfg: user.sumocfg", kAds}), 2, "sumocfg",
     "give only one of: network, sumocfg"},
    {"NoAds", lines({kNetwork, "end: 10"}), 0, "ads", "missing 'ads'"},
    {"AdsWithoutRoute", lines({kNetwork, "ads:", "  depart: 1"}), 2, "ads.route",
     "give one of: route, from"},
    {"AdsRouteAndFrom", lines({kNetwork, "ads:", "  route: [a_in]", "  from: a_in"}), 4, "ads.from",
     "give only one of: route, from"},
    {"AdsFromWithoutTo", lines({kNetwork, "ads:", "  from: a_in"}), 2, "ads.to", "missing 'to'"},
    {"AdsToWithRoute", lines({kNetwork, "ads:", "  route: [a_in]", "  to: b_out"}), 4, "ads.to",
     "'to' goes with 'from', not with 'route'"},
    {"InitiatorWithoutId",
     lines({kNetwork, kAds, "initiators:", "  - route: [a_in]", "    trigger: {time: 1}",
            "    action: {brake: 5}"}),
     4, "initiators[0].id", "missing 'id'"},
    {"InitiatorWithoutTrigger",
     lines({kNetwork, kAds, "initiators:", "  - id: lead", "    route: [a_in]",
            "    action: {brake: 5}"}),
     4, "initiators[0].trigger", "missing 'trigger'"},
    {"TwoTriggers",
     lines({kNetwork, kAds, "initiators:", "  - id: lead", "    route: [a_in]",
            "    trigger:", "      time: 1", "      ads_within: 20", "    action: {brake: 5}"}),
     8, "initiators[0].trigger.ads_within", "give only one of: time, ads_within"},
    {"VehicleWithoutAction",
     lines({kNetwork, kAds, "initiators:", "  - id: lead", "    route: [a_in]",
            "    trigger: {time: 1}"}),
     4, "initiators[0].action", "missing 'action'"},
    {"TwoActions",
     lines({kNetwork, kAds, "initiators:", "  - id: lead", "    route: [a_in]",
            "    trigger: {time: 1}", "    action:", "      brake: 5", "      speed: 3"}),
     9, "initiators[0].action.speed", "give only one of: brake, lane_change, speed"},
    {"PersonBrakes",
     lines({kNetwork, kAds, "initiators:", "  - id: walker", "    person: true",
            "    route: [a_in]", "    trigger: {time: 1}", "    action: {brake: 2}"}),
     8, "initiators[0].action.brake", "a person can only be given a speed"},
    // a person's keys do what they say or are refused
    {"PersonIgnoresRules",
     lines({kNetwork, kAds, "initiators:", "  - id: walker", "    person: true",
            "    route: [a_in]", "    ignore_rules: true"}),
     7, "initiators[0].ignore_rules", "a person keeps to the rules of its vtype"},
    {"PersonTriggerWithoutAction",
     lines({kNetwork, kAds, "initiators:", "  - id: walker", "    person: true",
            "    route: [a_in]", "    trigger: {time: 1}"}),
     7, "initiators[0].trigger", "a person's trigger starts its action and it has none"},
    {"PersonSpeedWithoutTrigger",
     lines({kNetwork, kAds, "initiators:", "  - id: walker", "    person: true",
            "    route: [a_in]", "    action: {speed: 2}"}),
     4, "initiators[0].trigger", "missing 'trigger'"},
    {"EmptyRoute", lines({kNetwork, "ads: {route: []}"}), 2, "ads.route",
     "a route needs at least one edge"},
    // files, relative to the scenario's directory
    {"MissingNetworkFile", lines({"network: nowhere.net.xml", kAds}), 1, "network",
     "file not found: "},
    {"MissingRouteFile", lines({kNetwork, "routes: [bg.rou.xml, missing.rou.xml]", kAds}), 2,
     "routes[1]", "missing.rou.xml"},
    {"MissingAdditionalFile", lines({kNetwork, "additional:", "  - gone.add.xml", kAds}), 3,
     "additional[0]", "file not found: "},
    {"MissingSumocfg", lines({"sumocfg: user.sumocfg", kAds}), 1, "sumocfg", "file not found: "},
    {"NetworkIsADirectory", lines({"network: .", kAds}), 1, "network", "not a regular file"},
    // edges of the network
    {"AdsEdgeNotInNetwork", lines({kNetwork, "ads:", "  route: [a_in,", "          nowhere]"}), 4,
     "ads.route[1]", "edge 'nowhere' is not in the network"},
    {"AdsInternalEdge", lines({kNetwork, "ads: {route: [':J_0', b_out]}"}), 2, "ads.route[0]",
     "edge ':J_0' is not in the network"},
    {"AdsFromEdgeNotInNetwork", lines({kNetwork, "ads:", "  from: nowhere", "  to: b_out"}), 3,
     "ads.from", "edge 'nowhere' is not in the network"},
    {"AdsToEdgeNotInNetwork", lines({kNetwork, "ads:", "  from: a_in", "  to: nowhere"}), 4,
     "ads.to", "edge 'nowhere' is not in the network"},
    {"InitiatorEdgeNotInNetwork",
     lines({kNetwork, kAds, "initiators:", "  - id: lead", "    route: [a_in, elsewhere]",
            "    trigger: {time: 1}", "    action: {brake: 5}"}),
     5, "initiators[0].route[1]", "edge 'elsewhere' is not in the network"},
    // departure values SUMO would refuse, refused before SUMO starts (issue 12)
    {"DepartPosNotANumber", lines({kNetwork, "ads: {route: [a_in, b_out],", "  depart_pos: abc}"}),
     3, "ads.depart_pos", "expected a distance [m] or one of random, free, random_free, base, "
     "last, stop, got 'abc'"},
    {"DepartPosWithDigitSeparators",
     lines({kNetwork, "ads: {route: [a_in, b_out], depart_pos: 1_000}"}), 2, "ads.depart_pos",
     "got '1_000'"},
    {"DepartSpeedInfinite", lines({kNetwork, "ads: {route: [a_in, b_out], depart_speed: .inf}"}),
     2, "ads.depart_speed", "expected a speed [m/s] ≥ 0 or one of random, max"},
    {"DepartSpeedDenormal",
     lines({kNetwork, "ads: {route: [a_in, b_out], depart_speed: \"1e-310\"}"}), 2,
     "ads.depart_speed", "got '1e-310'"},
    {"DepartSpeedNegative", lines({kNetwork, "ads: {route: [a_in, b_out], depart_speed: \"-3\"}"}),
     2, "ads.depart_speed", "got '-3'"},
    {"DepartLaneNotWhole", lines({kNetwork, "ads: {route: [a_in, b_out], depart_lane: \"1.5\"}"}),
     2, "ads.depart_lane", "expected a lane index (0, 1, …) or one of random, free, allowed"},
    {"InitiatorDepartLaneWord",
     lines({kNetwork, kAds, "initiators:", "  - id: lead", "    route: [a_in]",
            "    depart_lane: left", "    trigger: {time: 1}", "    action: {brake: 5}"}),
     6, "initiators[0].depart_lane", "got 'left'"},
    {"UnknownVtype", lines({kNetwork, "ads: {route: [a_in, b_out], vtype: rocket}"}), 2,
     "ads.vtype", "vType 'rocket' is defined by none of the route and additional files"},
    // ids
    {"InitiatorTakesTheAdsId",
     lines({kNetwork, kAds, "initiators:", "  - id: ads", "    route: [a_in]",
            "    trigger: {time: 1}", "    action: {brake: 5}"}),
     4, "initiators[0].id", "id 'ads' is already used"},
    {"TwoInitiatorsWithOneId",
     lines({kNetwork, kAds, "initiators:", "  - {id: lead, route: [a_in], trigger: {time: 1},",
            "     action: {brake: 5}}",
            "  - {id: lead, route: [b_out], trigger: {time: 2}, action: {speed: 3}}"}),
     6, "initiators[1].id", "id 'lead' is already used"},
    // the file itself
    {"EmptyFile", "", 0, "", "the scenario file is empty"},
    {"OnlyComments", lines({"# nothing here", "  # nor here"}), 0, "",
     "the scenario file is empty"},
    {"InvalidYaml", lines({kNetwork, "ads: {route: [a_in, b_out]", "end: 5"}), 3, "",
     "invalid YAML"},
};

class ScenarioError : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(ScenarioError, NamesFileLineAndKey) {
  const ErrorCase& c = GetParam();
  const TempDir dir;
  const fs::path file = dir.write("scenario.yaml", c.yaml);
  const InputError e = error_of([&] { load_scenario(file); });
  EXPECT_EQ(e.file(), file.string());
  EXPECT_EQ(e.line(), c.line);
  EXPECT_EQ(e.field(), c.field);
  EXPECT_TRUE(contains(e.what(), c.phrase)) << e.what();
}

INSTANTIATE_TEST_SUITE_P(Scenario, ScenarioError, ::testing::ValuesIn(kErrorCases),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Scenario, SuggestionsNameTheNearestParameterAndEdges) {
  const TempDir dir;
  const auto message = [&](const std::string& yaml) {
    const fs::path file = dir.write("scenario.yaml", yaml);
    return std::string(error_of([&] { load_scenario(file); }).what());
  };
  EXPECT_TRUE(contains(message(lines({kNetwork, "ads:", "  route: [a_in]", "  policy: idm",
                                      "  params:", "    max_acel: 2"})),
                       "; did you mean 'max_accel'?"));
  // The network's edges, nearest first: b_out (1 edit), a_in (3), c&d.
  const std::string edge = message(lines({kNetwork, "ads:", "  route: [a_in,", "          b_ot]"}));
  EXPECT_TRUE(contains(edge, "; nearest edges: b_out, a_in, ")) << edge;
  EXPECT_TRUE(contains(message(lines({kNetwork, "ads: {route: [a_in, b_out], vtype: DEFAULT_VEHTYP}"})),
                       "; did you mean 'DEFAULT_VEHTYPE'?"));
  // Nothing near: the allowed keys, no guess.
  EXPECT_FALSE(contains(message(lines({kNetwork, kAds, "duration: 3"})), "did you mean"));
}

TEST(Scenario, MissingFileIsResolvedAgainstTheScenarioDirectory) {
  const TempDir dir;
  const fs::path file = dir.write("sub/scenario.yaml", lines({"network: net.net.xml", kAds}));
  const InputError e = error_of([&] { load_scenario(file); });
  EXPECT_TRUE(contains(e.what(), fs::weakly_canonical(dir.path() / "sub" / "net.net.xml").string()))
      << e.what();
}

TEST(Scenario, UnreadableScenarioFileIsAnInputError) {
  const TempDir dir;
  const InputError e = error_of([&] { load_scenario(dir.path() / "absent.yaml"); });
  EXPECT_EQ(e.file(), (dir.path() / "absent.yaml").string());
  EXPECT_EQ(e.line(), 0u);
  EXPECT_TRUE(contains(e.what(), "cannot open the scenario file")) << e.what();
}

// ---- valid files ----------------------------------------------------------------------------

TEST(Scenario, FullFileRoundTrip) {
  const TempDir dir;
  const fs::path file =
      dir.write("full.yaml",
                lines({
                    "name: rush_hour",
                    "network: net.net.xml",
                    "routes: [bg.rou.xml]",
                    "additional: [extra.add.xml]",
                    "step_length: 0.05",
                    "end: 90",
                    "seed: 18446744073709551615",
                    "sumo_args: [\"--lateral-resolution\", 0.8]",
                    "ads:",
                    "  id: ego",
                    "  vtype: av",
                    "  route: [a_in, b_out]",
                    "  depart: 5.0",
                    "  depart_lane: best",
                    "  depart_pos: base",
                    "  depart_speed: max",
                    "  policy: idm",
                    "  params: {max_decel: 6.0, latency: 0.3, desired_gap: 2.0, time_headway: 1.2}",
                    "initiators:",
                    "  - id: lead",
                    "    vtype: car",
                    "    person: false",
                    "    route: [a_in, b_out]",
                    "    depart: 4.0",
                    "    depart_lane: \"1\"",
                    "    depart_pos: \"60\"",
                    "    depart_speed: \"max\"",
                    "    ignore_rules: false",
                    "    trigger: {time: 20.0}",
                    "    action: {brake: 7.0}",
                    "  - id: cutter",
                    "    route: [a_in]",
                    "    ignore_rules: true",
                    "    trigger: {ads_within: 30.0}",
                    "    action: {lane_change: -1, duration: 1.5}",
                    "  - id: walker",
                    "    person: true",
                    "    route: [':J_c0', c&d]",
                    "    depart_pos: 2.5",
                    "    trigger: {time: 3}",
                    "    action: {speed: 1.8}",
                }));
  const Scenario s = load_scenario(file);
  EXPECT_EQ(s.name, "rush_hour");
  EXPECT_EQ(s.file, file);
  EXPECT_FALSE(s.sumocfg);
  EXPECT_TRUE(fs::equivalent(s.net, dir.path() / "net.net.xml"));
  ASSERT_EQ(s.routes.size(), 1u);
  EXPECT_TRUE(fs::equivalent(s.routes[0], dir.path() / "bg.rou.xml"));
  ASSERT_EQ(s.additional.size(), 1u);
  EXPECT_TRUE(fs::equivalent(s.additional[0], dir.path() / "extra.add.xml"));
  EXPECT_DOUBLE_EQ(s.step_length, 0.05);
  EXPECT_DOUBLE_EQ(s.end, 90);
  EXPECT_EQ(s.seed, 18446744073709551615u);
  EXPECT_EQ(s.sumo_args, (std::vector<std::string>{"--lateral-resolution", "0.8"}));

  EXPECT_EQ(s.ads.id, "ego");
  EXPECT_EQ(s.ads.vtype, "av");
  EXPECT_EQ(s.ads.route, (std::vector<std::string>{"a_in", "b_out"}));
  EXPECT_FALSE(s.ads.from);
  EXPECT_FALSE(s.ads.to);
  EXPECT_DOUBLE_EQ(s.ads.depart, 5.0);
  EXPECT_EQ(s.ads.depart_lane, "best");
  EXPECT_EQ(s.ads.depart_pos, "base");
  EXPECT_EQ(s.ads.depart_speed, "max");
  EXPECT_EQ(s.ads.policy, "idm");
  EXPECT_EQ(
      s.ads.params,
      (std::map<std::string, double>{
          {"max_decel", 6.0}, {"latency", 0.3}, {"desired_gap", 2.0}, {"time_headway", 1.2}}));

  ASSERT_EQ(s.initiators.size(), 3u);
  const ScriptedInitiator& lead = s.initiators[0];
  EXPECT_EQ(lead.id, "lead");
  EXPECT_EQ(lead.vtype, "car");
  EXPECT_FALSE(lead.person);
  EXPECT_EQ(lead.route, (std::vector<std::string>{"a_in", "b_out"}));
  EXPECT_DOUBLE_EQ(lead.depart, 4.0);
  EXPECT_EQ(lead.depart_lane, "1");
  EXPECT_EQ(lead.depart_pos, "60");
  EXPECT_EQ(lead.depart_speed, "max");
  EXPECT_FALSE(lead.ignore_rules);
  EXPECT_EQ(lead.trigger.time, 20.0);
  EXPECT_FALSE(lead.trigger.ads_within);
  EXPECT_EQ(lead.action.brake, 7.0);
  EXPECT_FALSE(lead.action.lane_change);
  EXPECT_FALSE(lead.action.speed);
  EXPECT_EQ(lead.line, 20u);

  const ScriptedInitiator& cutter = s.initiators[1];
  EXPECT_TRUE(cutter.ignore_rules);
  EXPECT_FALSE(cutter.trigger.time);
  EXPECT_EQ(cutter.trigger.ads_within, 30.0);
  EXPECT_EQ(cutter.action.lane_change, -1);
  EXPECT_DOUBLE_EQ(cutter.action.lane_change_duration, 1.5);
  EXPECT_FALSE(cutter.action.brake);
  EXPECT_EQ(cutter.line, 31u);

  const ScriptedInitiator& walker = s.initiators[2];
  EXPECT_TRUE(walker.person);
  EXPECT_EQ(walker.vtype, "DEFAULT_PEDTYPE");
  EXPECT_EQ(walker.route, (std::vector<std::string>{":J_c0", "c&d"}));
  EXPECT_EQ(walker.depart_pos, "2.5");
  EXPECT_EQ(walker.action.speed, 1.8);
}

TEST(Scenario, OmittedKeysTakeTheirDefaults) {
  const TempDir dir;
  const fs::path file =
      dir.write("quiet_morning.yaml",
                lines({kNetwork, kAds, "initiators:", "  - id: lead", "    route: [a_in]",
                       "    trigger: {time: 1}", "    action: {lane_change: 1}", "  - id: walker",
                       "    person: true", "    route: [a_in]"}));
  const Scenario s = load_scenario(file);
  EXPECT_EQ(s.name, "quiet_morning");
  EXPECT_EQ(s.release, "");
  EXPECT_TRUE(s.routes.empty());
  EXPECT_TRUE(s.additional.empty());
  EXPECT_TRUE(s.sumo_args.empty());
  EXPECT_DOUBLE_EQ(s.step_length, 0.1);
  EXPECT_DOUBLE_EQ(s.end, 120);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.ads.id, "ads");
  EXPECT_EQ(s.ads.vtype, "DEFAULT_VEHTYPE");
  EXPECT_DOUBLE_EQ(s.ads.depart, 0);
  EXPECT_EQ(s.ads.depart_lane, "best");
  EXPECT_EQ(s.ads.depart_pos, "base");
  EXPECT_EQ(s.ads.depart_speed, "max");
  EXPECT_EQ(s.ads.policy, "sumo");
  EXPECT_TRUE(s.ads.params.empty());
  ASSERT_EQ(s.initiators.size(), 2u);
  EXPECT_EQ(s.initiators[0].vtype, "DEFAULT_VEHTYPE");
  EXPECT_EQ(s.initiators[0].action.lane_change, 1);
  EXPECT_DOUBLE_EQ(s.initiators[0].action.lane_change_duration, 2.0);
  EXPECT_FALSE(s.initiators[0].ignore_rules);
  EXPECT_EQ(s.initiators[1].vtype, "DEFAULT_PEDTYPE");
  EXPECT_FALSE(s.initiators[1].action.brake || s.initiators[1].action.lane_change ||
               s.initiators[1].action.speed);
  EXPECT_FALSE(s.initiators[1].trigger.time || s.initiators[1].trigger.ads_within);
}

TEST(Scenario, ReleaseNamesTheRunAfterScenarioReleaseAndSeed) {
  const TempDir dir;
  Scenario s = load_scenario(
      dir.write("gap.yaml", lines({"name: gap", "release: idm_v2", kNetwork, kAds, "seed: 7"})));
  EXPECT_EQ(s.release, "idm_v2");
  EXPECT_EQ(run_id(s), "gap-idm_v2-s7");
  s.release = "";
  EXPECT_EQ(run_id(s), "gap-s7");
}

TEST(Scenario, AdsRoutedFromTo) {
  const TempDir dir;
  const Scenario s =
      load_scenario(dir.write("s.yaml", lines({kNetwork, "ads:", "  from: a_in", "  to: 'c&d'"})));
  EXPECT_TRUE(s.ads.route.empty());
  EXPECT_EQ(s.ads.from, "a_in");
  EXPECT_EQ(s.ads.to, "c&d");
}

TEST(Scenario, PathsAreRelativeToTheScenarioFile) {
  const TempDir dir;
  const fs::path file =
      dir.write("scenarios/s.yaml", lines({"network: ../net.net.xml", "routes: [../bg.rou.xml]",
                                           "additional: [../extra.add.xml]", kAds}));
  const Scenario s = load_scenario(file);
  EXPECT_TRUE(fs::equivalent(s.net, dir.path() / "net.net.xml"));
  ASSERT_EQ(s.routes.size(), 1u);
  EXPECT_TRUE(fs::equivalent(s.routes[0], dir.path() / "bg.rou.xml"));
  ASSERT_EQ(s.additional.size(), 1u);
  EXPECT_TRUE(fs::equivalent(s.additional[0], dir.path() / "extra.add.xml"));
}

TEST(Scenario, ParseResolvesAgainstTheGivenDirectory) {
  const TempDir dir;
  const Scenario s = parse_scenario(lines({kNetwork, kAds}), "inline.yaml", dir.path());
  EXPECT_EQ(s.name, "inline");
  EXPECT_TRUE(fs::equivalent(s.net, dir.path() / "net.net.xml"));
  EXPECT_TRUE(s.file.empty());
}

// ---- a user's .sumocfg ----------------------------------------------------------------------

// Options in any order, both quote styles, `v=` as SUMO also accepts, a commented-out option
// and a list with spaces. Lines: route-files 6, net-file 7.
constexpr std::string_view kSumocfg = R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- an older choice: <net-file value="wrong.net.xml"/> -->
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
    <input>
        <additional-files v='extra.add.xml'/>
        <route-files value=" bg.rou.xml , more.rou.xml"/>
        <net-file type="x" value="net.net.xml"/>
    </input>
    <time>
        <begin value="0"/><end value="300"/>
        <step-length value='0.05'/>
    </time>
    <random_number><seed value="7"/></random_number>
</configuration>
)";

/// A snapshot of a directory's entries, sizes and modification times.
std::set<std::tuple<std::string, std::uintmax_t, fs::file_time_type>> snapshot(const fs::path& d) {
  std::set<std::tuple<std::string, std::uintmax_t, fs::file_time_type>> out;
  for (const auto& entry : fs::directory_iterator(d)) {
    out.emplace(entry.path().filename().string(), entry.is_regular_file() ? entry.file_size() : 0,
                entry.last_write_time());
  }
  return out;
}

/// A scenario in `scen/` using the user's configuration in a read-only `user/`.
class SumocfgTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(user_);
    for (const char* f : {"net.net.xml", "bg.rou.xml", "extra.add.xml"}) {
      fs::copy_file(dir_.path() / f, user_ / f);
    }
    dir_.write("user/more.rou.xml", "<routes/>\n");
    dir_.write("user/user.sumocfg", kSumocfg);
  }

  fs::path scenario(std::initializer_list<std::string_view> extra) const {
    std::string text = lines({"sumocfg: ../user/user.sumocfg", kAds});
    for (std::string_view line : extra) text += std::string(line) + "\n";
    return dir_.write("scen/s.yaml", text);
  }

  TempDir dir_;
  fs::path user_ = dir_.path() / "user";
};

TEST_F(SumocfgTest, ReadsNetworkRoutesAndTimingWithoutWritingNextToIt) {
  const fs::path file = scenario({"additional: [../extra.add.xml]"});
  fs::permissions(user_, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                             fs::perms::group_exec | fs::perms::others_read |
                             fs::perms::others_exec);  // 0555
  const auto before = snapshot(user_);
  const Scenario s = load_scenario(file);
  EXPECT_EQ(snapshot(user_), before);
  ASSERT_TRUE(s.sumocfg);
  EXPECT_TRUE(fs::equivalent(*s.sumocfg, user_ / "user.sumocfg"));
  EXPECT_TRUE(fs::equivalent(s.net, user_ / "net.net.xml"));
  ASSERT_EQ(s.routes.size(), 2u);
  EXPECT_TRUE(fs::equivalent(s.routes[0], user_ / "bg.rou.xml"));
  EXPECT_TRUE(fs::equivalent(s.routes[1], user_ / "more.rou.xml"));
  ASSERT_EQ(s.additional.size(), 2u);  // the configuration's, then the scenario's own
  EXPECT_TRUE(fs::equivalent(s.additional[0], user_ / "extra.add.xml"));
  EXPECT_TRUE(fs::equivalent(s.additional[1], dir_.path() / "extra.add.xml"));
  EXPECT_DOUBLE_EQ(s.step_length, 0.05);
  EXPECT_DOUBLE_EQ(s.end, 300);
  EXPECT_EQ(s.seed, 7u);
}

TEST_F(SumocfgTest, ScenarioTimingOverridesTheConfiguration) {
  const Scenario s = load_scenario(scenario({"step_length: 0.2", "end: 50", "seed: 3"}));
  EXPECT_DOUBLE_EQ(s.step_length, 0.2);
  EXPECT_DOUBLE_EQ(s.end, 50);
  EXPECT_EQ(s.seed, 3u);
}

TEST_F(SumocfgTest, AdsEdgesAreCheckedAgainstItsNetwork) {
  const fs::path file = dir_.write(
      "scen/s.yaml", lines({"sumocfg: ../user/user.sumocfg", "ads:", "  route: [a_in, gone]"}));
  const InputError e = error_of([&] { load_scenario(file); });
  EXPECT_EQ(e.file(), file.string());
  EXPECT_EQ(e.line(), 3u);
  EXPECT_EQ(e.field(), "ads.route[1]");
  EXPECT_TRUE(contains(e.what(), "edge 'gone' is not in the network")) << e.what();
}

TEST_F(SumocfgTest, MissingRouteFileNamesTheConfigurationLine) {
  fs::remove(user_ / "more.rou.xml");
  const InputError e = error_of([&] { load_scenario(scenario({})); });
  EXPECT_TRUE(fs::equivalent(e.file(), user_ / "user.sumocfg")) << e.file();
  EXPECT_EQ(e.line(), 6u);
  EXPECT_EQ(e.field(), "route-files");
  EXPECT_TRUE(contains(e.what(),
                       "file not found: " + fs::weakly_canonical(user_ / "more.rou.xml").string()))
      << e.what();
}

TEST_F(SumocfgTest, ConfigurationWithoutNetworkIsRejected) {
  dir_.write("user/user.sumocfg",
             "<configuration><input><route-files value=\"bg.rou.xml\"/>"
             "</input></configuration>\n");
  const InputError e = error_of([&] { load_scenario(scenario({})); });
  EXPECT_TRUE(fs::equivalent(e.file(), user_ / "user.sumocfg")) << e.file();
  EXPECT_EQ(e.field(), "net-file");
  EXPECT_TRUE(contains(e.what(), "exactly one network")) << e.what();
}

TEST_F(SumocfgTest, ConfigurationTimingIsValidatedWhereItIsWritten) {
  dir_.write("user/user.sumocfg",
             "<configuration>\n<net-file value=\"net.net.xml\"/>\n"
             "<end value=\"-1\"/>\n</configuration>\n");
  const InputError e = error_of([&] { load_scenario(scenario({})); });
  EXPECT_TRUE(fs::equivalent(e.file(), user_ / "user.sumocfg")) << e.file();
  EXPECT_EQ(e.line(), 3u);
  EXPECT_EQ(e.field(), "end");
  EXPECT_TRUE(contains(e.what(), "must be > 0, got -1")) << e.what();
}

TEST_F(SumocfgTest, BackgroundRoutesBelongToTheConfiguration) {
  const fs::path file = scenario({"routes: [../bg.rou.xml]"});
  const InputError e = error_of([&] { load_scenario(file); });
  EXPECT_EQ(e.file(), file.string());
  EXPECT_EQ(e.line(), 3u);
  EXPECT_EQ(e.field(), "routes");
}

// ---- network edges and the XML scanner ------------------------------------------------------

TEST(NetworkEdges, KeepsNormalCrossingAndWalkingAreaEdgesNotInternalOnes) {
  const TempDir dir;
  EXPECT_EQ(network_edges(dir.path() / "net.net.xml"),
            (std::vector<std::string>{":J_c0", ":J_w0", "a_in", "b_out", "c&d"}));
}

TEST(NetworkEdges, MissingFileIsAnInputError) {
  const TempDir dir;
  const InputError e = error_of([&] { network_edges(dir.path() / "none.net.xml"); });
  EXPECT_EQ(e.file(), (dir.path() / "none.net.xml").string());
  EXPECT_TRUE(contains(e.what(), "cannot open the network file")) << e.what();
}

TEST(NetworkEdges, FileWithoutEdgesIsAnInputError) {
  const TempDir dir;
  const fs::path file =
      dir.write("routes.xml", "<routes>\n  <route id=\"r\" edges=\"a b\"/>\n</routes>\n");
  const InputError e = error_of([&] { network_edges(file); });
  EXPECT_EQ(e.file(), file.string());
  EXPECT_EQ(e.line(), 0u);
  EXPECT_TRUE(contains(e.what(), "no edges")) << e.what();
}

TEST(NetworkEdges, CompressedNetworkIsAnInputError) {
  const TempDir dir;
  const fs::path file = dir.write("net.net.xml.gz", std::string_view("\x1f\x8b\x08\x00", 4));
  const InputError e = error_of([&] { network_edges(file); });
  EXPECT_EQ(e.file(), file.string());
  EXPECT_TRUE(contains(e.what(), "gzip-compressed")) << e.what();
}

TEST(NetworkEdges, UnterminatedCommentNamesItsLine) {
  const TempDir dir;
  const fs::path file =
      dir.write("bad.net.xml", "<net>\n<edge id=\"a\"/>\n<!-- oops\n<edge id=\"b\"/>\n");
  const InputError e = error_of([&] { network_edges(file); });
  EXPECT_EQ(e.line(), 3u);
  EXPECT_TRUE(contains(e.what(), "unterminated comment")) << e.what();
}

TEST(NetworkEdges, ShippedNetworksHaveEdgesAndNoInternalOnes) {
  const fs::path networks = fs::path(FRACCOL_SOURCE_DIR) / "networks";
  std::vector<fs::path> nets;
  if (fs::is_directory(networks)) {
    for (const auto& entry : fs::recursive_directory_iterator(networks)) {
      if (entry.path().string().ends_with(".net.xml")) nets.push_back(entry.path());
    }
  }
  if (nets.empty()) GTEST_SKIP() << "no networks/*.net.xml in this tree";
  // netconvert names internal edges ":<junction>_<index>", crossings ":<junction>_c<index>" and
  // walking areas ":<junction>_w<index>".
  const auto internal = [](const std::string& id) {
    const std::size_t underscore = id.rfind('_');
    return id.starts_with(':') && underscore != std::string::npos && underscore + 1 < id.size() &&
           id.find_first_not_of("0123456789", underscore + 1) == std::string::npos;
  };
  for (const fs::path& net : nets) {
    SCOPED_TRACE(net.string());
    const std::vector<std::string> edges = network_edges(net);
    EXPECT_FALSE(edges.empty());
    EXPECT_EQ(std::set<std::string>(edges.begin(), edges.end()).size(), edges.size());
    for (const std::string& id : edges) EXPECT_FALSE(internal(id)) << id;
  }
  const fs::path signalised = networks / "signalised" / "signalised.net.xml";
  if (!fs::exists(signalised)) return;
  const std::vector<std::string> edges = network_edges(signalised);
  for (const char* id : {"n_in", "n_out", "e_in", "e_out", "s_in", "s_out", "w_in", "w_out",
                         ":C_c0", ":C_c1", ":C_c2", ":C_c3"}) {
    EXPECT_NE(std::find(edges.begin(), edges.end(), id), edges.end()) << id;
  }
}

TEST(XmlScan, ReadsAttributesInAnyOrderWithTheirLines) {
  constexpr std::string_view text =
      "<?xml version='1.0'?>\n"
      "<!DOCTYPE net [ <!ENTITY x \"<edge id='dtd'/>\"> ]>\n"
      "<net>\n"
      "  <lane shape=\"a > b\" id='l'/><edge id=\"e1\" name='say \"hi\"'\n"
      "        function=\"normal\"/>\n"
      "  <edge\tfunction = 'internal'  id = \":x_0\" name=\"&lt;&#65;&#x42;&gt; &amp; &bogus;\">\n"
      "  </edge>\n"
      "</net>\n";
  static constexpr std::array<std::string_view, 1> kNames = {"edge"};
  const std::vector<XmlElement> edges = xml_elements(text, kNames, "t.xml");
  ASSERT_EQ(edges.size(), 2u);
  EXPECT_EQ(edges[0].line, 4u);
  EXPECT_EQ(*edges[0].attribute("id"), "e1");
  EXPECT_EQ(*edges[0].attribute("name"), "say \"hi\"");
  EXPECT_EQ(*edges[0].attribute("function"), "normal");
  EXPECT_EQ(edges[1].line, 6u);
  EXPECT_EQ(*edges[1].attribute("id"), ":x_0");
  EXPECT_EQ(*edges[1].attribute("function"), "internal");
  EXPECT_EQ(*edges[1].attribute("name"), "<AB> & &bogus;");
  EXPECT_EQ(edges[1].attribute("from"), nullptr);
}

TEST(XmlScan, UnquotedAttributeValueIsAnInputError) {
  static constexpr std::array<std::string_view, 1> kNames = {"edge"};
  const InputError e = error_of([] { xml_elements("<net>\n\n<edge id=a/>\n", kNames, "t.xml"); });
  EXPECT_EQ(e.file(), "t.xml");
  EXPECT_EQ(e.line(), 3u);
  EXPECT_TRUE(contains(e.what(), "must be quoted")) << e.what();
}

// ---- the embedded default -------------------------------------------------------------------

TEST(DefaultScenario, EmbedsScenariosDefaultYaml) {
  EXPECT_EQ(default_scenario_yaml(),
            read(fs::path(FRACCOL_SOURCE_DIR) / "scenarios" / "default.yaml"));
}

TEST(DefaultScenario, LoadsAgainstTheSourceTree) {
  const fs::path source(FRACCOL_SOURCE_DIR);
  const Scenario s = default_scenario(source);
  EXPECT_EQ(s.name, "default");
  EXPECT_TRUE(s.file.empty());
  EXPECT_FALSE(s.sumocfg);
  EXPECT_TRUE(fs::equivalent(s.net, source / "networks" / "signalised" / "signalised.net.xml"));
  ASSERT_EQ(s.routes.size(), 1u);
  EXPECT_TRUE(fs::equivalent(s.routes[0], source / "scenarios" / "demand" / "signalised_light.rou.xml"));
  EXPECT_EQ(s.ads.id, "ads");
  EXPECT_EQ(s.ads.policy, "idm");
  std::vector<std::string> ids;
  for (const ScriptedInitiator& i : s.initiators) ids.push_back(i.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"oncoming", "oncoming_2", "cutter"}));
}

TEST(DefaultScenario, ErrorsNameTheEmbeddedFileAndLine) {
  const std::string& text = default_scenario_yaml();
  const std::size_t at = text.find("\nnetwork:");
  ASSERT_NE(at, std::string::npos);
  const auto line = static_cast<std::size_t>(std::count(text.begin(), text.begin() + at, '\n')) + 2;
  const TempDir dir;  // no scenarios/ and networks/ here
  const InputError e = error_of([&] { default_scenario(dir.path()); });
  EXPECT_TRUE(contains(e.file(), "default.yaml")) << e.file();
  EXPECT_EQ(e.line(), line);
  EXPECT_EQ(e.field(), "network");
}

}  // namespace
}  // namespace fraccol::sumo_bridge
