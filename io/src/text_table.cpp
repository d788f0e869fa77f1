#include <swath/text_table.h>

#include <swath/error.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

namespace swath {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw Error(Error::FILE_READ, path.string() + ": " + what, "readTextTable");
}

std::string trimmed(const std::string& s) {
  const auto notSpace = [](unsigned char c) { return !std::isspace(c); };
  const auto begin = std::find_if(s.begin(), s.end(), notSpace);
  const auto end = std::find_if(s.rbegin(), s.rend(), notSpace).base();
  return begin < end ? std::string(begin, end) : std::string();
}

/// Splits `text` (one record, perhaps several physical lines when a quoted field holds line
/// breaks) into fields; false when a quote is left open (the record goes on).
bool splitRecord(const std::string& text, std::vector<std::string>& fields) {
  fields.clear();
  std::string field;
  bool quoted = false, wasQuoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        field += c;
      }
    } else if (c == '"' && trimmed(field).empty()) {
      quoted = wasQuoted = true;
      field.clear();
    } else if (c == ',') {
      fields.push_back(wasQuoted ? field : trimmed(field));
      field.clear();
      wasQuoted = false;
    } else if (!(wasQuoted && std::isspace(static_cast<unsigned char>(c)))) {
      field += c;
    }
  }
  if (quoted) return false;
  fields.push_back(wasQuoted ? field : trimmed(field));
  return true;
}

}  // namespace

TextTable readTextTable(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) fail(path, "cannot open the file");
  TextTable table;
  std::string line, record;
  int lineNumber = 0, recordLine = 0;
  std::vector<std::string> fields;
  while (std::getline(in, line)) {
    ++lineNumber;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (record.empty()) {
      const std::string t = trimmed(line);
      if (t.empty() || t.front() == '#') continue;
      recordLine = lineNumber;
      record = line;
    } else {
      record += "\n" + line;
    }
    if (!splitRecord(record, fields)) continue;  // a quoted field goes on over the line break
    record.clear();
    if (table.header.empty()) {
      for (std::string& f : fields) {
        std::transform(f.begin(), f.end(), f.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      }
      table.header = fields;
      table.headerLine = recordLine;
      continue;
    }
    if (fields.size() > table.header.size()) {
      fail(path, "line " + std::to_string(recordLine) + " has " + std::to_string(fields.size()) +
                     " fields, the header " + std::to_string(table.header.size()));
    }
    fields.resize(table.header.size());
    table.rows.push_back({recordLine, fields});
  }
  if (in.bad()) fail(path, "reading failed");
  if (!record.empty()) fail(path, "line " + std::to_string(recordLine) + ": a quote is not closed");
  if (table.header.empty()) fail(path, "no header row (command,isd,dem,image,out,...)");
  return table;
}

}  // namespace swath
