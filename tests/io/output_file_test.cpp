// Outputs appear whole or not at all: text files through a temporary name, replaced atomically,
// nothing left behind when the folder is missing.

#include <swath/error.h>
#include <swath/output_file.h>

#include <gtest/gtest.h>

#include "scratch.h"

#include <algorithm>
#include <filesystem>
#include <vector>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace swath {
namespace {

namespace fs = std::filesystem;

fs::path freshDir() { return test::freshTestDir("output_file"); }

std::string contents(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(OutputFile, TemporaryNamesAreHiddenBesideTheTargetAndDiffer) {
  const fs::path target = fs::path("/data/run") / "lut.tif";
  const fs::path a = temporaryPathFor(target), b = temporaryPathFor(target);
  EXPECT_EQ(a.parent_path(), target.parent_path());
  EXPECT_EQ(a.filename().string().rfind(".lut.tif.", 0), 0u) << a;
  EXPECT_EQ(a.extension(), ".tmp");
  EXPECT_NE(a, b);
}

TEST(OutputFile, WritesAndReplacesWholeFilesLeavingNoTemporary) {
  const fs::path dir = freshDir();
  writeTextFile(dir / "a.json", "{\"first\": 1}\n");
  writeTextFile(dir / "a.json", "{\"second\": 2}\n");
  EXPECT_EQ(contents(dir / "a.json"), "{\"second\": 2}\n");
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST(OutputFile, MissingFolderIsNamedAndNothingAppears) {
  const fs::path dir = freshDir();
  try {
    writeTextFile(dir / "missing" / "a.json", "x");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.getError(), Error::FILE_WRITE);
    EXPECT_NE(e.getMessage().find("missing/a.json"), std::string::npos) << e.getMessage();
  }
  EXPECT_FALSE(fs::exists(dir / "missing"));
}

TEST(OutputFile, PendingOutputsAreKnownUntilMovedOrDiscarded) {
  const fs::path dir = freshDir();
  const auto pending = [](const fs::path& output) {
    const std::vector<fs::path> all = outputsInProgress();
    return std::find(all.begin(), all.end(), output) != all.end();
  };
  const fs::path kept = temporaryPathFor(dir / "kept.txt");
  const fs::path dropped = temporaryPathFor(dir / "dropped.txt");
  std::ofstream(kept) << "kept";
  std::ofstream(dropped) << "dropped";
  std::ofstream(fs::path(dropped.string() + ".aux.xml")) << "<PAMDataset/>";
  EXPECT_TRUE(pending(dir / "kept.txt"));
  EXPECT_TRUE(pending(dir / "dropped.txt"));
  moveIntoPlace(kept, dir / "kept.txt");
  discardTemporary(dropped);
  EXPECT_FALSE(pending(dir / "kept.txt"));
  EXPECT_FALSE(pending(dir / "dropped.txt"));
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename());
  EXPECT_EQ(names, std::vector<std::string>{"kept.txt"});
}

TEST(OutputFile, SideCarsMoveWithTheirOutputAndWrittenOutputsAreKnown) {
  const fs::path dir = freshDir();
  keepOutputOutcomes();
  const auto contains = [](const std::vector<fs::path>& all, const fs::path& output) {
    return std::find(all.begin(), all.end(), output) != all.end();
  };
  const fs::path temporary = temporaryPathFor(dir / "lut.tif");
  std::ofstream(temporary) << "raster";
  std::ofstream(fs::path(temporary.string() + ".aux.xml")) << "<PAMDataset/>";
  moveIntoPlace(temporary, dir / "lut.tif");
  EXPECT_EQ(contents(dir / "lut.tif.aux.xml"), "<PAMDataset/>");
  EXPECT_TRUE(contains(outputsWritten(), dir / "lut.tif"));
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"lut.tif", "lut.tif.aux.xml"}));

  // Withdrawn with the rest of a set that failed: gone, side-car too, and listed as such.
  withdrawOutput(dir / "lut.tif");
  EXPECT_FALSE(fs::exists(dir / "lut.tif"));
  EXPECT_FALSE(fs::exists(dir / "lut.tif.aux.xml"));
  EXPECT_FALSE(contains(outputsWritten(), dir / "lut.tif"));
  EXPECT_TRUE(contains(outputsWithdrawn(), dir / "lut.tif"));

  // Written again: listed once, as written, however often it was written before.
  for (int i = 0; i < 3; ++i) {
    const fs::path again = temporaryPathFor(dir / "lut.tif");
    std::ofstream(again) << "raster";
    moveIntoPlace(again, dir / "lut.tif");
  }
  const std::vector<fs::path> written = outputsWritten();
  EXPECT_EQ(std::count(written.begin(), written.end(), dir / "lut.tif"), 1);
  EXPECT_FALSE(contains(outputsWithdrawn(), dir / "lut.tif"));
}

// SIGKILL leaves a temporary file that no swath code can remove; the next run writing the same
// output removes it once its writer is known to have ended, and nothing else.
TEST(OutputFile, TemporariesOfKilledRunsOfThisMachineAreRemovedByTheNextRunOnly) {
  const fs::path dir = freshDir();
  const fs::path target = dir / "lut.tif";
  const fs::path first = temporaryPathFor(target);
  std::ofstream(first) << "this run's own";
  // The writer's part of the name: ".lut.tif.<16 hex>.<pid>-<pid namespace>@<host>.tmp".
  const std::string name = first.filename().string();
  std::string pidPart(".");
  pidPart.append(std::to_string(getpid())).append("-");
  const std::size_t at = name.find('@'), pidAt = name.find(pidPart);
  ASSERT_EQ(name.rfind(".lut.tif.", 0), 0u) << name;
  ASSERT_NE(pidAt, std::string::npos) << name;
  ASSERT_NE(at, std::string::npos) << name;
  const std::string pidNamespace = name.substr(pidAt + pidPart.size(), at - pidAt - pidPart.size());
  const std::string host = name.substr(at + 1, name.size() - at - 1 - 4);
  ASSERT_FALSE(pidNamespace.empty());
  ASSERT_FALSE(host.empty());

  // A pid that has surely ended: a child that exited and was reaped.
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) _exit(0);
  ASSERT_EQ(waitpid(child, nullptr, 0), child);
  const std::string dead = std::to_string(child);
  const auto temporary = [&](const std::string& output, const std::string& token,
                             const std::string& pid, const std::string& ns,
                             const std::string& where) {
    std::string name(".");
    name.append(output).append(".").append(token).append(".").append(pid).append("-");
    return dir / name.append(ns).append("@").append(where).append(".tmp");
  };
  const fs::path stale = temporary("lut.tif", "0123456789abcdef", dead, pidNamespace, host);
  const fs::path staleAux = fs::path(stale.string() + ".aux.xml");
  const fs::path orphanAux = fs::path(
      temporary("lut.tif", "fedcba9876543210", dead, pidNamespace, host).string() + ".aux.xml");
  const std::vector<fs::path> kept = {
      temporary("lut.tif", "1111111111111111", "1", pidNamespace, host),   // pid 1 lives
      temporary("lut.tif", "2222222222222222", dead, pidNamespace, host + ".other"),
      temporary("lut.tif", "3333333333333333", dead, pidNamespace + "7", host),
      temporary("dem.tif", "4444444444444444", dead, pidNamespace, host),  // not this output
      dir / ".lut.tif.5555555555555555.tmp",                                 // no writer named
      dir / (std::string("lut.tif.").append(dead).append(".tmp")),         // not swath's naming
  };
  for (const fs::path& p : kept) std::ofstream(p) << "kept";
  for (const fs::path& p : {stale, staleAux, orphanAux}) std::ofstream(p) << "stale";

  testing::internal::CaptureStderr();
  const fs::path second = temporaryPathFor(target);
  const std::string said = testing::internal::GetCapturedStderr();
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_FALSE(fs::exists(staleAux));
  EXPECT_FALSE(fs::exists(orphanAux));
  for (const fs::path& p : kept) EXPECT_TRUE(fs::exists(p)) << p;
  EXPECT_TRUE(fs::exists(first)) << "a live run's own temporary file";
  EXPECT_NE(said.find("swath: removed " + stale.string() + ", left by an earlier run"),
            std::string::npos)
      << said;
  EXPECT_EQ(std::count(said.begin(), said.end(), '\n'), 3) << said;
  discardTemporary(first);
  discardTemporary(second);
}

}  // namespace
}  // namespace swath
