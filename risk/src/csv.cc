#include "fraccol/risk/csv.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cassert>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <system_error>
#include <utility>

#include "fraccol/risk/error.h"
#include "fraccol/risk/nearest_names.h"

namespace fraccol::risk::csv {
namespace {

constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

std::string known_columns(std::span<const Column> columns) {
  return join(columns, [](const Column& c) {
    return std::string(c.name) + (c.required ? "" : " (optional)");
  });
}

// The bytes of `word` equal to `c`, as their high bits: exact, since no lane carries into
// the next (each adds at most 0x7F + 0x7F).
std::uint64_t bytes_equal(std::uint64_t word, char c) {
  constexpr std::uint64_t kLow7 = 0x7F7F7F7F7F7F7F7FULL;
  const std::uint64_t x = word ^ (0x0101010101010101ULL * static_cast<unsigned char>(c));
  return ~(((x & kLow7) + kLow7) | x | kLow7);
}

std::vector<std::string_view> column_names(std::span<const Column> columns) {
  std::vector<std::string_view> names;
  for (const Column& c : columns) names.push_back(c.name);
  return names;
}

}  // namespace

std::ifstream open_input(const std::filesystem::path& file, const std::string& name) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw InputError(name, 0, "", std::string("cannot open for reading: ") + std::strerror(errno));
  }
  return in;
}

Reader::Reader(std::istream& in, std::string file) : in_(in), file_(std::move(file)) {}

namespace {

// What the reader asks of the stream at a time, beyond the longest line it holds.
constexpr std::size_t kReadBlock = std::size_t{1} << 16;
constexpr std::size_t kBufferBytes = kMaxLineBytes + 1 + kReadBlock;

}  // namespace

bool Reader::read_physical_line() {
  // The stream is read in blocks and a line found in them with memchr; what a line may hold
  // is bounded, so that a file without line ends (a binary file, /dev/zero) is an error after
  // kMaxLineBytes, not a buffer that grows until memory runs out — the rule istream::getline
  // with that bound applied before: a line of at most kMaxLineBytes characters, then its
  // '\n' or the end of the input.
  if (!buffer_) buffer_ = std::make_unique_for_overwrite<char[]>(kBufferBytes);
  char* const buffer = buffer_.get();
  std::size_t size = 0;  // of the line at begin_, without its '\n'
  for (;;) {
    const std::size_t unread = end_ - begin_;
    if (const void* newline = std::memchr(buffer + begin_, '\n', unread)) {
      size = static_cast<std::size_t>(static_cast<const char*>(newline) - (buffer + begin_));
      break;
    }
    if (unread > kMaxLineBytes || (at_end_ && unread > 0)) {
      size = unread;
      break;
    }
    if (at_end_) return false;
    std::memmove(buffer, buffer + begin_, unread);
    begin_ = 0;
    end_ = unread;
    const std::streamsize got =
        in_.rdbuf()->sgetn(buffer + end_, static_cast<std::streamsize>(kBufferBytes - end_));
    if (got > 0) {
      end_ += static_cast<std::size_t>(got);
    } else {
      at_end_ = true;
    }
  }
  ++line_;
  if (size > kMaxLineBytes) {
    throw InputError(file_, line_, "",
                     "line longer than " + std::to_string(kMaxLineBytes) +
                         " bytes (is this a CSV file?)");
  }
  text_ = std::string_view(buffer + begin_, size);
  begin_ = std::min(end_, begin_ + size + 1);  // past its '\n', where it has one
  if (text_.ends_with('\r')) text_.remove_suffix(1);
  if (line_ == 1 && text_.starts_with(kUtf8Bom)) text_.remove_prefix(kUtf8Bom.size());
  return true;
}

bool Reader::next(Record& record) {
  std::string_view text;
  if (!next_line(text)) return false;
  split(record);
  return true;
}

bool Reader::next_line(std::string_view& text) {
  do {
    if (!read_physical_line()) return false;
  } while (text_.empty());
  text = text_;
  return true;
}

void Reader::split(Record& record) {
  record.line = line_;
  // Without quotes the cells are the runs between commas, viewed where they are; a line with
  // a quote anywhere is split by split_quoted (whose count check and message are the same,
  // so a record of too many cells fails alike whichever path sees it first).
  record.cells.clear();
  const char* const line = text_.data();
  const std::size_t size = text_.size();
  std::size_t cell = 0;  // where the current cell starts
  const auto comma_at = [&](std::size_t i) {
    record.cells.emplace_back(line + cell, i - cell);
    if (record.cells.size() == kMaxCells) {
      throw InputError(file_, line_, "",
                       "cell " + std::to_string(kMaxCells) + ": more than " +
                           std::to_string(kMaxCells) + " cells in one record");
    }
    cell = i + 1;
  };
  std::size_t i = 0;
  if constexpr (std::endian::native == std::endian::little) {
    for (; i + 8 <= size; i += 8) {  // eight bytes at a time
      std::uint64_t word;
      std::memcpy(&word, line + i, 8);
      if (bytes_equal(word, '"') != 0) {
        split_quoted(record);
        return;
      }
      for (std::uint64_t commas = bytes_equal(word, ','); commas != 0; commas &= commas - 1) {
        comma_at(i + static_cast<std::size_t>(std::countr_zero(commas)) / 8);
      }
    }
  }
  for (; i < size; ++i) {
    if (line[i] == '"') {
      split_quoted(record);
      return;
    }
    if (line[i] == ',') comma_at(i);
  }
  record.cells.emplace_back(line + cell, size - cell);
}

void Reader::split_quoted(Record& record) {
  std::vector<std::string>& cells = record.unquoted;
  cells.clear();
  std::string cell;
  bool in_quotes = false;
  bool after_quote = false;  // the current cell was quoted and its closing quote seen
  const auto fail = [&](const std::string& message) {
    throw InputError(file_, line_, "",
                     "cell " + std::to_string(cells.size() + 1) + ": " + message);
  };
  for (;;) {
    const std::string_view text = text_;
    for (std::size_t i = 0; i < text.size(); ++i) {
      const char c = text[i];
      if (in_quotes) {
        if (c != '"') {
          cell += c;
        } else if (i + 1 < text.size() && text[i + 1] == '"') {
          cell += '"';
          ++i;
        } else {
          in_quotes = false;
          after_quote = true;
        }
      } else if (c == ',') {
        if (cells.size() + 1 == kMaxCells) {
          fail("more than " + std::to_string(kMaxCells) + " cells in one record");
        }
        cells.push_back(std::move(cell));
        cell.clear();
        after_quote = false;
      } else if (after_quote) {
        fail("unexpected text after a closing quote");
      } else if (c == '"') {
        if (!cell.empty()) fail("stray quote inside an unquoted cell");
        in_quotes = true;
      } else {
        // The run of plain characters up to the next comma or quote, appended at once.
        std::size_t end = i + 1;
        while (end < text.size() && text[end] != ',' && text[end] != '"') ++end;
        cell.append(text, i, end - i);
        i = end - 1;
      }
    }
    if (!in_quotes) break;
    // RFC 4180: a quoted field may span lines; the line end is part of the value.
    if (!read_physical_line()) {
      throw InputError(file_, record.line, "",
                       "quoted cell " + std::to_string(cells.size() + 1) +
                           " has no closing quote before the end of the file");
    }
    if (cell.size() > kMaxLineBytes) {
      throw InputError(file_, record.line, "",
                       "quoted cell " + std::to_string(cells.size() + 1) +
                           " is longer than " + std::to_string(kMaxLineBytes) + " bytes");
    }
    cell += '\n';
  }
  cells.push_back(std::move(cell));
  record.cells.assign(cells.begin(), cells.end());
}

Header::Header(const Record& header, std::span<const Column> columns, std::string file)
    : columns_(columns.begin(), columns.end()),
      cell_of_(columns.size(), -1),
      cells_(header.cells.begin(), header.cells.end()),
      file_(std::move(file)),
      line_(header.line) {
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    std::size_t k = 0;
    while (k < columns_.size() && columns_[k].name != cells_[i]) ++k;
    if (k == columns_.size()) {
      throw InputError(
          file_, header.line, cells_[i],
          "unknown column " + quote(cells_[i]) + "; known columns: " + known_columns(columns_) +
              did_you_mean(cells_[i], column_names(columns_)));
    }
    if (cell_of_[k] >= 0) {
      throw InputError(file_, header.line, cells_[i],
                       "column " + quote(cells_[i]) + " appears twice (header cells " +
                           std::to_string(cell_of_[k] + 1) + " and " + std::to_string(i + 1) + ")");
    }
    cell_of_[k] = static_cast<int>(i);
  }
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    if (columns_[k].required && cell_of_[k] < 0) {
      throw InputError(
          file_, header.line, std::string(columns_[k].name),
          "required column " + quote(columns_[k].name) + " is missing from the header");
    }
  }
}

Header read_header(Reader& reader, std::span<const Column> columns,
                   std::string_view empty_message) {
  Record header;
  if (!reader.next(header)) throw InputError(reader.file(), 0, "", std::string(empty_message));
  return Header(header, columns, reader.file());
}

namespace {

constexpr std::uint64_t kZeros = 0x3030303030303030ULL;  // eight '0' characters

// The value of eight decimal digits d[0..7] held as byte values 0..9 in `d`, d[0] (the most
// significant) in the lowest byte: pairs, then quadruples, then the whole (Lemire's method,
// as in fast_float's parse_eight_digits_unrolled).
std::uint32_t eight_digits(std::uint64_t d) {
  constexpr std::uint64_t kMask = 0x000000FF000000FFULL;
  constexpr std::uint64_t kMul1 = 100 + (1000000ULL << 32);
  constexpr std::uint64_t kMul2 = 1 + (10000ULL << 32);
  d = d * 10 + (d >> 8);
  return static_cast<std::uint32_t>(((d & kMask) * kMul1 + ((d >> 16) & kMask) * kMul2) >> 32);
}

constexpr std::array<std::uint64_t, 9> kScale = {
    1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};

// How many of the eight bytes of `word` (the first in its lowest byte) lead as decimal
// digits, 0 … 8. A byte's high bit is set where it is below '0' or above '9'; the lowest such
// byte is exact (no carry or borrow reaches it from the digit bytes below), which is all
// that counts.
int leading_digits(std::uint64_t word) {
  const std::uint64_t non_digit =
      ((word + 0x4646464646464646ULL) | (word - kZeros)) & 0x8080808080808080ULL;
  return std::countr_zero(non_digit) / 8;
}

// The value of the n (1 … 8) leading digits of `word`: moved to the top, as eight digits, n
// of them after leading zeros.
std::uint64_t value_of_leading(std::uint64_t word, int n) {
  return eight_digits((word - kZeros) << (64 - 8 * n));
}

std::uint64_t load8(const char* p) {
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

}  // namespace

// The plain decimals that most cells hold, -?d+(.d+)?, read exactly when their digits form
// an integer m ≤ 2^53 and there are at most 22 fraction digits f: m and 10^f are exact
// doubles, so the one division m / 10^f is correctly rounded, which is what from_chars
// returns. Anything else returns nullptr, for from_chars. Both paths, short_decimal's and the
// loop's, find the same m, digit counts and end, so they return the same.
const char* plain_decimal(const char* p, const char* const end, double& value) {
  const bool negative = p != end && *p == '-';
  if (negative) ++p;
  if constexpr (std::endian::native == std::endian::little) {
    bool done = false;
    const char* const stop = short_decimal(negative, p, end, value, done);
    if (done) return stop;
  }
  const char* const first = p;
  std::uint64_t m = 0;
  p = append_digits(p, end, m);
  if (p == first) return nullptr;
  std::size_t digits = static_cast<std::size_t>(p - first);
  std::size_t fraction = 0;
  if (p != end && *p == '.') {
    const char* const point = p++;
    p = append_digits(p, end, m);
    fraction = static_cast<std::size_t>(p - point - 1);
    if (fraction == 0) return nullptr;
    digits += fraction;
  }
  return exact_decimal(negative, m, digits, fraction, p, value);
}

namespace {

// The whole cell is a plain decimal.
bool whole_plain_decimal(std::string_view cell, double& value) {
  const char* const end = cell.data() + cell.size();
  const char* const stop = plain_decimal(cell.data(), end, value);
  return stop != nullptr && stop == end;
}

}  // namespace

ParsedNumber parse_number(std::string_view cell) {
  if (cell.empty()) return {0, "value is empty; a number is required"};
  double value = 0;
  if (whole_plain_decimal(cell, value)) return {value, ""};
  const char* end = cell.data() + cell.size();
  const auto [ptr, ec] = std::from_chars(cell.data(), end, value);
  if (ec == std::errc::result_out_of_range) {
    return {0, "value " + quote(cell) + " is out of range for a double"};
  }
  if (ec != std::errc() || ptr != end) return {0, "value " + quote(cell) + " is not a number"};
  if (!std::isfinite(value)) return {0, "value " + quote(cell) + " is not a finite number"};
  return {value, ""};
}

std::string quote(std::string_view text) {
  std::string quoted;  // built by appends: `"'" + std::string(text)` trips GCC 12's -Wrestrict
  quoted.reserve(text.size() + 2);
  quoted.append(1, '\'').append(text).append(1, '\'');
  return quoted;
}

std::string format_number(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

Row::Row(const Header& header, const Record& record) : header_(header), record_(record) {
  const std::size_t want = header.cells().size();
  const std::size_t got = record.cells.size();
  if (got == want) return;
  const std::string counts = "row has " + std::to_string(got) + " cells but the header has " +
                             std::to_string(want) + " columns";
  if (got < want) {
    throw InputError(header.file(), record.line, header.cells()[got],
                     counts + "; this column and those after it have no cell");
  }
  throw InputError(header.file(), record.line, "",
                   counts + "; first extra cell is " + quote(record.cells[want]));
}

std::string_view Row::text(std::size_t column) const {
  assert(has(column));
  return record_.cells[header_.cell_of(column)];
}

std::string_view Row::required_text(std::size_t column) const {
  const std::string_view cell = text(column);
  if (cell.empty()) fail(column, "cell is empty; a value is required");
  return cell;
}

std::optional<std::string_view> Row::optional_text(std::size_t column) const {
  if (!has(column) || text(column).empty()) return std::nullopt;
  return text(column);
}

double Row::number(std::size_t column) const {
  const std::string_view cell = text(column);
  if (double value = 0; whole_plain_decimal(cell, value)) return value;  // parse_number's first step
  ParsedNumber parsed = parse_number(cell);
  if (!parsed.problem.empty()) fail(column, parsed.problem);
  return parsed.value;
}

std::optional<double> Row::optional_number(std::size_t column) const {
  if (!optional_text(column)) return std::nullopt;
  return number(column);
}

void Row::fail(std::size_t column, const std::string& message) const {
  throw InputError(header_.file(), record_.line, std::string(header_.name(column)), message);
}

}  // namespace fraccol::risk::csv
