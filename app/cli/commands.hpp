#pragma once
// The subcommands of rotorstudio-cli. Each command registers its options on the CLI11 app and
// leaves the action to run after parsing, so that parse errors and computation errors are
// reported with their own exit codes by main().
#include <CLI/CLI.hpp>

#include <functional>

namespace rotorstudio::cli {

// Holds the action of the subcommand the user chose; run() returns the process exit code.
class CommandRunner {
 public:
  void set(std::function<int()> action) { action_ = std::move(action); }
  int run() const { return action_ ? action_() : 2; }

 private:
  std::function<int()> action_;
};

void register_commands(CLI::App& app, CommandRunner& runner);

// One function per subcommand, each in its own file (modes_command.cpp, ...).
void addModesCommand(CLI::App& app, CommandRunner& runner);
void addEvaluateCommand(CLI::App& app, CommandRunner& runner);
void addOptimizeCommand(CLI::App& app, CommandRunner& runner);
void addReportCommand(CLI::App& app, CommandRunner& runner);
void addCrossEvaluateCommand(CLI::App& app, CommandRunner& runner);
void addReproduceCommand(CLI::App& app, CommandRunner& runner);
void addSweepCommand(CLI::App& app, CommandRunner& runner);
void addSensitivityCommand(CLI::App& app, CommandRunner& runner);

}  // namespace rotorstudio::cli
