#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <swath/jobs/job_plan.h>

#include "scratch.h"

#include <filesystem>
#include <fstream>

namespace swath {
namespace {

namespace fs = std::filesystem;
using testing::ElementsAre;
using testing::HasSubstr;

struct Mission {
  fs::path dir;
  fs::path csv;
  Mission() : dir(test::freshTestDir("job_plan")), csv(dir / "jobs.csv") {
    for (const char* f : {"a.json", "b.json", "dem.tif", "a.tif"}) std::ofstream(dir / f) << "x";
    fs::create_directories(dir / "out");
  }
  JobPlan plan(const std::string& text, bool skip = true) const {
    std::ofstream(csv) << text;
    return planJobs(csv, {"/opt/swath/bin/swath", skip});
  }
  std::string path(const std::string& name) const { return (dir / name).string(); }
};

TEST(JobPlan, OneLinePerJobAndPartWithAbsolutePathsAndTheOptions) {
  const Mission m;
  const JobPlan p = m.plan(
      "command,isd,dem,image,out,tiles,threads,error_threshold,co\n"
      "dem2image,a.json,dem.tif,,out/lut.tif,3,2,0.01,BLOCKYSIZE=64 COMPRESS=DEFLATE\n"
      "ortho,b.json,dem.tif,a.tif,out/o.tif,,,,\n");
  ASSERT_TRUE(p.errors.empty()) << p.errors.front();
  const std::string common = "/opt/swath/bin/swath dem2image " + m.path("a.json") + " " +
                             m.path("dem.tif") + " ";
  const std::string options =
      " --threads 2 --error-threshold 0.01 -co BLOCKYSIZE=64 -co COMPRESS=DEFLATE --skip-existing";
  EXPECT_THAT(p.partLines,
              ElementsAre(common + m.path("out/lut.part-0-of-3.tif") + options + " --tile 0/3",
                          common + m.path("out/lut.part-1-of-3.tif") + options + " --tile 1/3",
                          common + m.path("out/lut.part-2-of-3.tif") + options + " --tile 2/3",
                          "/opt/swath/bin/swath ortho " + m.path("b.json") + " " +
                              m.path("a.tif") + " " + m.path("dem.tif") + " " +
                              m.path("out/o.tif") + " --skip-existing"));
  EXPECT_THAT(p.mosaicLines,
              ElementsAre("/opt/swath/bin/swath mosaic " + m.path("out/lut.vrt") + " " +
                          m.path("out/lut.part-0-of-3.tif") + " " +
                          m.path("out/lut.part-1-of-3.tif") + " " +
                          m.path("out/lut.part-2-of-3.tif")));
}

TEST(JobPlan, PartNamesArePaddedAlikeAndQuotedForTheShell) {
  EXPECT_EQ(partOutputPath("d/x.tif", 3, 12), fs::path("d/x.part-03-of-12.tif"));
  EXPECT_EQ(partOutputPath("d/x.tif", 0, 1), fs::path("d/x.tif"));
  EXPECT_EQ(shellQuoted("/a/b-c_d.tif"), "/a/b-c_d.tif");
  EXPECT_EQ(shellQuoted("my dem's.tif"), "'my dem'\\''s.tif'");
  EXPECT_EQ(shellQuoted("$HOME"), "'$HOME'");
  EXPECT_EQ(shellQuoted(""), "''");
}

TEST(JobPlan, EveryProblemNamesTheLineAndColumnAndNoLineIsGiven) {
  const Mission m;
  const JobPlan p = m.plan(
      "command,isd,dem,image,out,tiles,step,type\n"
      "dem2image,a.json,missing.tif,,out/1.tif,,,\n"
      "ortho,a.json,dem.tif,,out/2.tif,0,,\n"
      "ortho-grid,a.json,,,nowhere/3.tif,2,4,Float32\n"
      "dem2img,a.json,dem.tif,,out/4.tif,,,\n"
      "dem2image,a.json,dem.tif,,out/5.tif,,,\n"
      "dem2image,b.json,dem.tif,,out/5.tif,,,\n"
      "dem2image,a.json,dem.tif,,dem.tif,,,\n"
      "dem2image,a.json,dem.tif,,out/8.tif,,,Float16\n");
  EXPECT_TRUE(p.partLines.empty());
  const std::string csv = m.csv.string();
  EXPECT_THAT(p.errors,
              ElementsAre(csv + " line 2, column dem: " + m.path("missing.tif") + " does not exist",
                          csv + " line 3, column image: ortho needs it",
                          csv + " line 3, column tiles: '0' is not a whole number from 1 to 100000",
                          csv + " line 4, column type: not an option of ortho-grid",
                          csv + " line 4, column out: its folder " + m.path("nowhere") +
                              " does not exist",
                          csv + " line 5, column command: 'dem2img' is not dem2image, ortho-grid or ortho",
                          csv + " line 7, column out: " + m.path("out/5.tif") +
                              " is written by line 6 too",
                          csv + " line 8, column out: " + m.path("dem.tif") +
                              " is one of its inputs",
                          csv + " line 9, column type: 'Float16' is not Float64 or Float32"));
}

TEST(JobPlan, RefusesUnknownColumnsAndAMissingRequiredOne) {
  const Mission m;
  const JobPlan p = m.plan("command,isd,outt\n");
  EXPECT_THAT(p.errors, ElementsAre(HasSubstr("line 1, column outt: not a column of swath plan"),
                                    HasSubstr("line 1: the header has no column out")));
}

}  // namespace
}  // namespace swath
