#pragma once
/// Point tables as CSV, for `swath image2ground` and `swath ground2image`: a header naming the
/// columns, then one point per row. Reading checks every row and names the file, row and column
/// of the first bad one; writing goes to a temporary name beside the target and is renamed into
/// place only when complete, so a failed run leaves no file under the final name.

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace swath {

/// Numeric columns read from a CSV file, by name.
struct CsvColumns {
  std::vector<std::string> names;            ///< as requested (required, then optional found)
  std::vector<std::vector<double>> values;   ///< one vector per name, one value per row
  std::size_t rows() const { return values.empty() ? 0 : values.front().size(); }
  /// The column called `name`, or nullptr.
  const std::vector<double>* find(const std::string& name) const;
};

/// Reads the columns `required` (an error when absent) and those of `optional` that the header
/// has. Header names are matched case-insensitively and trimmed; other columns are ignored.
/// Throws swath::Error naming the file and, for a bad value, its row (1 = the first data row)
/// and column.
CsvColumns readCsvColumns(const std::filesystem::path& path,
                          const std::vector<std::string>& required,
                          const std::vector<std::string>& optional = {});

/// A CSV file being written: rows go to a temporary file beside it (output_file.h), commit() renames it to `path`; the
/// destructor of an uncommitted writer removes the temporary file.
class CsvWriter {
 public:
  CsvWriter(std::filesystem::path path, const std::vector<std::string>& header);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  /// Appends one row of fields already formatted.
  void row(const std::vector<std::string>& fields);
  void commit();

  /// A double with 17 significant digits (round-trips exactly); "nan" for NaN.
  static std::string number(double v);

 private:
  std::filesystem::path path_;
  std::filesystem::path tmp_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

}  // namespace swath
