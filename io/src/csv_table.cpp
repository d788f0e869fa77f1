#include <swath/csv_table.h>
#include <swath/error.h>
#include <swath/output_file.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>

namespace swath {
namespace {

std::string trimmedLower(std::string s) {
  const auto notSpace = [](unsigned char c) { return !std::isspace(c); };
  s.erase(s.begin(), std::find_if(s.begin(), s.end(), notSpace));
  s.erase(std::find_if(s.rbegin(), s.rend(), notSpace).base(), s.end());
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

Error csvError(const std::filesystem::path& path, const std::string& what) {
  return Error(Error::FILE_READ, path.string() + ": " + what, "readCsvColumns");
}

}  // namespace

const std::vector<double>* CsvColumns::find(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return &values[i];
  }
  return nullptr;
}

CsvColumns readCsvColumns(const std::filesystem::path& path,
                          const std::vector<std::string>& required,
                          const std::vector<std::string>& optional) {
  std::ifstream in(path);
  if (!in) throw csvError(path, "cannot open the file");
  std::string line;
  if (!std::getline(in, line)) throw csvError(path, "the file is empty (a header row is needed)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string> header = splitFields(line);

  CsvColumns out;
  std::vector<std::size_t> positions;
  const auto locate = [&](const std::string& name) -> std::ptrdiff_t {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (trimmedLower(header[i]) == name) return static_cast<std::ptrdiff_t>(i);
    }
    return -1;
  };
  for (const std::string& name : required) {
    const std::ptrdiff_t at = locate(name);
    if (at < 0) {
      throw csvError(path, "the header has no column \"" + name + "\" (header: " + line + ")");
    }
    out.names.push_back(name);
    positions.push_back(static_cast<std::size_t>(at));
  }
  for (const std::string& name : optional) {
    const std::ptrdiff_t at = locate(name);
    if (at < 0) continue;
    out.names.push_back(name);
    positions.push_back(static_cast<std::size_t>(at));
  }
  out.values.assign(out.names.size(), {});

  std::size_t row = 0;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trimmedLower(line).empty()) continue;
    ++row;
    const std::vector<std::string> fields = splitFields(line);
    for (std::size_t c = 0; c < positions.size(); ++c) {
      if (positions[c] >= fields.size()) {
        throw csvError(path, "row " + std::to_string(row) + " has no value for column \"" +
                                 out.names[c] + "\"");
      }
      const std::string text = trimmedLower(fields[positions[c]]);
      double v = 0.0;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (ec != std::errc() || end != text.data() + text.size() || text.empty() || !std::isfinite(v)) {
        throw csvError(path, "row " + std::to_string(row) + ", column \"" + out.names[c] +
                                 "\": expected a finite number, got \"" + fields[positions[c]] + "\"");
      }
      out.values[c].push_back(v);
    }
  }
  if (row == 0) throw csvError(path, "no data rows after the header");
  return out;
}

CsvWriter::CsvWriter(std::filesystem::path path, const std::vector<std::string>& header)
    : path_(std::move(path)), tmp_(temporaryPathFor(path_)) {
  file_ = std::fopen(tmp_.c_str(), "wb");
  if (file_ == nullptr) {
    const int error = errno;
    discardTemporary(tmp_);
    throw Error(Error::FILE_WRITE,
                "cannot write " + path_.string() + ": " +
                    describeWriteFailure(path_, std::generic_category().message(error)),
                "CsvWriter");
  }
  row(header);
}

CsvWriter::~CsvWriter() {
  if (file_ != nullptr) std::fclose(file_);
  if (!committed_) discardTemporary(tmp_);
}

void CsvWriter::row(const std::vector<std::string>& fields) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) std::fputc(',', file_);
    std::fputs(fields[i].c_str(), file_);
  }
  std::fputc('\n', file_);
}

void CsvWriter::commit() {
  const bool ok = std::ferror(file_) == 0 && std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok) {
    throw Error(Error::FILE_WRITE,
                "cannot write " + path_.string() + ": " + describeWriteFailure(path_, "write failed"),
                "CsvWriter");
  }
  moveIntoPlace(tmp_, path_);
  committed_ = true;
}

std::string CsvWriter::number(double v) {
  if (std::isnan(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace swath
