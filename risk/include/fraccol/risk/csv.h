#pragma once
// Line-oriented CSV reading shared by every CSV reader of the project (scenes and meta in
// scene_reader, a merge's runs.csv; parse_number also reads --vary ranges).
// Fields follow RFC 4180: a quoted field may hold commas, newlines and "" for a quote; lines
// end in LF or CRLF; a UTF-8 byte-order mark at the start of the file is dropped; empty lines
// are skipped. Cells are never trimmed, so " 1.5" is not a number: silent trimming would hide
// a mis-exported file. Every record keeps the 1-based physical line it starts on, and every
// problem is an InputError naming file, line and column.
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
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
  /// How many times the reader has moved its buffer to read more: a line next_line()
  /// returned stays where it is, unchanged, while this count does not change (a reader that
  /// compares each line with the one before it can view that one rather than copy it).
  std::size_t buffer_moves() const { return buffer_moves_; }
  const std::string& file() const { return file_; }

 private:
  /// The next physical line without its line end, into text_; false at end of input.
  bool read_physical_line();
  /// Splits a line with quotes (the general RFC 4180 path; may read further lines).
  void split_quoted(Record& record);

  std::istream& in_;
  std::string file_;
  std::size_t line_ = 0;            ///< physical lines consumed so far
  std::size_t buffer_moves_ = 0;    ///< see buffer_moves()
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
/// Inline (below): the scene reader calls it for every cell it reads.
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

// ---- plain_decimal ----

namespace detail {

inline constexpr std::uint64_t kZeros = 0x3030303030303030ULL;  // eight '0' characters

// The value of eight decimal digits d[0..7] held as byte values 0..9 in `d`, d[0] (the most
// significant) in the lowest byte: pairs, then quadruples, then the whole (Lemire's method,
// as in fast_float's parse_eight_digits_unrolled).
inline std::uint32_t eight_digits(std::uint64_t d) {
  constexpr std::uint64_t kMask = 0x000000FF000000FFULL;
  constexpr std::uint64_t kMul1 = 100 + (1000000ULL << 32);
  constexpr std::uint64_t kMul2 = 1 + (10000ULL << 32);
  d = d * 10 + (d >> 8);
  return static_cast<std::uint32_t>(((d & kMask) * kMul1 + ((d >> 16) & kMask) * kMul2) >> 32);
}

inline constexpr std::array<std::uint64_t, 9> kScale = {
    1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};

// How many of the eight bytes of `word` (the first in its lowest byte) lead as decimal
// digits, 0 … 8. A byte's high bit is set where it is below '0' or above '9'; the lowest such
// byte is exact (no carry or borrow reaches it from the digit bytes below), which is all
// that counts.
inline int leading_digits(std::uint64_t word) {
  const std::uint64_t non_digit =
      ((word + 0x4646464646464646ULL) | (word - kZeros)) & 0x8080808080808080ULL;
  return std::countr_zero(non_digit) / 8;
}

// The value of the n (1 … 8) leading digits of `word`: moved to the top, as eight digits, n
// of them after leading zeros.
inline std::uint64_t value_of_leading(std::uint64_t word, int n) {
  return eight_digits((word - kZeros) << (64 - 8 * n));
}

inline std::uint64_t load8(const char* p) {
  std::uint64_t word;
  std::memcpy(&word, p, 8);
  return word;
}

// The digits from p on appended to m (m·10^n + their value); returns where they stop. Eight
// bytes at a time while eight are left, the run of leading digits found without a branch
// per digit (whose count would be mispredicted cell by cell). Past 19 digits m wraps; the
// caller rejects those by count. Inlined: its constants then stay in registers across both
// calls in plain_decimal.
[[gnu::always_inline]] inline const char* append_digits(const char* p, const char* end,
                                                        std::uint64_t& m) {
  if constexpr (std::endian::native == std::endian::little) {
    while (end - p >= 8) {
      const std::uint64_t word = load8(p);
      const int n = leading_digits(word);
      if (n == 0) return p;
      m = m * kScale[static_cast<std::size_t>(n)] + value_of_leading(word, n);
      p += n;
      if (n < 8) return p;
    }
  }
  for (; p != end && static_cast<unsigned char>(*p - '0') < 10; ++p) {
    m = 10 * m + static_cast<std::uint64_t>(*p - '0');
  }
  return p;
}

// m / 10^fraction with the sign, or nullptr where that is not exact (see plain_decimal).
[[gnu::always_inline]] inline const char* exact_decimal(bool negative, std::uint64_t m,
                                                        std::size_t digits, std::size_t fraction,
                                                        const char* stop, double& value) {
  static constexpr std::array<double, 23> kPow10 = {
      1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
      1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  // At most 19 digits cannot overflow m; more (or m > 2^53) go to from_chars.
  if (digits > 19 || m > (std::uint64_t{1} << 53) || fraction > 22) return nullptr;
  const double magnitude = static_cast<double>(m) / kPow10[fraction];
  value = negative ? -magnitude : magnitude;
  return stop;
}

// plain_decimal for the shape of nearly every cell, at most 7 integer digits and, after a
// point, at most 15 fraction digits, with the bytes it loads (8 from the first digit, 8 or
// 16 from the point) inside [p, end): two or three words, no loop. nullptr with `done`
// false where it does not decide (the cell is of another shape or too near `end`).
[[gnu::always_inline]] inline const char* short_decimal(bool negative, const char* p,
                                                        const char* end, double& value,
                                                        bool& done) {
  done = false;
  if (end - p < 8) return nullptr;
  const std::uint64_t word = load8(p);
  const int n = leading_digits(word);
  if (n == 8) return nullptr;
  done = true;
  if (n == 0) return nullptr;  // no digit
  const std::uint64_t whole = value_of_leading(word, n);
  const char* const point = p + n;
  const auto digits = static_cast<std::size_t>(n);
  if (*point != '.') return exact_decimal(negative, whole, digits, 0, point, value);
  const char* const f = point + 1;
  done = end - f >= 8;
  if (!done) return nullptr;
  const std::uint64_t low = load8(f);
  const int k = leading_digits(low);
  if (k == 0) return nullptr;  // a point without fraction digits
  if (k < 8) {
    const std::uint64_t m = whole * kScale[static_cast<std::size_t>(k)] + value_of_leading(low, k);
    const auto fraction = static_cast<std::size_t>(k);
    return exact_decimal(negative, m, digits + fraction, fraction, f + k, value);
  }
  done = end - f >= 16;
  if (!done) return nullptr;
  const std::uint64_t high = load8(f + 8);
  const int k2 = leading_digits(high);
  done = k2 < 8;
  if (!done) return nullptr;
  // (Past 19 digits m wraps, and exact_decimal rejects it by count.)
  std::uint64_t m = whole * kScale[8] + value_of_leading(low, 8);
  if (k2 > 0) m = m * kScale[static_cast<std::size_t>(k2)] + value_of_leading(high, k2);
  const auto fraction = static_cast<std::size_t>(8 + k2);
  return exact_decimal(negative, m, digits + fraction, fraction, f + fraction, value);
}

}  // namespace detail

// The plain decimals that most cells hold, -?d+(.d+)?, read exactly when their digits form
// an integer m ≤ 2^53 and there are at most 22 fraction digits f: m and 10^f are exact
// doubles, so the one division m / 10^f is correctly rounded, which is what from_chars
// returns. Anything else returns nullptr, for from_chars. Both paths, short_decimal's and the
// loop's, find the same m, digit counts and end, so they return the same.
[[gnu::always_inline]] inline const char* plain_decimal(const char* p, const char* const end,
                                                        double& value) {
  const bool negative = p != end && *p == '-';
  if (negative) ++p;
  if constexpr (std::endian::native == std::endian::little) {
    bool done = false;
    const char* const stop = detail::short_decimal(negative, p, end, value, done);
    if (done) return stop;
  }
  const char* const first = p;
  std::uint64_t m = 0;
  p = detail::append_digits(p, end, m);
  if (p == first) return nullptr;
  std::size_t digits = static_cast<std::size_t>(p - first);
  std::size_t fraction = 0;
  if (p != end && *p == '.') {
    const char* const point = p++;
    p = detail::append_digits(p, end, m);
    fraction = static_cast<std::size_t>(p - point - 1);
    if (fraction == 0) return nullptr;
    digits += fraction;
  }
  return detail::exact_decimal(negative, m, digits, fraction, p, value);
}

}  // namespace fraccol::risk::csv
