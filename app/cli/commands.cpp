#include "commands.hpp"

namespace rotorstudio::cli {

void register_commands(CLI::App& app, CommandRunner& runner) {
  addModesCommand(app, runner);
  addEvaluateCommand(app, runner);
  addOptimizeCommand(app, runner);
  addReportCommand(app, runner);
  addCrossEvaluateCommand(app, runner);
  addReproduceCommand(app, runner);
  addSweepCommand(app, runner);
  addSensitivityCommand(app, runner);
}

}  // namespace rotorstudio::cli
