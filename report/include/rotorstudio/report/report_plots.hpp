#pragma once
// Report figures rendered offscreen to PNG files with Qwt. Plain data in, PNG files out: no
// engine or Qt type appears here. Rendering uses Qt widgets, so every call must come from the
// thread that owns the QApplication (the main thread); keep one OffscreenSession alive around
// a batch of renderPng calls.

#include <memory>
#include <string>

#include "rotorstudio/report/charts.hpp"

namespace rotorstudio::report {

// Both throw std::invalid_argument for inconsistent sizes, empty data, non-finite values or a
// non-positive size (the message names the chart title and the problem) and std::runtime_error
// naming the path when the file cannot be written. width/height in pixels. If no QApplication
// exists, a temporary OffscreenSession is created for the call.
void renderPng(const BarChart& chart, const std::string& path, int width = 900, int height = 540);
void renderPng(const LineChart& chart, const std::string& path, int width = 900, int height = 540);

// RAII: makes sure a QApplication exists for the calls above. If none exists it creates one (with
// the "offscreen" platform when QT_QPA_PLATFORM is unset and there is no DISPLAY/WAYLAND_DISPLAY)
// and destroys it on destruction; otherwise it uses the existing one and owns nothing, so it is
// safe to construct while an application (or another session) exists. Throws std::runtime_error
// if the existing application is a QCoreApplication/QGuiApplication rather than a QApplication.
class OffscreenSession {
 public:
  OffscreenSession();
  ~OffscreenSession();
  OffscreenSession(const OffscreenSession&) = delete;
  OffscreenSession& operator=(const OffscreenSession&) = delete;

  // True when this session created the application (and will destroy it).
  bool ownsApplication() const noexcept { return owned_ != nullptr; }

 private:
  struct Owned;
  std::unique_ptr<Owned> owned_;
};

}  // namespace rotorstudio::report
