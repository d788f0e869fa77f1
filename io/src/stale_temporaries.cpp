#include "stale_temporaries.h"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <string_view>
#include <system_error>
#include <unistd.h>

namespace swath::detail {

namespace {

constexpr std::size_t kTokenDigits = 16;
constexpr std::string_view kSuffix = ".tmp";
constexpr std::string_view kAuxSuffix = ".aux.xml";

/// The inode of this process's PID namespace ("pid:[4026531836]" -> "4026531836"), or empty
/// where /proc does not say: pids of two namespaces cannot be compared.
std::string pidNamespace() {
  char link[64] = {};
  const ssize_t length = readlink("/proc/self/ns/pid", link, sizeof(link) - 1);
  if (length <= 0) return {};
  const std::string_view text(link, static_cast<std::size_t>(length));
  const std::size_t open = text.find('['), close = text.find(']');
  if (open == std::string_view::npos || close == std::string_view::npos || close <= open + 1) {
    return {};
  }
  return std::string(text.substr(open + 1, close - open - 1));
}

std::string hostName() {
  char name[256] = {};
  if (gethostname(name, sizeof(name) - 1) != 0 || name[0] == '\0') return {};
  std::string host(name);
  for (char& c : host) {
    if (c == '/') c = '_';
  }
  return host;
}

/// "-<pid namespace>@<host>": what a stale file's tag must end with (empty when unknown).
struct Machine {
  std::string suffix;
  Machine() {
    const std::string ns = pidNamespace(), host = hostName();
    // Appended piece by piece: g++ 12 warns falsely (-Wrestrict) on "-" + std::string.
    if (!ns.empty() && !host.empty()) suffix.append("-").append(ns).append("@").append(host);
  }
};

const Machine& machine() {
  static const Machine m;
  return m;
}

bool allDigits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

bool allHex(std::string_view s) {
  for (char c : s) {
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  }
  return true;
}

/// The writer's pid when `name` is a temporary name of `finalName` written on this machine,
/// else 0.
pid_t writerOnThisMachine(std::string_view name, const std::string& finalName) {
  const std::string& here = machine().suffix;
  std::string prefix(".");
  prefix.append(finalName).append(".");
  if (here.empty() || !name.starts_with(prefix) || !name.ends_with(kSuffix)) return 0;
  std::string_view middle = name.substr(prefix.size());
  middle.remove_suffix(kSuffix.size());
  if (middle.size() <= kTokenDigits + 1 || middle[kTokenDigits] != '.' ||
      !allHex(middle.substr(0, kTokenDigits))) {
    return 0;
  }
  const std::string_view tag = middle.substr(kTokenDigits + 1);
  if (!tag.ends_with(here)) return 0;
  const std::string_view pid = tag.substr(0, tag.size() - here.size());
  if (!allDigits(pid) || pid.size() > 9) return 0;
  return static_cast<pid_t>(std::atol(std::string(pid).c_str()));
}

bool processEnded(pid_t pid) {
  if (pid <= 0 || pid == getpid()) return false;
  // EPERM: it exists (another user's); only "no such process" says it has ended.
  return kill(pid, 0) != 0 && errno == ESRCH;
}

}  // namespace

std::string temporaryOwnerTag() {
  const std::string& here = machine().suffix;
  // Unknown namespace or host: a tag no sweep will ever match.
  return std::to_string(getpid()) + (here.empty() ? std::string("-unknown") : here);
}

std::vector<std::filesystem::path> removeStaleTemporaries(const std::filesystem::path& finalPath) {
  std::vector<std::filesystem::path> removed;
  const std::string finalName = finalPath.filename().string();
  const std::filesystem::path folder =
      finalPath.parent_path().empty() ? std::filesystem::path(".") : finalPath.parent_path();
  std::error_code ec;
  std::filesystem::directory_iterator entries(folder, ec);
  if (ec) return removed;  // the write itself will name the folder's problem
  for (const std::filesystem::directory_entry& entry : entries) {
    std::string name = entry.path().filename().string();
    // A side-car whose temporary file is already gone is judged by the temporary's name.
    std::string_view judged(name);
    if (judged.ends_with(kAuxSuffix)) judged.remove_suffix(kAuxSuffix.size());
    if (!processEnded(writerOnThisMachine(judged, finalName))) continue;
    std::error_code ignored;
    if (std::filesystem::remove(entry.path(), ignored)) removed.push_back(entry.path());
  }
  return removed;
}

}  // namespace swath::detail
