#pragma once
// Shared pieces of the report charts: input checks, the common plot look and the PNG writer.

#include <QColor>
#include <QString>

#include <cstddef>
#include <string>
#include <vector>

class QwtPlot;

namespace rotorstudio::report::detail {

// Throws std::invalid_argument "<kind> '<title>': <problem>".
[[noreturn]] void invalid(const char* kind, const std::string& title, const std::string& problem);
// Positive pixel size.
void checkImageSize(const char* kind, const std::string& title, int width, int height);
// Every value finite; `what` names the data in the message (e.g. "series 'A'").
void checkFinite(const char* kind, const std::string& title, const std::string& what,
                 const std::vector<double>& values);

QString qs(const std::string& text);
// A distinct colour per series index (matplotlib's tab10, cycling).
QColor seriesColour(std::size_t index);

// White background, bold title, axis titles (none when empty), dotted grid, legend below.
void styleFrame(QwtPlot& plot, const std::string& title, const std::string& x_label,
                const std::string& y_label);

// Renders the plot into a width x height image and saves it as PNG; throws std::runtime_error
// naming the path when it cannot be written. Must run on the application's thread.
void writePng(QwtPlot& plot, const std::string& path, int width, int height);

}  // namespace rotorstudio::report::detail
