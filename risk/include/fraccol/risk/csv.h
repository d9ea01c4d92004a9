#pragma once
// Line-oriented CSV reading shared by every CSV reader of the project (scenes and meta in
// scene_reader, a merge's runs.csv; parse_number also reads --vary ranges).
// Fields follow RFC 4180: a quoted field may hold commas, newlines and "" for a quote; lines
// end in LF or CRLF; a UTF-8 byte-order mark at the start of the file is dropped; empty lines
// are skipped. Cells are never trimmed, so " 1.5" is not a number: silent trimming would hide
// a mis-exported file. Every record keeps the 1-based physical line it starts on, and every
// problem is an InputError naming file, line and column.
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <istream>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fraccol::risk::csv {

/// Opens `file` for reading; throws InputError(name, 0, "", "cannot open ...") on failure.
std::ifstream open_input(const std::filesystem::path& file, const std::string& name);

/// Bounds on what one record may hold, so that any input ends in bounded memory: a physical
/// line (or a quoted cell spanning lines) of at most 1 MiB — a scene row is under 200
/// bytes — and at most 256 cells (the widest format has 11 columns).
inline constexpr std::size_t kMaxLineBytes = std::size_t{1} << 20;
inline constexpr std::size_t kMaxCells = 256;

/// One logical CSV record. Its cells view the reader's line buffer, or `unquoted` for a
/// record with quotes: they are valid until the reader's next call.
struct Record {
  std::vector<std::string_view> cells;
  std::size_t line = 0;  ///< 1-based physical line the record starts on
  std::vector<std::string> unquoted;  ///< the cells of a record with quotes, unescaped
};

/// Pulls records one at a time from a stream it does not own.
class Reader {
 public:
  /// `file` names the stream in error messages.
  Reader(std::istream& in, std::string file);
  /// The next non-blank record into `record` (reusing its storage: no allocation per
  /// record), false at end of input; throws InputError on broken quoting (a stray quote in
  /// an unquoted cell, text after a closing quote, no closing quote).
  bool next(Record& record);
  /// next() in two halves, for a reader with its own path for the common shape of its
  /// records: the next non-blank physical line (without its line end; valid until the next
  /// call), false at end of input; then, where that path does not take it, split() makes of
  /// it the record next() would have returned (with its errors).
  bool next_line(std::string_view& text);
  void split(Record& record);
  /// 1-based number of the physical line next_line() returned.
  std::size_t line() const { return line_; }
  const std::string& file() const { return file_; }

 private:
  /// The next physical line without its line end, into text_; false at end of input.
  bool read_physical_line();
  /// Splits a line with quotes (the general RFC 4180 path; may read further lines).
  void split_quoted(Record& record);

  std::istream& in_;
  std::string file_;
  std::size_t line_ = 0;            ///< physical lines consumed so far
  std::unique_ptr<char[]> buffer_;  ///< the input read ahead in blocks: at least one whole line
  std::size_t begin_ = 0;           ///< buffer_[begin_, end_) is read but not yet consumed
  std::size_t end_ = 0;
  bool at_end_ = false;             ///< the stream has nothing more
  std::string_view text_;           ///< the physical line being split, in buffer_
};

/// A column a reader knows; a reader lists its columns once and refers to them by index.
struct Column {
  std::string_view name;
  bool required = true;
};

/// The mapping of a header record onto a reader's known columns.
class Header {
 public:
  /// Throws InputError (the header's line, field = the column) for a missing required
  /// column, an unknown column (the message lists the known ones) or a duplicated column.
  Header(const Record& header, std::span<const Column> columns, std::string file);

  /// Whether the known column `column` (an index into the constructor's `columns`) is present.
  bool has(std::size_t column) const { return cell_of_[column] >= 0; }
  std::string_view name(std::size_t column) const { return columns_[column].name; }
  const std::string& file() const { return file_; }
  /// Physical line of the header record.
  std::size_t line() const { return line_; }

  /// Cell index in a data record of known column `column`; requires has(column).
  std::size_t cell_of(std::size_t column) const {
    return static_cast<std::size_t>(cell_of_[column]);
  }
  /// Header cell names in file order (for cell-count messages).
  const std::vector<std::string>& cells() const { return cells_; }

 private:
  std::vector<Column> columns_;
  std::vector<int> cell_of_;  ///< cell index per known column, -1 when absent
  std::vector<std::string> cells_;
  std::string file_;
  std::size_t line_;
};

/// Reads the first record of `reader` as the header; throws InputError(file, 0, "",
/// `empty_message`) when the input has no record at all.
Header read_header(Reader& reader, std::span<const Column> columns, std::string_view empty_message);

/// Outcome of a strict numeric parse: `problem` is empty on success, else a sentence such as
/// "value 'abc' is not a number" for the caller to wrap in an InputError.
struct ParsedNumber {
  double value = 0;
  std::string problem;
};

/// The plain decimal -?d+(.d+)? at the start of [first, last), read exactly: its value into
/// `value` and the end of its text returned; nullptr when the text there is not one, or has
/// more digits than this fast path reads exactly (then parse_number decides). Whatever
/// follows the number is the caller's: a cell ends at the returned pointer only if it does.
const char* plain_decimal(const char* first, const char* last, double& value);

/// The whole cell must be one finite decimal number (std::from_chars, general format): no
/// surrounding blanks, no trailing characters, not empty, not nan/inf, not out of range.
ParsedNumber parse_number(std::string_view cell);

/// `text` in single quotes, for messages.
std::string quote(std::string_view text);

/// The texts of `items` separated by ", " (for lists of allowed values in messages).
template <typename Range, typename ToText>
std::string join(const Range& items, ToText to_text) {
  std::string out;
  for (const auto& item : items) {
    if (!out.empty()) out += ", ";
    out += to_text(item);
  }
  return out;
}

/// Shortest text that reads back as `value` (for messages).
std::string format_number(double value);

/// A data record seen through its header: cell access by known column, with errors that name
/// file, line and column.
class Row {
 public:
  /// Throws InputError when the record has more or fewer cells than the header.
  Row(const Header& header, const Record& record);

  std::size_t line() const { return record_.line; }
  bool has(std::size_t column) const { return header_.has(column); }
  /// The cell of a present column.
  std::string_view text(std::size_t column) const;
  /// The cell of a present column, which must not be empty.
  std::string_view required_text(std::size_t column) const;
  /// nullopt when the column is absent or its cell is empty.
  std::optional<std::string_view> optional_text(std::size_t column) const;
  /// The cell of a present column as a finite number.
  double number(std::size_t column) const;
  /// nullopt when the column is absent or its cell is empty; else a finite number.
  std::optional<double> optional_number(std::size_t column) const;

  /// Throws InputError(file, line(), name of `column`, message).
  [[noreturn]] void fail(std::size_t column, const std::string& message) const;

 private:
  const Header& header_;
  const Record& record_;
};

}  // namespace fraccol::risk::csv
