#include "fraccol/risk/yaml_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "fraccol/risk/error.h"
#include "fraccol/risk/message_text.h"
#include "fraccol/risk/nearest_names.h"

namespace fraccol::risk {
namespace {

namespace fs = std::filesystem;

std::size_t line_of(const YAML::Mark& mark) {
  return mark.is_null() ? 0 : static_cast<std::size_t>(mark.line) + 1;
}

/// "unknown <noun> 'x' (allowed: a, b); did you mean 'y'?"
std::string unknown(std::string_view noun, const std::string& name,
                    std::span<const std::string_view> allowed) {
  return "unknown " + std::string(noun) + " '" + name + "' (allowed: " + join_names(allowed) +
         ")" + did_you_mean(name, allowed);
}

std::string child_path(const Field& parent, std::string_view key) {
  return parent.path.empty() ? std::string(key) : parent.path + "." + std::string(key);
}

}  // namespace

YAML::Node load_yaml_document(const std::string& text, const std::string& name,
                              std::string_view what) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(name, line_of(e.mark), "", "invalid YAML: " + e.msg);
  }
  if (root.IsNull()) throw InputError(name, 0, "", "the " + std::string(what) + " file is empty");
  return root;
}

std::size_t line_of(const YAML::Node& node) { return line_of(node.Mark()); }

bool Entries::add(std::string key, Field field) {
  if (contains(key)) return false;
  entries_.emplace_back(std::move(key), std::move(field));
  return true;
}

const Field* Entries::find(std::string_view key) const {
  auto it = std::find_if(entries_.begin(), entries_.end(),
                         [&](const Entry& entry) { return entry.first == key; });
  return it == entries_.end() ? nullptr : &it->second;
}

void Reader::fail(const Field& at, const std::string& message) const {
  throw InputError(file_, at.line, at.path, message);
}

void Reader::missing(const Field& parent, std::string_view key, const std::string& what) const {
  fail({{}, child_path(parent, key), parent.line}, "missing '" + std::string(key) + "': " + what);
}

const Field& Reader::required(const Field& parent, const Entries& entries, std::string_view key,
                              const std::string& what) const {
  const Field* field = entries.find(key);
  if (!field) missing(parent, key, what);
  return *field;
}

Entries Reader::entries(const Field& map, std::span<const std::string_view> allowed,
                        std::string_view noun) const {
  if (!map.node.IsMap()) {
    fail(map, allowed.empty() ? "expected a mapping"
                              : "expected a mapping with keys among: " + join_names(allowed));
  }
  Entries out;
  for (auto it = map.node.begin(); it != map.node.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string();
    Field entry{it->second, child_path(map, key), line_of(it->first.Mark())};
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      fail(entry, unknown(noun, key, allowed));
    }
    if (out.contains(key)) fail(entry, "'" + key + "' is given twice");
    out.add(key, std::move(entry));
  }
  return out;
}

std::vector<Field> Reader::elements(const Field& seq, std::size_t expected) const {
  if (!seq.node.IsSequence()) fail(seq, "expected a list like [a, b]");
  if (expected > 0 && seq.node.size() != expected) {
    fail(seq, "expected a list of " + std::to_string(expected) + " numbers, got " +
                  std::to_string(seq.node.size()));
  }
  std::vector<Field> out;
  for (std::size_t i = 0; i < seq.node.size(); ++i) {
    const YAML::Node element = seq.node[i];
    const std::size_t line = line_of(element.Mark());
    out.push_back({element, seq.path + "[" + std::to_string(i) + "]", line ? line : seq.line});
  }
  return out;
}

std::string Reader::text(const Field& field) const {
  if (!field.node.IsScalar() || field.node.Scalar().empty()) fail(field, "expected a string");
  return field.node.Scalar();
}

std::string Reader::choice(const Field& field, std::span<const std::string_view> allowed,
                           std::string_view noun) const {
  std::string name = text(field);
  if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
    fail(field, unknown(noun, name, allowed));
  }
  return name;
}

std::vector<std::string> Reader::texts(const Field& seq) const {
  std::vector<std::string> out;
  for (const Field& element : elements(seq)) out.push_back(text(element));
  return out;
}

double Reader::number(const Field& field, Sign sign) const {
  if (!field.node.IsScalar()) fail(field, "expected a number");
  double value = 0;
  try {
    value = field.node.as<double>();
  } catch (const YAML::BadConversion&) {
    fail(field, "expected a number, got '" + field.node.Scalar() + "'");
  }
  if (!std::isfinite(value)) fail(field, "expected a finite number, got " + number_text(value));
  if (sign == Sign::kNonNegative && value < 0) {
    fail(field, "must be ≥ 0, got " + number_text(value));
  }
  if (sign == Sign::kPositive && value <= 0) fail(field, "must be > 0, got " + number_text(value));
  return value;
}

bool Reader::boolean(const Field& field) const {
  try {
    if (field.node.IsScalar()) return field.node.as<bool>();
  } catch (const YAML::BadConversion&) {
  }
  fail(field, "expected true or false");
}

std::uint64_t Reader::whole(const Field& field) const {
  const std::string s = field.node.IsScalar() ? field.node.Scalar() : std::string();
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || error != std::errc{} || end != s.data() + s.size()) {
    fail(field, "must be a whole number ≥ 0, got '" + s + "'");
  }
  return value;
}

fs::path Reader::existing_file(const Field& field, const std::string& value,
                               const fs::path& base) const {
  const fs::path given(value);
  std::error_code error;
  fs::path file = given.is_absolute() || base.empty() ? given : base / given;
  if (fs::path canonical = fs::weakly_canonical(file, error); !error) file = std::move(canonical);
  if (!fs::is_regular_file(file, error)) {
    fail(field,
         (fs::exists(file, error) ? "not a regular file: " : "file not found: ") + file.string());
  }
  return file;
}

fs::path Reader::existing_file(const Field& field, const fs::path& base) const {
  return existing_file(field, text(field), base);
}

bool is_number(const YAML::Node& node) {
  double value = 0;
  return node.IsScalar() && YAML::convert<double>::decode(node, value);
}

}  // namespace fraccol::risk
