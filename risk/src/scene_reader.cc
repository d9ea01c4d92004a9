#include "fraccol/risk/scene_reader.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cassert>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <unordered_map>
#include <string_view>
#include <utility>
#include <vector>

#include "fraccol/risk/csv.h"
#include "fraccol/risk/error.h"
#include "fraccol/risk/nearest_names.h"
#include "fraccol/risk/plausible.h"

namespace fraccol::risk {
namespace {

// ---- SCENES.csv ----

enum SceneColumn : std::size_t {
  kSceneId,
  kAgentId,
  kAgentType,
  kT,
  kX,
  kY,
  kHeading,
  kSpeed,
  kLength,
  kWidth,
  kMass,
};
constexpr std::array<csv::Column, 11> kSceneColumns = {{
    {"scene_id"},
    {"agent_id"},
    {"agent_type"},
    {"t"},
    {"x"},
    {"y"},
    {"heading"},
    {"speed"},
    {"length"},
    {"width"},
    {"mass", false},
}};
static_assert(kSceneColumns[kT].name == "t" && kSceneColumns[kMass].name == "mass");

using csv::quote;

std::string allowed_agent_types() {
  return csv::join(kAllAgentTypes, [](AgentType type) { return std::string(to_string(type)); });
}

// The names of `values`, for a "did you mean".
template <class Values>
std::vector<std::string_view> names_of(const Values& values) {
  std::vector<std::string_view> names;
  for (const auto& value : values) names.push_back(to_string(value));
  return names;
}

// One SCENES.csv row, validated on its own (cross-row checks happen in the scene builder).
struct SceneRow {
  std::string scene_id;
  std::string agent_id;
  AgentType type = AgentType::kPassenger;
  double length = 0;
  double width = 0;
  std::optional<double> mass;
  AgentState state;
  std::size_t line = 0;
};

/// The number in `column`, which must lie in `range` (plausible.h).
double plausible(const csv::Row& row, std::size_t column, const PlausibleRange& range) {
  const double value = row.number(column);
  if (value >= range.lo && value <= range.hi) return value;  // outside()'s test, without a string
  row.fail(column, outside(range, value));
}

// Parses into `out`, reusing its strings' storage.
void parse_scene_row(const csv::Row& row, SceneRow& out) {
  out.line = row.line();
  out.scene_id.assign(row.required_text(kSceneId));
  out.agent_id.assign(row.required_text(kAgentId));
  const std::string_view type_name = row.text(kAgentType);
  const std::optional<AgentType> type = parse_agent_type(type_name);
  if (!type) {
    row.fail(kAgentType,
             "unknown agent type " + quote(type_name) + "; allowed: " + allowed_agent_types() +
                 did_you_mean(type_name, names_of(kAllAgentTypes)));
  }
  out.type = *type;
  out.state.t = plausible(row, kT, kPlausibleTime);
  out.state.x = plausible(row, kX, kPlausiblePosition);
  out.state.y = plausible(row, kY, kPlausiblePosition);
  out.state.heading = plausible(row, kHeading, kPlausibleHeading);
  out.state.speed = plausible(row, kSpeed, kPlausibleSpeed);
  out.length = plausible(row, kLength, kPlausibleLength);
  out.width = plausible(row, kWidth, kPlausibleWidth);
  out.mass.reset();
  if (row.optional_text(kMass)) out.mass = plausible(row, kMass, kPlausibleMass);
}

// How many bytes a and b have in common at their start, and at their end; eight at a time.
std::size_t common_prefix(std::string_view a, std::string_view b) {
  const std::size_t n = std::min(a.size(), b.size());
  std::size_t i = 0;
  if constexpr (std::endian::native == std::endian::little) {
    for (; i + 8 <= n; i += 8) {
      std::uint64_t x, y;
      std::memcpy(&x, a.data() + i, 8);
      std::memcpy(&y, b.data() + i, 8);
      if (x != y) return i + static_cast<std::size_t>(std::countr_zero(x ^ y)) / 8;
    }
  }
  while (i < n && a[i] == b[i]) ++i;
  return i;
}

std::size_t common_suffix(std::string_view a, std::string_view b) {
  const std::size_t n = std::min(a.size(), b.size());
  std::size_t i = 0;
  if constexpr (std::endian::native == std::endian::little) {
    for (; i + 8 <= n; i += 8) {
      std::uint64_t x, y;
      std::memcpy(&x, a.data() + a.size() - i - 8, 8);
      std::memcpy(&y, b.data() + b.size() - i - 8, 8);
      if (x != y) return i + static_cast<std::size_t>(std::countl_zero(x ^ y)) / 8;
    }
  }
  while (i < n && a[a.size() - 1 - i] == b[b.size() - 1 - i]) ++i;
  return i;
}

// parse_scene_row's result for the rows of the common shape — no quotes, one cell per
// column, every number a plain decimal (csv::plain_decimal) in its range, the type known —
// read in one pass over the line without splitting it first; any other row is left to
// parse_scene_row (with its errors), so that both give the same for every row.
//
// Most of a row is its predecessor's: an agent's ids, type and dimensions always, its
// heading and speed on a straight road at constant speed, its position while it stands. A
// cell's value and its checks depend on its text alone, so the cells that lie, with their
// comma, in the bytes the line shares with the previous one at its start or at its end keep
// the previous row's values unread; only the cells between are read.
class PlainRowReader {
 public:
  /// `cell_column`: the column of each cell in file order.
  explicit PlainRowReader(std::vector<SceneColumn> cell_column)
      : cell_column_(std::move(cell_column)), cell_end_(cell_column_.size()) {
    // A cell is a bit of a 64-bit mask here: a header names each known column at most once.
    static_assert(kSceneColumns.size() < 64);
    assert(cell_column_.size() <= kSceneColumns.size() && "one cell per known column");
    for (std::size_t c = 0; c < cell_column_.size(); ++c) {
      const SceneColumn column = cell_column_[c];
      if (column != kT && column != kX && column != kY && column != kHeading && column != kSpeed) {
        agent_cells_ |= std::uint64_t{1} << c;
      }
    }
  }

  /// After a read that returned true: whether the row's scene id, agent id, type and
  /// dimensions (every cell but the sample's) are the previous row's, kept unread.
  bool same_agent() const { return same_agent_; }

  /// Reads `line` into `out`, which holds the row read before it (by read or by
  /// parse_scene_row); false, with `out` to be read again, for a row of another shape.
  /// `buffer_moves`: the reader's csv::Reader::buffer_moves(), under which the line read
  /// before, kept as a view, is still where it was (else every cell is read).
  bool read(std::string_view line, std::size_t buffer_moves, SceneRow& out) {
    const std::size_t cells = cell_column_.size();
    // Cells [first, stop) are read, from byte `from` to byte `until` (the comma before cell
    // `stop`, or the line's end); the others are the previous row's, at the same place from
    // the line's start (those before) or its end (those after). cell_end_ holds the previous
    // line's cell ends and becomes this line's in place: those before stay, those after move
    // with the line's end, those between are read.
    std::size_t first = 0, stop = cells, from = 0, until = line.size();
    same_agent_ = false;
    if (std::exchange(previous_valid_, false) && buffer_moves == previous_moves_) {
      const std::string_view previous = previous_line_;
      const std::size_t prefix = common_prefix(line, previous);
      const std::size_t suffix = common_suffix(line, previous);
      // A cell before is shared with the comma after it, one after with the comma before it.
      while (first < cells - 1 && cell_end_[first] < prefix) ++first;
      stop = std::max<std::size_t>(first, 1);
      while (stop < cells && previous.size() - cell_end_[stop - 1] > suffix) ++stop;
      from = first == 0 ? 0 : cell_end_[first - 1] + 1;
      if (stop < cells) until = line.size() - (previous.size() - cell_end_[stop - 1]);
      const std::uint64_t kept = ((std::uint64_t{1} << first) - 1) | ~((std::uint64_t{1} << stop) - 1);
      same_agent_ = (agent_cells_ & ~kept) == 0;
      if (const std::size_t shift = line.size() - previous.size(); shift != 0) {
        for (std::size_t c = stop; c < cells; ++c) cell_end_[c] += shift;  // modulo 2^64
      }
      // A row of as many cells as the previous one has the shared cells where they were and
      // the others between them, after `from` and before `until`; a line that leaves them
      // no room has some other number of cells.
      if (first == stop) return from == until + 1 && keep(line, buffer_moves);
      if (until < from) return false;
    }
    // (A quote in the part read leaves some cell not of the common shape: a number stops at
    // it, short of its comma, and read_cell refuses a text that holds one.)
    //
    // read_cell may look as far as the line's end (plain_decimal reads whole words while
    // they lie before the end it is given): what it makes of a cell is the same as if the
    // line ended at `end`, since the byte there, when it is not the line's end, is the
    // shared comma after cell stop − 1, where a number and a text both stop.
    const char* const begin = line.data();
    const char* const end = begin + until;
    const char* const line_end = begin + line.size();
    assert(end == line_end || *end == ',');
    const char* p = begin + from;
    for (std::size_t cell = first; cell < stop; ++cell) {
      const char* const cell_stop = read_cell(cell_column_[cell], p, line_end, out);
      assert(cell_stop == nullptr || cell_stop <= end);
      if (cell_stop == nullptr) return false;
      cell_end_[cell] = static_cast<std::size_t>(cell_stop - begin);
      // The cell ends where its value does: at a comma, or where the read part ends.
      if (cell + 1 == stop) {
        if (cell_stop != end) return false;
      } else if (cell_stop == end || *cell_stop != ',') {
        return false;
      } else {
        p = cell_stop + 1;
      }
    }
    return keep(line, buffer_moves);
  }

 private:
  // `line` and its cells' ends (cell_end_) become the previous row's.
  bool keep(std::string_view line, std::size_t buffer_moves) {
    previous_line_ = line;
    previous_moves_ = buffer_moves;
    previous_valid_ = true;
    return true;
  }

  // Reads the cell of `column` at p (ending by `end`) into `out`: the end of its value,
  // nullptr when it is not of the common shape.
  static const char* read_cell(SceneColumn column, const char* p, const char* end, SceneRow& out) {
    if (column == kSceneId || column == kAgentId || column == kAgentType) {
      const void* comma = std::memchr(p, ',', static_cast<std::size_t>(end - p));
      const char* const stop = comma ? static_cast<const char*>(comma) : end;
      const std::string_view text(p, static_cast<std::size_t>(stop - p));
      if (text.empty() || text.find('"') != std::string_view::npos) return nullptr;
      if (column == kAgentType) {
        const std::optional<AgentType> type = parse_agent_type(text);
        if (!type) return nullptr;
        out.type = *type;
      } else {
        (column == kSceneId ? out.scene_id : out.agent_id).assign(text);
      }
      return stop;
    }
    if (column == kMass && (p == end || *p == ',')) {  // an empty mass: none
      out.mass.reset();
      return p;
    }
    double value = 0;
    const char* const stop = csv::plain_decimal(p, end, value);
    if (stop == nullptr) return nullptr;
    const auto in = [&](const PlausibleRange& range, double& field) {
      field = value;
      return value >= range.lo && value <= range.hi ? stop : nullptr;
    };
    switch (column) {
      case kT: return in(kPlausibleTime, out.state.t);
      case kX: return in(kPlausiblePosition, out.state.x);
      case kY: return in(kPlausiblePosition, out.state.y);
      case kHeading: return in(kPlausibleHeading, out.state.heading);
      case kSpeed: return in(kPlausibleSpeed, out.state.speed);
      case kLength: return in(kPlausibleLength, out.length);
      case kWidth: return in(kPlausibleWidth, out.width);
      default: return in(kPlausibleMass, out.mass.emplace());
    }
  }

  std::vector<SceneColumn> cell_column_;
  std::vector<std::size_t> cell_end_;  ///< where each cell of the previous line (while
                                       ///< previous_valid_) or of the one being read ends
  std::string_view previous_line_;  ///< the last line read, while previous_valid_, in the
                                    ///< csv::Reader's buffer while it has not moved since
  std::size_t previous_moves_ = 0;  ///< the reader's buffer_moves() when it was read
  bool previous_valid_ = false;
  std::uint64_t agent_cells_ = 0;  ///< the cells (bit c: cell c) that describe the agent
  bool same_agent_ = false;        ///< see same_agent()
};

std::string mass_text(std::optional<double> mass) {
  return mass ? csv::format_number(*mass) : std::string("(empty cell)");
}

// One agent of the scene being assembled.
struct AgentBuilder {
  Trajectory trajectory;
  std::size_t first_line = 0;  ///< where type, length, width and mass were first given
  std::size_t last_line = 0;   ///< where the latest sample came from
};

// Accumulates the rows of one scene, checking each agent's rows against each other.
class SceneBuilder {
 public:
  // `samples_hint`: how many samples an agent may have (the previous scene's most), reserved
  // so that a log's samples are not copied as they grow.
  SceneBuilder(std::string file, const SceneRow& first, std::size_t samples_hint)
      : file_(std::move(file)), id_(first.scene_id), first_line_(first.line),
        samples_hint_(samples_hint) {}

  // `same_agent`: the row's agent cells are, as text, those of the row added before it (as
  // PlainRowReader::same_agent tells), so it is that row's agent and passes check_constant.
  void add(const SceneRow& row, bool same_agent) {
    AgentBuilder* agent = same_agent ? &agents_[last_] : find(row.agent_id);
    if (agent == nullptr) {
      agents_.push_back({Trajectory{row.agent_id, row.type, row.length, row.width, row.mass, {}},
                         row.line, row.line});
      agents_.back().trajectory.samples.reserve(samples_hint_);
      agents_.back().trajectory.samples.push_back(row.state);
      last_ = agents_.size() - 1;
      return;
    }
    if (!same_agent) check_constant(*agent, row);
    check_time(*agent, row);
    agent->trajectory.samples.push_back(row.state);
    agent->last_line = row.line;
    last_ = static_cast<std::size_t>(agent - agents_.data());
  }

  Scene finish() && {
    if (agents_.size() != 2) {
      const std::string ids =
          csv::join(agents_, [](const AgentBuilder& a) { return quote(a.trajectory.id); });
      throw InputError(file_, first_line_, "agent_id",
                       "scene " + quote(id_) + " has " + std::to_string(agents_.size()) +
                           (agents_.size() == 1 ? " agent (" : " agents (") + ids +
                           "); exactly two are required");
    }
    Scene scene{std::move(id_), {}, first_line_};
    for (AgentBuilder& a : agents_) scene.agents.push_back(std::move(a.trajectory));
    return scene;
  }

 private:
  AgentBuilder* find(const std::string& agent_id) {
    for (AgentBuilder& a : agents_) {
      if (a.trajectory.id == agent_id) return &a;
    }
    return nullptr;
  }

  [[noreturn]] void fail(const SceneRow& row, std::string_view field,
                         const std::string& message) const {
    throw InputError(file_, row.line, std::string(field),
                     "agent " + quote(row.agent_id) + " of scene " + quote(id_) + ": " + message);
  }

  // Type and body dimensions describe the agent, not a sample: they may not change.
  void check_constant(const AgentBuilder& agent, const SceneRow& row) const {
    const Trajectory& t = agent.trajectory;
    if (row.type == t.type && row.length == t.length && row.width == t.width &&
        row.mass == t.mass) {
      return;
    }
    const std::string since = " given on line " + std::to_string(agent.first_line);
    if (row.type != t.type) {
      fail(row, "agent_type",
           "type " + quote(to_string(row.type)) + " differs from " + quote(to_string(t.type)) +
               since);
    }
    if (row.length != t.length) {
      fail(row, "length",
           "length " + csv::format_number(row.length) + " differs from " +
               csv::format_number(t.length) + since);
    }
    if (row.width != t.width) {
      fail(row, "width",
           "width " + csv::format_number(row.width) + " differs from " +
               csv::format_number(t.width) + since);
    }
    if (row.mass != t.mass) {
      fail(row, "mass",
           "mass " + mass_text(row.mass) + " differs from " + mass_text(t.mass) + since);
    }
  }

  void check_time(const AgentBuilder& agent, const SceneRow& row) const {
    const double previous = agent.trajectory.samples.back().t;
    if (row.state.t > previous) return;
    const std::string where = " on line " + std::to_string(agent.last_line);
    if (row.state.t == previous) {
      fail(row, "t",
           "duplicate time " + csv::format_number(row.state.t) + ", already given" + where);
    }
    if (row.state.t < previous) {
      fail(row, "t",
           "time " + csv::format_number(row.state.t) + " is not after the agent's previous time " +
               csv::format_number(previous) + where +
               "; each agent's rows must have strictly increasing t");
    }
  }

  std::string file_;
  std::string id_;
  std::size_t first_line_;
  std::size_t samples_hint_;
  std::vector<AgentBuilder> agents_;
  std::size_t last_ = 0;  ///< the agent of the row added last
};

// ---- META.csv ----

enum MetaColumn : std::size_t {
  kMetaSceneId,
  kInitiator,
  kResponder,
  kPor,
  kConflictType,
  kGtSeverity,
  kLinkDir1,
  kLinkState1,
  kCrossing1,
  kLinkDir2,
  kLinkState2,
  kCrossing2,
};
constexpr std::array<csv::Column, 12> kMetaColumns = {{
    {"scene_id"},
    {"initiator"},
    {"responder"},
    {"por"},
    {"conflict_type"},
    {"gt_severity"},
    {"link_dir_1", false},
    {"link_state_1", false},
    {"crossing_1", false},
    {"link_dir_2", false},
    {"link_state_2", false},
    {"crossing_2", false},
}};
static_assert(kMetaColumns[kPor].name == "por" && kMetaColumns[kGtSeverity].name == "gt_severity");

std::string conflict_type_examples() {
  constexpr std::array<ConflictType, 6> kExamples = {ConflictType::kRearEndLeadStopped,
                                                     ConflictType::kCutIn,
                                                     ConflictType::kHeadOn,
                                                     ConflictType::kStraightCrossingPath,
                                                     ConflictType::kPedestrianMidblock,
                                                     ConflictType::kOther};
  return csv::join(kExamples, [](ConflictType type) { return std::string(to_string(type)); }) +
         ", ... (the 32 snake_case types of taxonomy.md)";
}

std::string allowed_levels() {
  return csv::join(kAllLevels, [](Level level) { return std::string(to_string(level)); });
}

std::optional<std::string> optional_string(const csv::Row& row, std::size_t column) {
  const std::optional<std::string_view> text = row.optional_text(column);
  if (!text) return std::nullopt;
  return std::string(*text);
}

// SUMO's link states (SUMO_Road_Networks, "link state"); right_of_way.h ranks them.
constexpr std::string_view kLinkStates = "GgyYruoOsMmw=Z-";

// One agent's road context from its three columns (link_dir_N, link_state_N, crossing_N, at
// `first`), or nullopt when all three are empty or absent.
std::optional<RoadContext> parse_context(const csv::Row& row, std::size_t first) {
  const auto dir = row.optional_text(first);
  const auto state = row.optional_text(first + 1);
  const auto crossing = row.optional_text(first + 2);
  if (!dir && !state && !crossing) return std::nullopt;
  RoadContext c;
  if (dir) {
    if (!is_link_direction(*dir)) {
      row.fail(first, "unknown link direction " + quote(*dir) + "; allowed: s, t, l, r, L, R");
    }
    c.link_dir = std::string(*dir);
  }
  if (state) {
    if (state->size() != 1 || kLinkStates.find((*state)[0]) == std::string_view::npos) {
      row.fail(first + 1, "unknown link state " + quote(*state) + "; allowed: one of " +
                              std::string(kLinkStates) + " (SUMO's link states)");
    }
    c.link_state = std::string(*state);
  }
  if (crossing) {
    if (*crossing != "0" && *crossing != "1") {
      row.fail(first + 2, "expected 0 or 1 (1: a person on or stepping onto a crossing), got " +
                              quote(*crossing));
    }
    c.at_crossing = *crossing == "1";
  }
  return c;
}

SceneMeta parse_meta_row(const csv::Row& row) {
  SceneMeta meta;
  meta.line = row.line();
  meta.initiator = optional_string(row, kInitiator);
  meta.responder = optional_string(row, kResponder);
  meta.por = row.optional_number(kPor);
  if (const auto name = row.optional_text(kConflictType)) {
    meta.conflict_type = parse_conflict_type(*name);
    if (!meta.conflict_type) {
      row.fail(kConflictType, "unknown conflict type " + quote(*name) + "; allowed are e.g. " +
                                  conflict_type_examples() +
                                  did_you_mean(*name, conflict_type_names()));
    }
  }
  meta.context = {parse_context(row, kLinkDir1), parse_context(row, kLinkDir2)};
  if (const auto name = row.optional_text(kGtSeverity)) {
    meta.gt_severity = parse_level(*name);
    if (!meta.gt_severity) {
      row.fail(kGtSeverity, "unknown severity " + quote(*name) + "; allowed: " + allowed_levels() +
                                did_you_mean(*name, names_of(kAllLevels)));
    }
  }
  return meta;
}

}  // namespace

struct SceneReader::Impl {
  Impl(const std::filesystem::path& file, const std::string& name)
      : stream(csv::open_input(file, name)),
        reader(stream, name),
        header(csv::read_header(reader, kSceneColumns, "file is empty: no header and no scenes")) {}

  // The next row parsed into `row`, and `same_agent` set; false at end of input.
  bool read_row() {
    std::string_view line;
    if (!reader.next_line(line)) return false;
    same_agent = false;
    if (plain.read(line, reader.buffer_moves(), row)) {
      row.line = reader.line();
      same_agent = plain.same_agent();
    } else {
      reader.split(record);
      parse_scene_row(csv::Row(header, record), row);
    }
    return true;
  }

  // The known column of each header cell, in file order.
  std::vector<SceneColumn> columns_of_cells() const {
    std::vector<SceneColumn> out(header.cells().size());
    for (std::size_t c = 0; c < kSceneColumns.size(); ++c) {
      if (header.has(c)) out[header.cell_of(c)] = static_cast<SceneColumn>(c);
    }
    return out;
  }

  std::ifstream stream;
  csv::Reader reader;
  csv::Header header;
  PlainRowReader plain{columns_of_cells()};
  csv::Record record;  ///< reused for every row, as is `row`
  SceneRow row;
  bool same_agent = false;  ///< PlainRowReader::same_agent of `row`
  bool pending = false;  ///< `row` is the first row of the next scene, already read
  std::size_t samples_hint = 0;  ///< the previous scene's longest log (SceneBuilder)
  std::unordered_map<std::string, std::size_t> finished;  ///< scene id → its first line
};

SceneReader::SceneReader(const std::filesystem::path& file)
    : name_(file.string()), impl_(std::make_unique<Impl>(file, name_)) {}
SceneReader::~SceneReader() = default;
SceneReader::SceneReader(SceneReader&&) noexcept = default;
SceneReader& SceneReader::operator=(SceneReader&&) noexcept = default;

std::optional<Scene> SceneReader::next() {
  Impl& s = *impl_;
  const SceneRow& row = s.row;
  if (!std::exchange(s.pending, false) && !s.read_row()) {
    if (s.finished.empty()) {
      throw InputError(name_, s.header.line(), "", "header but no data rows: no scenes");
    }
    return std::nullopt;
  }
  if (const auto it = s.finished.find(row.scene_id); it != s.finished.end()) {
    throw InputError(name_, row.line, "scene_id",
                     "scene " + quote(row.scene_id) +
                         " reappears after another scene; its first block started on line " +
                         std::to_string(it->second) + " and a scene's rows must be contiguous");
  }
  SceneBuilder builder(name_, row, s.samples_hint);
  const std::size_t first_line = row.line;
  const std::string id = row.scene_id;
  do {
    builder.add(row, s.same_agent);
    s.pending = s.read_row();
  } while (s.pending && (s.same_agent || row.scene_id == id));
  Scene scene = std::move(builder).finish();
  s.samples_hint = std::max(scene.agents[0].samples.size(), scene.agents[1].samples.size());
  s.finished.emplace(id, first_line);
  return scene;
}

bool SceneReader::has_seen(const std::string& scene_id) const {
  return impl_->finished.count(scene_id) > 0;
}

std::map<std::string, SceneMeta> read_meta(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::ifstream stream = csv::open_input(file, name);
  csv::Reader reader(stream, name);
  const csv::Header header = csv::read_header(reader, kMetaColumns, "file is empty: no header");
  std::map<std::string, SceneMeta> out;
  csv::Record record;
  while (reader.next(record)) {
    const csv::Row row(header, record);
    const std::string id(row.required_text(kMetaSceneId));
    const auto [it, inserted] = out.emplace(id, parse_meta_row(row));
    if (!inserted) {
      row.fail(kMetaSceneId, "duplicate scene_id " + quote(id) + ", first given on line " +
                                 std::to_string(it->second.line));
    }
  }
  return out;
}

}  // namespace fraccol::risk
