#pragma once
/// Temporary files that a killed run left behind (SIGKILL, a crash, an out-of-memory kill: the
/// cases where swath cannot remove them itself), found and removed by the next run that
/// writes the same output, without ever touching a file that a live run is still writing.
///
/// A temporary name carries its writer: ".<file name>.<16 hex digits>.<pid>-<pid namespace>@<host>.tmp".
/// A file of that form is stale when its host and PID namespace are this process's and no
/// process of that pid exists (kill(pid, 0) fails with ESRCH). A reused pid keeps the file (it
/// may be a live run's); a file of another host or namespace is never removed, since no run
/// here can tell whether its writer lives (a cluster node, a container: see README.md).

#include <filesystem>
#include <string>
#include <vector>

namespace swath::detail {

/// "<pid>-<pid namespace>@<host>" of this process, for its temporary names.
std::string temporaryOwnerTag();

/// Removes, in finalPath's folder, the temporary files of finalPath (and their ".aux.xml")
/// whose writer was a process of this host that has ended. Returns what it removed.
std::vector<std::filesystem::path> removeStaleTemporaries(const std::filesystem::path& finalPath);

}  // namespace swath::detail
