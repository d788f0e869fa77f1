#pragma once
// Each subcommand of `swath` lives in its own file and registers itself on the app.

#include <CLI/CLI.hpp>

namespace swath::cli {

void addBenchCommand(CLI::App& app);
void addCheckCommand(CLI::App& app);
void addInfoCommand(CLI::App& app);
void addPointsCommands(CLI::App& app);
void addCamtestCommand(CLI::App& app);
void addOrthoGridCommand(CLI::App& app);
void addDem2imageCommand(CLI::App& app);
void addSynthCommand(CLI::App& app);
void addOrthoCommand(CLI::App& app);
void addMosaicCommand(CLI::App& app);
void addPlanCommand(CLI::App& app);

/// Parses the command line and runs its command; the exit status (errors said on stderr).
int runCommandLine(int argc, char** argv);

}  // namespace swath::cli
