#include <swath/text.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace swath {

bool readFileInString(std::string const& filename, std::string& str) {
  str.clear();
  // A directory opens as a stream on Linux and reads as empty; it is not a file that was read.
  std::error_code ec;
  if (std::filesystem::is_directory(filename, ec)) return false;
  std::ifstream in(filename, std::ios::in | std::ios::binary);
  if (!in) return false;
  std::ostringstream contents;
  contents << in.rdbuf();
  if (in.bad()) return false;
  str = std::move(contents).str();
  return true;
}

void sanitize(std::string& input) {
  const auto isControl = [](char c) {
    const auto byte = static_cast<unsigned char>(c);
    return (byte < 0x20 && byte != '\t' && byte != '\n') || byte == 0x7f;
  };
  std::replace_if(input.begin(), input.end(), isControl, '\n');
}

nlohmann::json stateAsJson(std::string modelState) {
  sanitize(modelState);
  std::size_t begin = modelState.find('{');
  if (begin == std::string::npos) begin = 0;
  const std::size_t last = modelState.rfind('}');
  const std::size_t end = (last == std::string::npos || last < begin) ? begin : last + 1;
  return nlohmann::json::parse(modelState.begin() + static_cast<std::ptrdiff_t>(begin),
                               modelState.begin() + static_cast<std::ptrdiff_t>(end));
}

}  // namespace swath
