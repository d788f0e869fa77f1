#include <swath/jobs/job_plan.h>

#include <swath/error.h>
#include <swath/input_output_check.h>
#include <swath/srs.h>
#include <swath/text_table.h>

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>

namespace swath {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kCommands = {"dem2image", "ortho-grid", "ortho"};

/// Every column, and the commands that take it (empty: all).
const std::map<std::string, std::set<std::string>>& knownColumns() {
  static const std::map<std::string, std::set<std::string>> columns = {
      {"command", {}},
      {"isd", {}},
      {"dem", {}},
      {"image", {}},
      {"out", {}},
      {"tiles", {}},
      {"threads", {}},
      {"co", {}},
      {"cache", {}},
      {"error_threshold", {"dem2image", "ortho", "ortho-grid"}},
      {"type", {"dem2image"}},
      {"nodata", {"dem2image", "ortho"}},
      {"step", {"ortho-grid"}},
      {"height", {"ortho-grid"}},
      {"tr", {"ortho"}},
      {"t_srs", {"ortho"}},
      {"resampling", {"ortho"}},
  };
  return columns;
}

/// One row being checked: its fields by column name, and where its problems go.
class RowCheck {
 public:
  RowCheck(const fs::path& csv, const TextTable& table, const TextTableRow& row,
           std::vector<std::string>& errors)
      : csv_(csv), row_(row), errors_(errors) {
    for (std::size_t k = 0; k < table.header.size(); ++k) {
      fields_[table.header[k]] = row.fields[k];
    }
  }

  std::string field(const std::string& column) const {
    const auto it = fields_.find(column);
    return it == fields_.end() ? std::string() : it->second;
  }
  bool has(const std::string& column) const { return !field(column).empty(); }

  void error(const std::string& column, const std::string& what) {
    std::string message = csv_.string();
    message += " line ";
    message += std::to_string(row_.line);
    if (!column.empty()) message += ", column " + column;
    message += ": ";
    message += what;
    errors_.push_back(message);
    ok_ = false;
  }
  bool ok() const { return ok_; }
  int line() const { return row_.line; }

  /// The column's path, absolute (relative ones from the CSV's folder).
  fs::path path(const std::string& column) const {
    const fs::path p = field(column);
    if (p.is_absolute()) return p.lexically_normal();
    return (fs::absolute(csv_).parent_path() / p).lexically_normal();
  }

  /// An input file: there, a file, readable.
  std::optional<fs::path> input(const std::string& column) {
    const fs::path p = path(column);
    std::error_code ec;
    if (!fs::exists(p, ec)) {
      error(column, p.string() + " does not exist");
    } else if (!fs::is_regular_file(p, ec)) {
      error(column, p.string() + " is not a file");
    } else if (::access(p.c_str(), R_OK) != 0) {
      error(column, p.string() + " is not readable");
    } else {
      return p;
    }
    return std::nullopt;
  }

  /// A whole number in [low, high].
  std::optional<long long> integer(const std::string& column, long long low, long long high) {
    const std::string v = field(column);
    long long n = 0;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
    if (ec != std::errc() || end != v.data() + v.size() || n < low || n > high) {
      std::string what = "'" + v + "' is not a whole number from ";
      what += std::to_string(low);
      what += " to ";
      what += std::to_string(high);
      error(column, what);
      return std::nullopt;
    }
    return n;
  }

  /// A finite number, above zero when `positive`, else zero or more unless `any`.
  void number(const std::string& column, bool positive, bool any = false) {
    const std::string v = field(column);
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    const bool numeric = end != v.c_str() && *end == '\0';
    const bool nanNodata = column == "nodata" && (v == "nan" || v == "NaN");
    if (nanNodata) return;
    if (!numeric || !std::isfinite(x) || (positive && x <= 0.0) || (!any && !positive && x < 0.0)) {
      error(column, "'" + v + "' is not " +
                        std::string(positive ? "a positive number" : any ? "a number" : "a number 0 or above"));
    }
  }

 private:
  const fs::path& csv_;
  const TextTableRow& row_;
  std::vector<std::string>& errors_;
  std::map<std::string, std::string> fields_;
  bool ok_ = true;
};

std::string padded(int value, int width) {
  std::string s = std::to_string(value);
  std::string zeros(static_cast<std::size_t>(std::max(0, width - static_cast<int>(s.size()))), '0');
  zeros += s;
  return zeros;
}

}  // namespace

std::string shellQuoted(const std::string& word) {
  const bool safe = !word.empty() && std::all_of(word.begin(), word.end(), [](unsigned char c) {
    return std::isalnum(c) || std::string_view("_./:=@%+,-").find(static_cast<char>(c)) !=
                                  std::string_view::npos;
  });
  if (safe) return word;
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

fs::path partOutputPath(const fs::path& out, int index, int count) {
  if (count <= 1) return out;
  const int width = static_cast<int>(std::to_string(count).size());
  fs::path part = out;
  std::string name = out.stem().string();
  name += ".part-";
  name += padded(index, width);
  name += "-of-";
  name += padded(count, width);
  name += out.extension().string();
  part.replace_filename(name);
  return part;
}

JobPlan planJobs(const fs::path& csv, const JobPlanOptions& options) {
  const TextTable table = readTextTable(csv);
  JobPlan plan;
  for (const std::string& column : table.header) {
    if (!knownColumns().count(column)) {
      std::string where = csv.string() + " line ";
      where += std::to_string(table.headerLine);
      plan.errors.push_back(where + ", column " + (column.empty() ? "(blank)" : column) +
                            ": not a column of swath plan (command,isd,dem,image,out,tiles,"
                            "threads,error_threshold,type,nodata,step,height,tr,t_srs,"
                            "resampling,co,cache)");
    }
  }
  for (const char* required : {"command", "isd", "out"}) {
    if (std::find(table.header.begin(), table.header.end(), required) == table.header.end()) {
      std::string where = csv.string() + " line ";
      where += std::to_string(table.headerLine);
      plan.errors.push_back(where + ": the header has no column " + required);
    }
  }
  if (!plan.errors.empty()) return plan;
  if (table.rows.empty()) {
    plan.errors.push_back(csv.string() + ": no job (only a header)");
    return plan;
  }

  std::map<std::string, int> outputs;  // every file a line writes -> the CSV line
  for (const TextTableRow& row : table.rows) {
    RowCheck r(csv, table, row, plan.errors);
    const std::string command = r.field("command");
    if (std::find(kCommands.begin(), kCommands.end(), command) == kCommands.end()) {
      r.error("command", "'" + command + "' is not dem2image, ortho-grid or ortho");
      continue;
    }
    for (const auto& [column, commands] : knownColumns()) {
      if (!commands.empty() && r.has(column) && !commands.count(command)) {
        r.error(column, "not an option of " + command);
      }
    }
    const bool needsDem = command != "ortho-grid";
    const bool needsImage = command == "ortho";
    std::vector<std::string> words = {options.program, command};
    const auto requiredInput = [&](const std::string& column) {
      if (!r.has(column)) {
        r.error(column, command + " needs it");
        return std::string();
      }
      const auto p = r.input(column);
      return p ? p->string() : std::string();
    };
    std::vector<fs::path> inputs;
    const std::string isd = requiredInput("isd");
    inputs.push_back(isd);
    std::string dem, image;
    if (needsDem) {
      dem = requiredInput("dem");
    } else if (r.has("dem")) {
      if (r.has("height")) r.error("height", "ortho-grid takes --height only without a DEM");
      if (const auto p = r.input("dem")) dem = p->string();
    }
    if (needsImage) {
      image = requiredInput("image");
    } else if (command == "ortho-grid" && r.has("image")) {
      if (const auto p = r.input("image")) image = p->string();
    }
    if (!dem.empty()) inputs.push_back(dem);
    if (!image.empty()) inputs.push_back(image);

    long long tiles = 1;
    if (r.has("tiles")) tiles = r.integer("tiles", 1, 100000).value_or(1);
    if (tiles > 1 && command == "ortho-grid" && r.has("image")) {
      const std::string count = std::to_string(tiles);
      r.error("image", "ortho-grid cannot write the image's VRT by parts (tiles " + count +
                           "); leave image empty");
    }
    if (r.has("threads")) r.integer("threads", 0, 4096);
    if (r.has("cache")) r.integer("cache", 1, 1LL << 30);
    if (r.has("step")) r.integer("step", 1, 1 << 20);
    if (r.has("error_threshold")) r.number("error_threshold", false);
    if (r.has("nodata")) r.number("nodata", false, true);
    if (r.has("height")) r.number("height", false, true);
    if (r.has("tr")) r.number("tr", true);
    if (r.has("type") && r.field("type") != "Float64" && r.field("type") != "Float32") {
      const std::string type = r.field("type");
      r.error("type", "'" + type + "' is not Float64 or Float32");
    }
    if (r.has("resampling")) {
      const std::string m = r.field("resampling");
      if (m != "near" && m != "nearest" && m != "bilinear" && m != "cubic") {
        r.error("resampling", "'" + m + "' is not near, bilinear or cubic");
      }
    }
    if (r.has("t_srs")) {
      try {
        (void)Srs::fromUserInput(r.field("t_srs"));
      } catch (const Error& e) {
        r.error("t_srs", e.getMessage());
      }
    }
    std::vector<std::string> creation;
    if (r.has("co")) {
      std::istringstream in(r.field("co"));
      for (std::string option; in >> option;) {
        const auto equals = option.find('=');
        if (equals == std::string::npos || equals == 0) {
          r.error("co", "'" + option + "' is not KEY=VALUE");
        }
        creation.push_back(option);
      }
    }

    fs::path out;
    if (!r.has("out")) {
      r.error("out", command + " needs it");
    } else {
      out = r.path("out");
      std::error_code ec;
      const fs::path folder = out.parent_path();
      if (!fs::is_directory(folder, ec)) {
        r.error("out", "its folder " + folder.native() + " does not exist");
      } else if (::access(folder.c_str(), W_OK) != 0) {
        r.error("out", "its folder " + folder.native() + " is not writable");
      } else if (fs::is_directory(out, ec)) {
        r.error("out", out.string() + " is a folder");
      }
      for (const fs::path& in : inputs) {
        if (!in.empty() && sameFile(in, out)) r.error("out", out.string() + " is one of its inputs");
      }
    }
    if (!r.ok()) continue;

    // The files this job writes, each once across the table.
    std::vector<fs::path> written;
    for (int part = 0; part < tiles; ++part) {
      written.push_back(partOutputPath(out, part, static_cast<int>(tiles)));
    }
    if (tiles > 1) written.push_back(fs::path(out).replace_extension(".vrt"));
    for (const fs::path& w : written) {
      const auto [it, inserted] = outputs.emplace(w.string(), r.line());
      if (!inserted) {
        const std::string other = std::to_string(it->second);
        r.error("out", w.string() + " is written by line " + other + " too");
        break;
      }
    }
    if (!r.ok()) continue;

    words.push_back(isd);
    if (command == "dem2image") words.push_back(dem);
    if (command == "ortho") {
      words.push_back(image);
      words.push_back(dem);
    }
    const std::size_t outWord = words.size();
    words.push_back(out.string());
    if (command == "ortho-grid") {
      if (!dem.empty()) words.insert(words.end(), {"--dem", dem});
      if (!image.empty()) words.insert(words.end(), {"--image", image});
    }
    const std::vector<std::pair<std::string, std::string>> flags = {
        {"threads", "--threads"}, {"cache", "--cache"},        {"error_threshold", "--error-threshold"},
        {"type", "--type"},       {"nodata", "--nodata"},      {"step", "--step"},
        {"height", "--height"},   {"tr", "--tr"},              {"t_srs", "--t_srs"},
        {"resampling", "-r"}};
    for (const auto& [column, flag] : flags) {
      if (r.has(column)) words.insert(words.end(), {flag, r.field(column)});
    }
    for (const std::string& c : creation) words.insert(words.end(), {"-co", c});
    if (options.skipExisting) words.push_back("--skip-existing");

    std::vector<std::string> partPaths;
    for (int part = 0; part < tiles; ++part) {
      std::vector<std::string> line = words;
      line[outWord] = written[static_cast<std::size_t>(part)].string();
      if (tiles > 1) {
        std::string tile = std::to_string(part);
        tile += '/';
        tile += std::to_string(tiles);
        line.insert(line.end(), {"--tile", tile});
      }
      std::string text;
      for (const std::string& w : line) {
        if (!text.empty()) text += ' ';
        text += shellQuoted(w);
      }
      plan.partLines.push_back(text);
      partPaths.push_back(shellQuoted(line[outWord]));
    }
    if (tiles > 1) {
      std::string text = shellQuoted(options.program) + " mosaic " + shellQuoted(written.back().string());
      for (const std::string& p : partPaths) text += " " + p;
      plan.mosaicLines.push_back(text);
    }
  }
  if (!plan.errors.empty()) {
    plan.partLines.clear();  // a table with a problem gives no line at all
    plan.mosaicLines.clear();
  }
  return plan;
}

}  // namespace swath
