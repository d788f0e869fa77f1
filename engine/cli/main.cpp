#include "commands.h"
#include "raster_options.h"

#include <swath/error.h>
#include <swath/error_text.h>
#include <swath/interruption.h>
#include <swath/simd_target.h>
#include <swath/version.h>

#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>

namespace {

/// The command a line names (its first word that is not an option), for the interruption line.
std::string commandName(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (argv[i][0] != '-') return argv[i];
  }
  return {};
}

/// What `swath --help` says of each command, one line each; `swath COMMAND --help` gives the
/// whole of its description.
const std::map<std::string, std::string>& commandSummaries() {
  static const std::map<std::string, std::string> summaries = {
      {"dem2image", "DEM-to-image lookup table: the image line and sample of every DEM pixel"},
      {"ortho-grid", "GDAL geolocation arrays (and a VRT for gdalwarp -geoloc) of an image"},
      {"ortho", "Orthoimage of an image on a DEM, on the DEM's grid or any SRS and resolution"},
      {"mosaic", "Join the --tile parts of one raster job into one VRT (GDALBuildVRT)"},
      {"plan", "Check a CSV table of jobs and print one command line per job and part"},
      {"synth", "A synthetic scene: DEM, line-scan and frame cameras, their ISDs and images"},
      {"info", "What an ISD describes, and every warning reading it raised"},
      {"image2ground", "Image pixels (CSV) to body-fixed ground points at a height"},
      {"ground2image", "Body-fixed ground points (CSV) to the image pixels that see them"},
      {"camtest", "Image -> ground -> image round trip over the whole image (cam_test)"},
      {"check", "Round trips of the seed mathematics, batch engine against scalar"},
      {"bench", "Throughput of every kernel and pipeline on this machine"},
  };
  return summaries;
}

class CommandListFormatter : public CLI::Formatter {
 public:
  std::string make_subcommand(const CLI::App* sub) const override {
    const auto& summaries = commandSummaries();
    const auto found = summaries.find(sub->get_name());
    std::ostringstream out;
    CLI::detail::format_help(out, sub->get_display_name(true),
                             found != summaries.end() ? found->second : sub->get_description(),
                             get_column_width());
    return out.str();
  }
};

}  // namespace

int main(int argc, char** argv) {
  // First, before any thread exists: SIGINT, SIGTERM, SIGHUP end the run cleanly.
  swath::handleInterruptions(commandName(argc, argv));
  const int status = swath::cli::runCommandLine(argc, argv);
  // Interrupted, whether the work stopped with an error or finished regardless.
  if (swath::interruptionSignal() != 0) swath::exitInterrupted();
  return status;
}

namespace swath::cli {

int runCommandLine(int argc, char** argv) {
  // SWATH_SIMD is read first, so that a value this CPU cannot run stops swath before any work.
  std::string simd;
  try {
    simd = swath::simdTargetName();
  } catch (const swath::Error& e) {
    std::cerr << "swath: error: " << swath::escapedControls(e.getMessage()) << "\n";
    return 1;
  }
  CLI::App app{"swath: planetary camera geometry at raster scale.\n"
               "Run `swath COMMAND --help` for the options of a command.\n"
               "SWATH_SIMD=baseline|sse4|avx2|avx512 forces the batch kernels' instruction set "
               "(default: the widest this CPU has).",
               "swath"};
  app.set_version_flag("--version", swath::versionString() + "\nSIMD: " + simd);
  app.formatter(std::make_shared<CommandListFormatter>());
  app.require_subcommand(0, 1);
  // The raster pipelines first: they are the main job.
  swath::cli::addDem2imageCommand(app);
  swath::cli::addOrthoGridCommand(app);
  swath::cli::addOrthoCommand(app);
  // Scale-out: parts of one job joined, and a table of jobs planned for a cluster.
  swath::cli::addMosaicCommand(app);
  swath::cli::addPlanCommand(app);
  swath::cli::addSynthCommand(app);
  swath::cli::addInfoCommand(app);
  swath::cli::addPointsCommands(app);
  swath::cli::addCamtestCommand(app);
  swath::cli::addCheckCommand(app);
  swath::cli::addBenchCommand(app);

  try {
    std::vector<std::string> arguments = swath::cli::gdalStyleArguments(argc, argv);
    app.parse(arguments);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    // The help to read is the command's, when the error is in a command's arguments.
    std::string help = "swath";
    for (const CLI::App* command : app.get_subcommands()) help += " " + command->get_name();
    // Every message is one line, whatever the arguments it quotes hold.
    std::cerr << "swath: " << swath::escapedControls(e.what()) << " (see " << help << " --help)\n";
    return 2;
  } catch (const swath::Error& e) {
    // The error of work stopped by an interruption is said by the interruption's line.
    if (swath::interruptionSignal() != 0) swath::exitInterrupted();
    std::cerr << "swath: error: " << swath::escapedControls(e.getMessage()) << "\n";
    return 1;
  } catch (const std::exception& e) {
    if (swath::interruptionSignal() != 0) swath::exitInterrupted();
    std::cerr << "swath: error: " << swath::escapedControls(e.what()) << "\n";
    return 1;
  }
  if (app.get_subcommands().empty()) {
    std::cout << app.help();
    return 2;
  }
  return 0;
}

}  // namespace swath::cli
