#pragma once
/// A table of text fields from a CSV file (RFC 4180: fields separated by commas, a field in
/// double quotes may hold commas and doubled quotes ""), for tables of jobs (`swath plan`). The
/// first row that is neither blank nor a comment (a line starting with '#') is the header; its
/// names are trimmed and lower-cased. Fields are trimmed of spaces around them (not inside
/// quotes). Every row keeps the line number it starts on, for messages.

#include <filesystem>
#include <string>
#include <vector>

namespace swath {

struct TextTableRow {
  int line = 0;  ///< 1 = the file's first line
  std::vector<std::string> fields;
};

struct TextTable {
  std::vector<std::string> header;
  int headerLine = 0;
  std::vector<TextTableRow> rows;
};

/// Throws swath::Error (FILE_READ) naming the file: it cannot be read, it has no header, a row
/// has more fields than the header (line number given), a quote is not closed.
TextTable readTextTable(const std::filesystem::path& path);

}  // namespace swath
