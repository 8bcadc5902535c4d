// rotorstudio-cli: the headless front end of the engine (docs/interfaces.md).
// Exit codes: 0 success; 1 the computation failed; 2 bad usage or bad input, with a one-line
// message on stderr naming the file, the key and the problem (printable: quoted bytes escaped;
// --verbose adds the list of a damaged session's problems).
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "distribution.hpp"
#include "rotorstudio/database/connection.hpp"
#include "rotorstudio/input_error.hpp"
#include "rotorstudio/numerics/heap_retention.hpp"
#include "rotorstudio/printable_text.hpp"
#include "rotorstudio/version.hpp"

int main(int argc, char** argv) {
  rotorstudio::numerics::retainFreedHeap();
  // Under mpirun, the ranks but 0 only evaluate candidates (distribution.hpp).
  std::unique_ptr<rotorstudio::cli::Distribution> distribution;
  try {
    distribution = std::make_unique<rotorstudio::cli::Distribution>(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "rotorstudio-cli: " << e.what() << '\n';
    return 2;
  }
  if (distribution->isWorker())
    return distribution->serve();
  CLI::App app{"RotorStudio: helicopter rotor aeroelastic analysis and vibration optimization",
               "rotorstudio-cli"};
  app.set_version_flag("--version", std::string("rotorstudio-cli ") + rotorstudio::kVersion);
  bool verbose = false;
  app.add_flag("--verbose", verbose,
               "On an error with several problems (a damaged session), list every one");
  app.fallthrough();  // --verbose also after the command's own options
  rotorstudio::cli::CommandRunner runner;
  rotorstudio::cli::register_commands(app, runner);
  // Every message goes out printable (a quoted binary byte escaped) and on one line.
  const auto fail = [](const std::string& message) {
    std::cerr << "rotorstudio-cli: " << rotorstudio::printableText(message) << '\n';
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::CallForVersion&) {
    std::cout << app.version() << '\n';
    return 0;
  } catch (const CLI::ParseError& e) {
    fail(std::string(e.what()) + " (see rotorstudio-cli --help)");
    return 2;
  }

  if (app.get_subcommands().empty()) {
    std::cerr << "rotorstudio-cli: no command given (see rotorstudio-cli --help)\n";
    return 2;
  }
  try {
    return runner.run();
  } catch (const rotorstudio::InputError& e) {
    fail(e.what());
    return 2;
  } catch (const rotorstudio::database::DatabaseError& e) {  // a file that is not a usable session
    const bool listed = verbose || e.details().size() < 2;
    fail(listed ? std::string(e.what())
                : std::string(e.what()) + " (rotorstudio-cli --verbose lists them)");
    if (verbose) {
      for (const std::string& problem : e.details())
        std::cerr << "  " << rotorstudio::printableText(problem) << '\n';
    }
    return 2;
  } catch (const std::exception& e) {
    fail(std::string("computation failed: ") + e.what());
    return 1;
  }
}
