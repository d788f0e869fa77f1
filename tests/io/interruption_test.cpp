// SIGINT, SIGTERM and SIGHUP through swath's handling, in a child process each (gtest death
// tests): the status is 128 + the signal, the line names the command and the output being
// written, the pending temporary file is removed, and after the signal every Progress cancels
// and no output is moved into place.

#include <swath/error.h>
#include <swath/interruption.h>
#include <swath/output_file.h>
#include <swath/progress.h>

#include <gtest/gtest.h>

#include "scratch.h"

#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>
#include <unistd.h>

namespace swath {
namespace {

namespace fs = std::filesystem;

class Interruption : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    dir_ = test::freshTestDir("interruption");
  }
  fs::path dir_;
};

// The work never looks at its progress: the waiting thread ends the process after the grace
// period, removing the temporary file itself.
[[noreturn]] void stuckWriter(const fs::path& dir, int signal) {
  handleInterruptions("dem2image", 0.2);
  const fs::path temporary = temporaryPathFor(dir / "lut.tif");
  std::ofstream(temporary) << "half a raster";
  std::ofstream(dir / "temporary_name") << temporary.string();
  kill(getpid(), signal);  // to the process, as kill(1) does: raise() targets one thread
  for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
}

TEST_P(Interruption, StuckWorkIsEndedAndItsTemporaryFileRemoved) {
  const int signal = GetParam();
  EXPECT_EXIT(stuckWriter(dir_, signal), ::testing::ExitedWithCode(128 + signal),
              "swath: dem2image interrupted by " + signalName(signal) + "; not written: .*lut.tif");
  std::ifstream in(dir_ / "temporary_name");
  std::string temporary;
  std::getline(in, temporary);
  ASSERT_FALSE(temporary.empty());
  EXPECT_FALSE(fs::exists(temporary)) << temporary;
  EXPECT_FALSE(fs::exists(dir_ / "lut.tif"));
}

// The work notices through its Progress, unwinds (its writer discards its file) and exits;
// an output finished after the signal is not moved into place.
[[noreturn]] void cooperativeWriter(const fs::path& dir, int signal) {
  handleInterruptions("ortho", 10.0);
  const fs::path finished = temporaryPathFor(dir / "ortho.tif");
  std::ofstream(finished) << "a whole raster";
  kill(getpid(), signal);  // to the process, as kill(1) does: raise() targets one thread
  const Progress progress = Progress::quiet();
  while (progress(0.5)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  // The GDAL face of the same Progress cancels too.
  if (progress.gdalFunction()(0.6, "", progress.gdalData()) != FALSE) std::_Exit(3);
  try {
    moveIntoPlace(finished, dir / "ortho.tif");
    std::_Exit(4);
  } catch (const Error& e) {
    if (e.getMessage().find("interrupted") == std::string::npos) std::_Exit(5);
  }
  exitInterrupted();
}

TEST_P(Interruption, CooperativeWorkStopsAndPublishesNothing) {
  const int signal = GetParam();
  EXPECT_EXIT(cooperativeWriter(dir_, signal), ::testing::ExitedWithCode(128 + signal),
              "swath: ortho interrupted by " + signalName(signal) + "; not written: .*ortho.tif");
  EXPECT_FALSE(fs::exists(dir_ / "ortho.tif"));
  EXPECT_TRUE(fs::is_empty(dir_)) << "left behind: " << fs::directory_iterator(dir_)->path();
}

INSTANTIATE_TEST_SUITE_P(Signals, Interruption, ::testing::Values(SIGINT, SIGTERM, SIGHUP),
                         [](const auto& info) { return signalName(info.param); });

TEST(InterruptionNames, SignalsAreNamedAsKillDoes) {
  EXPECT_EQ(signalName(SIGINT), "SIGINT");
  EXPECT_EQ(signalName(SIGTERM), "SIGTERM");
  EXPECT_EQ(signalName(SIGHUP), "SIGHUP");
  EXPECT_EQ(interruptionSignal(), 0);
}

}  // namespace
}  // namespace swath
