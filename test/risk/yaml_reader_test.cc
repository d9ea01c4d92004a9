#include "fraccol/risk/yaml_reader.h"

#include <gtest/gtest.h>

#include <array>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "fraccol/risk/error.h"

namespace fraccol::risk {
namespace {

const Reader kReader("f.yaml");

Field root_of(const std::string& yaml) {
  return {load_yaml_document(yaml, "f.yaml", "test"), "", 0};
}

/// The InputError `read` throws (the test fails when it throws none).
InputError error_of(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", 0, "", "");
}

TEST(YamlReader, UnknownKeyNamesFileLineKeyPathTheAllowedKeysAndTheNearest) {
  const Field root = root_of("a: 1\nsub:\n  other: 0\n  kye: 2\n");
  static constexpr std::array<std::string_view, 2> kTop = {"a", "sub"};
  static constexpr std::array<std::string_view, 2> kSub = {"key", "other"};
  const Entries top = kReader.entries(root, kTop);
  const InputError e = error_of([&] { kReader.entries(*find(top, "sub"), kSub); });
  EXPECT_EQ(e.file(), "f.yaml");
  EXPECT_EQ(e.line(), 4u);
  EXPECT_EQ(e.field(), "sub.kye");
  EXPECT_STREQ(e.what(), "f.yaml:4: field 'sub.kye': unknown key 'kye' (allowed: key, other); "
                         "did you mean 'key'?");
}

TEST(YamlReader, EntriesKeepDocumentOrderAndTheLinesOfTheirKeys) {
  const Entries entries = kReader.entries(root_of("b: 1\na: 2\n\nc:\n  3\n"), {});
  std::vector<std::string> keys;
  std::vector<std::size_t> lines;
  for (const auto& [key, field] : entries) {
    keys.push_back(key);
    lines.push_back(field.line);
  }
  EXPECT_EQ(keys, (std::vector<std::string>{"b", "a", "c"}));
  EXPECT_EQ(lines, (std::vector<std::size_t>{1, 2, 4}));  // c's value is on line 5, its key on 4
  EXPECT_EQ(find(entries, "d"), nullptr);
}

TEST(YamlReader, AMissingRequiredKeyIsNamedAtItsParentsLine) {
  const Field root = root_of("x: 1\nrun:\n  seed: 3\n");
  const Field run = *find(kReader.entries(root, {}), "run");
  const Entries entries = kReader.entries(run, {});
  EXPECT_EQ(kReader.required(run, entries, "seed", "a seed").line, 3u);
  const InputError e = error_of([&] { kReader.required(run, entries, "end", "seconds"); });
  EXPECT_EQ(e.line(), 2u);
  EXPECT_EQ(e.field(), "run.end");
  EXPECT_STREQ(e.what(), "f.yaml:2: field 'run.end': missing 'end': seconds");
}

TEST(YamlReader, NumbersAreFiniteAndKeepTheirSign) {
  const Entries e = kReader.entries(root_of("a: 2.5\nb: abc\nc: -1\nd: 0\ne: [1]\nf: .inf\n"), {});
  EXPECT_EQ(kReader.number(*find(e, "a"), Sign::kPositive), 2.5);
  EXPECT_STREQ(error_of([&] { kReader.number(*find(e, "b")); }).what(),
               "f.yaml:2: field 'b': expected a number, got 'abc'");
  EXPECT_STREQ(error_of([&] { kReader.number(*find(e, "c"), Sign::kNonNegative); }).what(),
               "f.yaml:3: field 'c': must be ≥ 0, got -1");
  EXPECT_EQ(kReader.number(*find(e, "d"), Sign::kNonNegative), 0.0);
  EXPECT_STREQ(error_of([&] { kReader.number(*find(e, "d"), Sign::kPositive); }).what(),
               "f.yaml:4: field 'd': must be > 0, got 0");
  EXPECT_STREQ(error_of([&] { kReader.number(*find(e, "e")); }).what(),
               "f.yaml:5: field 'e': expected a number");
  EXPECT_NE(std::string(error_of([&] { kReader.number(*find(e, "f")); }).what())
                .find("expected a finite number"),
            std::string::npos);
}

TEST(YamlReader, ListElementsHaveTheirOwnLinesAndIndexedPaths) {
  const Field list = *find(kReader.entries(root_of("l:\n  - 1\n  - 2\n  - 3\n"), {}), "l");
  const std::vector<Field> elements = kReader.elements(list);
  ASSERT_EQ(elements.size(), 3u);
  EXPECT_EQ(elements[1].path, "l[1]");
  EXPECT_EQ(elements[1].line, 3u);
  EXPECT_STREQ(error_of([&] { kReader.elements(list, 2); }).what(),
               "f.yaml:1: field 'l': expected a list of 2 numbers, got 3");
}

TEST(YamlReader, AChoiceIsOneOfTheAllowedNames) {
  static constexpr std::array<std::string_view, 2> kKinds = {"grid", "spider"};
  const Entries e = kReader.entries(root_of("a: spider\nb: grd\n"), {});
  EXPECT_EQ(kReader.choice(*find(e, "a"), kKinds, "kind"), "spider");
  EXPECT_STREQ(error_of([&] { kReader.choice(*find(e, "b"), kKinds, "kind"); }).what(),
               "f.yaml:2: field 'b': unknown kind 'grd' (allowed: grid, spider); did you mean "
               "'grid'?");
}

TEST(YamlReader, WholeNumbersAndBooleans) {
  const Entries e = kReader.entries(root_of("a: 7\nb: -1\nc: 1.5\nd: true\ne: yes please\n"), {});
  EXPECT_EQ(kReader.whole(*find(e, "a")), 7u);
  EXPECT_STREQ(error_of([&] { kReader.whole(*find(e, "b")); }).what(),
               "f.yaml:2: field 'b': must be a whole number ≥ 0, got '-1'");
  EXPECT_STREQ(error_of([&] { kReader.whole(*find(e, "c")); }).what(),
               "f.yaml:3: field 'c': must be a whole number ≥ 0, got '1.5'");
  EXPECT_TRUE(kReader.boolean(*find(e, "d")));
  EXPECT_STREQ(error_of([&] { kReader.boolean(*find(e, "e")); }).what(),
               "f.yaml:5: field 'e': expected true or false");
}

TEST(YamlReader, InvalidOrEmptyDocumentsNameTheFile) {
  const InputError invalid =
      error_of([] { load_yaml_document("a: 1\nb: [1, 2\n", "m.yaml", "model"); });
  EXPECT_EQ(invalid.file(), "m.yaml");
  EXPECT_GT(invalid.line(), 1u);
  EXPECT_NE(std::string(invalid.what()).find("invalid YAML"), std::string::npos);
  EXPECT_STREQ(error_of([] { load_yaml_document("# nothing\n", "m.yaml", "model"); }).what(),
               "m.yaml: the model file is empty");
}

}  // namespace
}  // namespace fraccol::risk
