#include <swath/output_file.h>

#include <swath/error.h>

#include <array>
#include <cstdio>
#include <random>
#include <string>
#include <system_error>

namespace swath {

std::filesystem::path temporaryPathFor(const std::filesystem::path& finalPath) {
  std::random_device device;
  const unsigned long long token = (static_cast<unsigned long long>(device()) << 32) ^ device();
  std::array<char, 17> hex{};
  std::snprintf(hex.data(), hex.size(), "%016llx", token);
  // Appended piece by piece: g++ 12 warns falsely (-Wrestrict) on "." + std::string&&.
  std::string name(".");
  name.append(finalPath.filename().string()).append(".").append(hex.data()).append(".tmp");
  return finalPath.parent_path() / name;
}

void moveIntoPlace(const std::filesystem::path& temporaryPath,
                   const std::filesystem::path& finalPath) {
  std::error_code ec;
  std::filesystem::rename(temporaryPath, finalPath, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(temporaryPath, ignored);
    throw Error(Error::FILE_WRITE,
                "cannot move the output into place at " + finalPath.string() + ": " + ec.message(),
                "moveIntoPlace");
  }
}

void writeTextFile(const std::filesystem::path& finalPath, std::string_view text) {
  constexpr const char* kFunction = "writeTextFile";
  const std::filesystem::path temporary = temporaryPathFor(finalPath);
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr) {
    throw Error(Error::FILE_WRITE, "cannot write " + finalPath.string() + ": " +
                                       std::generic_category().message(errno),
                kFunction);
  }
  const bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size();
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw Error(Error::FILE_WRITE, "cannot write " + finalPath.string() + " (disk full?)",
                kFunction);
  }
  moveIntoPlace(temporary, finalPath);
}

}  // namespace swath
