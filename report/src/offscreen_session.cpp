// OffscreenSession: a QApplication for the report charts, created only when none exists.

#include <QApplication>
#include <QCoreApplication>

#include <stdexcept>

#include "rotorstudio/report/report_plots.hpp"

namespace rotorstudio::report {

namespace {

// No platform chosen and no display server: Qt's "offscreen" platform renders without one.
bool wantsOffscreen() {
  return qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY") &&
         qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
}

}  // namespace

// QApplication keeps references to argc and argv, so they live next to it.
struct OffscreenSession::Owned {
  char name[19] = "rotorstudio-report";
  char platform_option[10] = "-platform";
  char platform[10] = "offscreen";
  char* argv[4] = {name, platform_option, platform, nullptr};
  int argc = 1;
  std::unique_ptr<QApplication> app;
};

OffscreenSession::OffscreenSession() {
  if (const QCoreApplication* existing = QCoreApplication::instance()) {
    if (qobject_cast<const QApplication*>(existing) == nullptr)
      throw std::runtime_error(
          "report: a QCoreApplication/QGuiApplication already exists; Qwt charts need a "
          "QApplication");
    return;
  }
  owned_ = std::make_unique<Owned>();
  owned_->argc = wantsOffscreen() ? 3 : 1;
  owned_->app = std::make_unique<QApplication>(owned_->argc, owned_->argv);
}

OffscreenSession::~OffscreenSession() = default;

}  // namespace rotorstudio::report
