#include <swath/execution/output_part.h>

#include <swath/error.h>

#include <algorithm>
#include <charconv>
#include <cstdint>

namespace swath {
namespace {

constexpr const char* kFunction = "OutputPart";

[[noreturn]] void refuse(std::string_view option, std::string_view text, const std::string& why) {
  throw Error(Error::INVALID_USE,
              std::string(option) + " " + std::string(text) + ": " + why, kFunction);
}

/// A whole decimal number, nothing before or after it.
bool parseCount(std::string_view digits, int& value) {
  if (digits.empty()) return false;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  return ec == std::errc() && end == digits.data() + digits.size();
}

}  // namespace

std::string OutputPart::text() const {
  return std::to_string(index) + "/" + std::to_string(count);
}

OutputPart parseOutputPart(std::string_view text, std::string_view option) {
  const std::size_t slash = text.find('/');
  if (slash == std::string_view::npos) {
    refuse(option, text, "expected I/N, part I of N parts (0 <= I < N), such as 0/8");
  }
  OutputPart part;
  if (!parseCount(text.substr(0, slash), part.index) ||
      !parseCount(text.substr(slash + 1), part.count)) {
    refuse(option, text, "I and N must be whole numbers, as in 0/8");
  }
  if (part.count < 1) refuse(option, text, "N, the number of parts, must be at least 1");
  if (part.index < 0 || part.index >= part.count) {
    refuse(option, text,
           "I must be from 0 to N - 1 (parts are numbered from 0), here 0 to " +
               std::to_string(part.count - 1));
  }
  return part;
}

PartRows partRows(const OutputPart& part, int height, int tileRows) {
  if (height < 1 || tileRows < 1) {
    throw Error(Error::INVALID_USE, "a grid and its tiles need at least one row", kFunction);
  }
  const std::int64_t tilesDown = (static_cast<std::int64_t>(height) + tileRows - 1) / tileRows;
  if (part.count > tilesDown) {
    refuse("--tile", part.text(),
           "the output has only " + std::to_string(tilesDown) + " row" +
               (tilesDown == 1 ? "" : "s") + " of tiles (" + std::to_string(tileRows) +
               " rows each, of " + std::to_string(height) +
               " in all; a tile is whole output blocks), so it splits into at most " +
               std::to_string(tilesDown) + " part" + (tilesDown == 1 ? "" : "s") +
               "; use N <= " + std::to_string(tilesDown));
  }
  const std::int64_t first = part.index * tilesDown / part.count;
  const std::int64_t last = (part.index + 1) * tilesDown / part.count;
  PartRows rows;
  rows.wholeRows = height;
  rows.firstRow = static_cast<int>(first * tileRows);
  rows.rows = static_cast<int>(std::min<std::int64_t>(last * tileRows, height)) - rows.firstRow;
  return rows;
}

}  // namespace swath
