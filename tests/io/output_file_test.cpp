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
}

}  // namespace
}  // namespace swath
