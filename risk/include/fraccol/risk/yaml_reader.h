#pragma once
// The one reader of typed fields from YAML files: behaviour models, scenarios, sweeps and
// the ADS parameters they give. Every error is an InputError (exit 2) naming the file, the
// 1-based line and the key path (`responders.car.default.hrt`, `initiators[0].trigger.time`);
// a mapping's keys are checked against the allowed ones ("did you mean …?") and given once.
// What a file's fields mean (a step length, a bins count) is checked by its own reader on top.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fraccol::risk {

/// The document of `text`; InputError naming `name` and the line on invalid YAML, or
/// "the <what> file is empty" when there is no document.
YAML::Node load_yaml_document(const std::string& text, const std::string& name,
                              std::string_view what);

/// The 1-based line of a node (0 when yaml-cpp has none, e.g. a node built in code).
std::size_t line_of(const YAML::Node& node);

/// A value with the key path naming it in messages and the 1-based line to point at (0: the
/// whole file): a mapping entry's key (its value may start on a later line, or be empty), a
/// list element, or the element of a SUMO configuration an option came from.
struct Field {
  YAML::Node node;
  std::string path;
  std::size_t line = 0;
};

/// A mapping's entries in document order, by key.
class Entries {
 public:
  using Entry = std::pair<std::string, Field>;

  /// Adds `key`; false (and nothing added) when it is there already.
  bool add(std::string key, Field field);
  const Field* find(std::string_view key) const;
  bool contains(std::string_view key) const { return find(key) != nullptr; }

  std::size_t size() const { return entries_.size(); }
  bool empty() const { return entries_.empty(); }
  std::vector<Entry>::const_iterator begin() const { return entries_.begin(); }
  std::vector<Entry>::const_iterator end() const { return entries_.end(); }

 private:
  std::vector<Entry> entries_;
};

/// The entry `key`, or nullptr.
inline const Field* find(const Entries& entries, std::string_view key) {
  return entries.find(key);
}

enum class Sign { kAny, kNonNegative, kPositive };

/// Reads the values of one file; every error names the file, the line and the key path.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const Field& at, const std::string& message) const;
  /// "missing '<key>': <what>", at the parent's line, field `<parent>.<key>`.
  [[noreturn]] void missing(const Field& parent, std::string_view key,
                            const std::string& what) const;

  /// The entry `key` of `entries` (the mapping `parent`); missing(parent, key, what) without.
  const Field& required(const Field& parent, const Entries& entries, std::string_view key,
                        const std::string& what) const;

  /// A mapping's entries, each key checked against `allowed` (an empty span allows any key)
  /// and given once; `noun` names what the keys are ("key", "agent type", …) in the message.
  Entries entries(const Field& map, std::span<const std::string_view> allowed,
                  std::string_view noun = "key") const;
  /// A list's elements, each at its own line (the list's when it has none); exactly
  /// `expected` numbers unless it is 0.
  std::vector<Field> elements(const Field& seq, std::size_t expected = 0) const;

  std::string text(const Field& field) const;               ///< a non-empty scalar
  /// A text among `allowed`; "unknown <noun> '…' (allowed: …)" and the nearest otherwise.
  std::string choice(const Field& field, std::span<const std::string_view> allowed,
                     std::string_view noun) const;
  std::vector<std::string> texts(const Field& seq) const;   ///< a list of them
  double number(const Field& field, Sign sign = Sign::kAny) const;  ///< finite
  bool boolean(const Field& field) const;
  std::uint64_t whole(const Field& field) const;            ///< a whole number ≥ 0

  /// A file that must exist; relative to `base`, the directory of the file naming it. The
  /// path is made canonical (as the OS resolves `..` after a symbolic link), so that messages
  /// and SUMO's command line show where the file really is.
  std::filesystem::path existing_file(const Field& field, const std::string& value,
                                      const std::filesystem::path& base) const;
  std::filesystem::path existing_file(const Field& field, const std::filesystem::path& base) const;

 private:
  std::string file_;
};

/// True when the node is a scalar YAML reads as a number.
bool is_number(const YAML::Node& node);

}  // namespace fraccol::risk
