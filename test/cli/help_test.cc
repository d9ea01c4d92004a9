// `fraccol --help` and every subcommand's: what they show (defaults, accepted values, the
// version, the embedded file formats), and that the README's "Command reference" names
// exactly the flags each --help lists.
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fraccol_process.h"

namespace {

struct Result {
  int code = -1;
  std::string out;
};

// Standard output (and error, 2>&1) of `fraccol ARGS`.
Result fraccol(const std::string& args) {
  Result r;
  FILE* pipe = ::popen((std::string(FRACCOL_BINARY) + " " + args + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) r.out.append(buffer, n);
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

using fraccol::test::slurp;

const std::vector<std::string> kSubcommands = {"run",    "score",  "impact", "compare",
                                               "sweep",  "merge",  "export", "verify",
                                               "report", "benchmark", "calibrate", "sensitivity"};

// The long flags a --help lists in its Options: section (the first column of each option
// line, e.g. "  -h,--help   Print ..."), without --help.
std::set<std::string> help_flags(const std::string& help) {
  std::set<std::string> flags;
  std::istringstream in(help);
  bool options = false;
  const std::regex flag(R"(--[a-z][a-z0-9-]*)");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("Options:", 0) == 0) options = true;
    if (!options || line.size() < 3 || line[0] != ' ' || line.find_first_not_of(' ') != 2 ||
        line[2] != '-') {
      continue;
    }
    const std::string first = line.substr(2, line.find(' ', 2) - 2);
    for (std::sregex_iterator it(first.begin(), first.end(), flag), end; it != end; ++it) {
      if (it->str() != "--help") flags.insert(it->str());
    }
  }
  return flags;
}

// {subcommand ("" for fraccol itself): flags} of the README's command reference: every line
// of its code block that starts "fraccol [SUBCOMMAND]", with its indented continuation lines.
std::map<std::string, std::set<std::string>> readme_flags() {
  const std::string readme = slurp(std::string(FRACCOL_SOURCE_DIR) + "/README.md");
  const std::size_t start = readme.find("\n## Command reference\n");
  EXPECT_NE(start, std::string::npos) << "README.md has no \"Command reference\" section";
  const std::size_t end = readme.find("\n## ", start + 1);
  std::istringstream in(readme.substr(start, end - start));
  std::map<std::string, std::set<std::string>> out;
  std::string current;
  bool block = false;
  const std::regex flag(R"(--[a-z][a-z0-9-]*)");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("```", 0) == 0) {
      block = !block;
      continue;
    }
    if (!block) continue;
    if (line.rfind("fraccol", 0) == 0) {
      std::istringstream words(line);
      std::string program, sub;
      words >> program >> sub;
      current = sub.empty() || sub[0] == '[' ? "" : sub;
      out[current];
    }
    // "--sumo-arg=--opt": only the flag before '='; "(also: --json ...)" counts.
    const std::string text = std::regex_replace(line, std::regex(R"(=--[a-z]+)"), "");
    for (std::sregex_iterator it(text.begin(), text.end(), flag), e; it != e; ++it) {
      if (it->str() != "--help") out[current].insert(it->str());
    }
  }
  return out;
}

std::string listed(const std::set<std::string>& flags) {
  std::string out;
  for (const std::string& f : flags) out += f + " ";
  return out;
}

TEST(CommandReference, ReadmeNamesExactlyTheFlagsOfEveryHelp) {
  const auto readme = readme_flags();
  ASSERT_TRUE(readme.contains("")) << "no line for fraccol itself";
  const Result top = fraccol("--help");
  ASSERT_EQ(top.code, 0) << top.out;
  EXPECT_EQ(readme.at(""), help_flags(top.out)) << "README: " << listed(readme.at(""))
                                                << "\n--help: " << listed(help_flags(top.out));
  for (const std::string& sub : kSubcommands) {
    SCOPED_TRACE(sub);
    ASSERT_TRUE(readme.contains(sub)) << "the README's command reference has no " << sub;
    const Result help = fraccol(sub + " --help");
    ASSERT_EQ(help.code, 0) << help.out;
    const std::set<std::string> flags = help_flags(help.out);
    EXPECT_FALSE(flags.empty()) << help.out;
    EXPECT_EQ(readme.at(sub), flags) << "README: " << listed(readme.at(sub))
                                     << "\n--help: " << listed(flags);
  }
  EXPECT_EQ(readme.size(), kSubcommands.size() + 1) << "the README lists a subcommand fraccol lacks";
}

TEST(CommandReference, TheComparisonSeesAMissingFlag) {
  // The parser itself: a flag in the help that the reference lacks is found.
  const std::set<std::string> flags =
      help_flags("Options:\n  -h,--help   Print\n  --out TEXT  Output, see --seed\n"
                 "                 continued --junit\n  --kernel TEXT:{fast,reference}=fast\n");
  EXPECT_EQ(flags, (std::set<std::string>{"--out", "--kernel"}));
}

TEST(Help, VersionIsPrinted) {
  for (const char* flag : {"--version", "-V"}) {
    const Result r = fraccol(flag);
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(^fraccol \d+\.\d+\.\d+\n$)"))) << r.out;
  }
}

TEST(Help, NoSubcommandListsTheSubcommands) {
  const Result r = fraccol("");
  EXPECT_EQ(r.code, 2);
  for (const std::string& sub : kSubcommands) EXPECT_NE(r.out.find(sub), std::string::npos) << sub;
}

TEST(Help, ShowsTheDefaults) {
  const std::string score = fraccol("score --help").out;
  EXPECT_TRUE(std::regex_search(score, std::regex(R"(--kernel TEXT:\{fast,reference\}=fast)"))) << score;
  EXPECT_TRUE(std::regex_search(score, std::regex(R"(--step [^\n]*=0\.02)"))) << score;
  EXPECT_TRUE(std::regex_search(score, std::regex(R"(--horizon [^\n]*=10)"))) << score;
  const std::string verify = fraccol("verify --help").out;
  EXPECT_TRUE(std::regex_search(verify, std::regex(R"(--kernel TEXT:\{fast,reference\}=fast)"))) << verify;
  const std::string run = fraccol("run --help").out;
  EXPECT_TRUE(std::regex_search(run, std::regex(R"(--threads [^\n]*=1\b)"))) << run;
  EXPECT_NE(run.find("(default: the scenario's end, 120 if it gives none)"), std::string::npos) << run;
}

TEST(Help, RunListsTheValuesOfItsFilters) {
  const std::string run = fraccol("run --help").out;
  EXPECT_NE(run.find("initiator, responder or neither"), std::string::npos) << run;
  for (const char* type : {"rear_end_lead_stopped", "cut_in", "left_turn_across_path_opposite",
                           "pedestrian_midblock", "other"}) {
    EXPECT_NE(run.find(type), std::string::npos) << type;
  }
}

TEST(Help, JsonSaysWhatItIsInEachSubcommand) {
  EXPECT_NE(fraccol("impact --help").out.find("The same input file as FILE"), std::string::npos);
  EXPECT_NE(fraccol("score --help").out.find("a switch here"), std::string::npos);
}

// The printed format is the comment block of the shipped file, line for line.
void expect_format_of(const std::string& args, const std::string& file, const std::string& first) {
  const Result r = fraccol(args);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out.rfind(first, 0), 0u) << r.out.substr(0, 200);
  const std::string source = slurp(std::string(FRACCOL_SOURCE_DIR) + "/" + file);
  std::istringstream printed(r.out);
  std::size_t lines = 0;
  for (std::string line; std::getline(printed, line); ++lines) {
    const std::string as_comment = line.empty() ? "#\n" : "# " + line + "\n";
    EXPECT_NE(source.find(as_comment), std::string::npos) << "not in " << file << ": " << line;
  }
  EXPECT_GT(lines, 20u);
}

TEST(Help, RunPrintsTheEmbeddedScenarioFormat) {
  expect_format_of("run --help-format", "scenarios/default.yaml", "---- File format ----");
  const std::string text = fraccol("run --help-format").out;
  for (const char* key : {"depart_speed", "ads_within", "policy: sumo | idm | external", "sumocfg"}) {
    EXPECT_NE(text.find(key), std::string::npos) << key;
  }
}

TEST(Help, SweepPrintsTheEmbeddedSweepFormatWithoutItsRequiredArguments) {
  expect_format_of("sweep --help-format", "scenarios/sweeps/smoke.yaml",
                   "---- Sweep file format ----");
  const std::string text = fraccol("sweep --help-format").out;
  for (const char* key : {"releases:", "demand:", "filters:", "seeds:"}) {
    EXPECT_NE(text.find(key), std::string::npos) << key;
  }
}

TEST(Help, ImpactTakesItsFileAsAnArgumentOrAfterJson) {
  const std::string input = std::string(FRACCOL_SOURCE_DIR) + "/test/fuzz/corpus/impact/d3.json";
  const Result positional = fraccol("impact " + input);
  const Result json = fraccol("impact --json " + input);
  const Result stdin_input = fraccol("impact - < " + input);
  ASSERT_EQ(positional.code, 0) << positional.out;
  EXPECT_NE(positional.out.find("\"level\""), std::string::npos) << positional.out;
  EXPECT_EQ(positional.out, json.out);
  EXPECT_EQ(positional.out, stdin_input.out);
  // Bad usage: neither, or both.
  EXPECT_EQ(fraccol("impact").code, 2);
  EXPECT_EQ(fraccol("impact a.json --json b.json").code, 2);
}

}  // namespace
