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
    ++buffer_moves_;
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
