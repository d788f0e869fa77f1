#include "commands.h"
#include "number_checks.h"

#include <swath/workloads/self_check.h>

#include <chrono>
#include <cstdio>
#include <iostream>

namespace swath::cli {
namespace {

struct CheckArgs {
  int grid = 400;
  int threads = 0;
};

int runCheck(const CheckArgs& args) {
  Executor executor({args.threads});
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<CheckResult> results = runSelfChecks(executor, args.grid);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::size_t points = 0;
  int failed = 0;
  std::printf("%-62s %10s %12s %10s  %s\n", "check", "points", "max error", "tolerance", "");
  for (const CheckResult& r : results) {
    points += r.points;
    if (!r.passed()) ++failed;
    std::printf("%-62s %10zu %9.2e %-2s %7.0e %-2s %s", r.name.c_str(), r.points, r.maxError,
                r.unit.c_str(), r.tolerance, r.unit.c_str(), r.passed() ? "ok" : "FAILED");
    if (r.failedPoints > 0) std::printf(" (%zu points disagree with the seed face)", r.failedPoints);
    std::printf("\n");
  }
  std::printf("%zu points in %.2f s on %d threads: %s\n", points, seconds, executor.threads(),
              failed == 0 ? "every check passed" : "SOME CHECKS FAILED");
  return failed == 0 ? 0 : 1;
}

}  // namespace

void addCheckCommand(CLI::App& app) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* cmd = app.add_subcommand(
      "check",
      "Round trips of the seed mathematics over grids swath makes itself (pixel <-> focal "
      "plane, jitter, geodetic <-> body-fixed, Lagrange on an orbit, calendar time across leap "
      "seconds), run by the batch engine and compared with the scalar seed functions.\n"
      "Example: swath check --grid 1000 --threads 2");
  cmd->add_option("--grid", args->grid, "Points per side of each check's grid (default 400)")
      ->check(CLI::Range(2, 20000));
  cmd->add_option("--threads", args->threads, "Threads (default: every core)")
      ->check(nonNegativeNumber());
  cmd->callback([args] {
    const int rc = runCheck(*args);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace swath::cli
