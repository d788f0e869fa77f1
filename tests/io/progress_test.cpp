// Progress: GDAL's callback convention, the delayed terminal bar, scaling, cancellation, and
// the thread-safe counter.

#include <swath/progress.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <thread>
#include <vector>

namespace swath {
namespace {

std::string contents(std::FILE* file) {
  std::fflush(file);
  std::rewind(file);
  std::string out;
  for (int c = std::fgetc(file); c != EOF; c = std::fgetc(file)) out.push_back(static_cast<char>(c));
  return out;
}

TEST(Progress, TerminalBarDrawsGdalsTicks) {
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  const Progress bar = Progress::terminal(out, 0.0);
  for (int i = 0; i <= 100; ++i) EXPECT_TRUE(bar(i / 100.0));
  EXPECT_EQ(contents(out), "0...10...20...30...40...50...60...70...80...90...100 - done.\n");
  std::fclose(out);
}

TEST(Progress, TerminalBarJumpsAndStartsWithTheMessage) {
  std::FILE* out = std::tmpfile();
  const Progress bar = Progress::terminal(out, 0.0);
  bar(0.26, "dem2image");
  EXPECT_EQ(contents(out), "dem2image 0...10...20..");  // 0.26: tick 10 of 40, 20 is tick 8
  bar(0.5);
  EXPECT_EQ(contents(out), "dem2image 0...10...20...30...40...50");
  bar(1.0);
  EXPECT_EQ(contents(out), "dem2image 0...10...20...30...40...50...60...70...80...90...100 - done.\n");
  bar(1.0);  // a counter's last add() and its finish() both report the end: one " - done."
  EXPECT_EQ(contents(out), "dem2image 0...10...20...30...40...50...60...70...80...90...100 - done.\n");
  bar(0.0);  // a new bar
  bar(1.0);
  EXPECT_EQ(contents(out), "dem2image 0...10...20...30...40...50...60...70...80...90...100 - done.\n"
                           "0...10...20...30...40...50...60...70...80...90...100 - done.\n");
  std::fclose(out);
}

TEST(Progress, QuickWorkPrintsNothing) {
  std::FILE* out = std::tmpfile();
  const Progress bar = Progress::terminal(out, 3600.0);
  bar(0.0);
  bar(0.5);
  bar(1.0);
  EXPECT_EQ(contents(out), "");
  std::fclose(out);
}

struct Recorder {
  std::vector<double> fractions;
  double cancelAt = 2.0;
  static int CPL_STDCALL callback(double f, const char*, void* data) {
    auto* self = static_cast<Recorder*>(data);
    self->fractions.push_back(f);
    return f < self->cancelAt ? TRUE : FALSE;
  }
};

TEST(Progress, ScaledPartsMapOntoTheWhole) {
  Recorder r;
  const Progress whole = Progress::fromGdal(&Recorder::callback, &r);
  const Progress second = whole.scaled(0.25, 0.75);
  second(0.0);
  second(0.5);
  second(1.0);
  // And through the GDAL-style pair, as GDAL itself would call it.
  second.gdalFunction()(0.2, "", second.gdalData());
  EXPECT_EQ(r.fractions, (std::vector<double>{0.25, 0.5, 0.75, 0.35}));
}

TEST(Progress, CallbackCancels) {
  Recorder r;
  r.cancelAt = 0.5;
  const Progress p = Progress::fromGdal(&Recorder::callback, &r);
  EXPECT_TRUE(p(0.4));
  EXPECT_FALSE(p(0.6));
  EXPECT_FALSE(p.scaled(0.5, 1.0)(0.1));
}

TEST(Progress, QuietNeverCancelsAndClamps) {
  const Progress q = Progress::quiet();
  EXPECT_TRUE(q(-1.0));
  EXPECT_TRUE(q(2.0));
  Recorder r;
  const Progress p = Progress::fromGdal(&Recorder::callback, &r);
  p(-0.5);
  p(1.5);
  EXPECT_EQ(r.fractions, (std::vector<double>{0.0, 1.0}));
}

TEST(ProgressCounter, ThreadsAddUpAndFractionsNeverDecrease) {
  Recorder r;
  const Progress p = Progress::fromGdal(&Recorder::callback, &r);
  ProgressCounter counter(p, 4000);
  std::vector<std::thread> workers;
  for (int t = 0; t < 4; ++t) {
    workers.emplace_back([&] {
      for (int i = 0; i < 1000; ++i) counter.add(1);
    });
  }
  for (auto& w : workers) w.join();
  EXPECT_TRUE(counter.finish());
  ASSERT_GE(r.fractions.size(), 2u);
  EXPECT_EQ(r.fractions.front(), 0.0);
  EXPECT_EQ(r.fractions.back(), 1.0);
  for (std::size_t i = 1; i < r.fractions.size(); ++i) {
    EXPECT_LE(r.fractions[i - 1], r.fractions[i]);
  }
}

TEST(ProgressCounter, CancellationReachesEveryWorker) {
  Recorder r;
  r.cancelAt = 0.5;
  const Progress p = Progress::fromGdal(&Recorder::callback, &r);
  ProgressCounter counter(p, 10);
  EXPECT_TRUE(counter.add(4));
  EXPECT_FALSE(counter.add(2));
  EXPECT_TRUE(counter.cancelled());
  EXPECT_FALSE(counter.add(1));
}

}  // namespace
}  // namespace swath
