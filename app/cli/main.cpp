// rotorstudio-cli: the headless front end of the engine (docs/interfaces.md of the design).
// Exit codes: 0 success; 1 the computation failed; 2 bad usage or bad input, with a one-line
// message on stderr naming the file, the key and the problem.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "commands.hpp"
#include "rotorstudio/database/connection.hpp"
#include "rotorstudio/input_error.hpp"
#include "rotorstudio/numerics/heap_retention.hpp"
#include "rotorstudio/version.hpp"

int main(int argc, char** argv) {
  rotorstudio::numerics::retainFreedHeap();
  CLI::App app{"RotorStudio: helicopter rotor aeroelastic analysis and vibration optimization",
               "rotorstudio-cli"};
  app.set_version_flag("--version", std::string("rotorstudio-cli ") + rotorstudio::kVersion);
  rotorstudio::cli::CommandRunner runner;
  rotorstudio::cli::register_commands(app, runner);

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
    std::cerr << "rotorstudio-cli: " << e.what() << " (see rotorstudio-cli --help)\n";
    return 2;
  }

  if (app.get_subcommands().empty()) {
    std::cerr << "rotorstudio-cli: no command given (see rotorstudio-cli --help)\n";
    return 2;
  }
  try {
    return runner.run();
  } catch (const rotorstudio::InputError& e) {
    std::cerr << "rotorstudio-cli: " << e.what() << '\n';
    return 2;
  } catch (const rotorstudio::database::DatabaseError& e) {  // a file that is not a usable session
    std::cerr << "rotorstudio-cli: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "rotorstudio-cli: computation failed: " << e.what() << '\n';
    return 1;
  }
}
