// swath plan: a table of raster jobs turned into one command line per job and part, for GNU
// parallel or a Slurm job array (swath/jobs/job_plan.h has the columns and the checks).
#include "commands.h"

#include <swath/error_text.h>
#include <swath/jobs/job_plan.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <system_error>

namespace swath::cli {
namespace {

struct PlanArgs {
  std::string csv;
  bool mosaics = false;
  bool noSkipExisting = false;
  std::string program;
};

/// The running program's absolute path, so that the lines run from any folder or node that
/// sees the same file system.
std::string runningProgram() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("swath") : self.string();
}

int run(const PlanArgs& a) {
  JobPlanOptions options;
  options.program = a.program.empty() ? runningProgram() : a.program;
  options.skipExisting = !a.noSkipExisting;
  const JobPlan plan = planJobs(a.csv, options);
  // Every problem first, and then nothing on stdout: a half plan must not reach a scheduler.
  for (const std::string& e : plan.errors) std::cerr << "swath: error: " << escapedControls(e) << "\n";
  if (!plan.errors.empty()) return 1;
  for (const std::string& line : a.mosaics ? plan.mosaicLines : plan.partLines) {
    std::cout << line << "\n";
  }
  std::cout.flush();
  return std::cout ? 0 : 1;
}

}  // namespace

void addPlanCommand(CLI::App& app) {
  auto a = std::make_shared<PlanArgs>();
  CLI::App* cmd = app.add_subcommand(
      "plan",
      "Read a table of jobs (CSV with a header: command,isd,dem,image,out and options such as "
      "tiles, threads, error_threshold; README.md lists every column), check every input "
      "exists and is readable and every value is valid, then print one command line per job "
      "and part (line K + 1 is Slurm array task K), or with --mosaics one `swath mosaic` line "
      "per job of several tiles. Relative paths are from the CSV's folder; lines carry "
      "absolute paths and --skip-existing.\n"
      "Example: swath plan jobs.csv > parts.txt && parallel -j 2 < parts.txt");
  cmd->add_option("JOBS", a->csv, "The table of jobs (CSV)")->required();
  cmd->add_flag("--mosaics", a->mosaics,
                "Print the mosaic line of every job of several tiles instead (run them once the "
                "parts are done)");
  cmd->add_flag("--no-skip-existing", a->noSkipExisting,
                "Leave --skip-existing off the lines (every part recomputed when rerun)");
  cmd->add_option("--swath", a->program,
                  "The swath program the lines run (default: this one's absolute path)");
  cmd->callback([a] {
    const int status = run(*a);
    if (status != 0) throw CLI::RuntimeError(status);
  });
}

}  // namespace swath::cli
