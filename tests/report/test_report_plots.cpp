// rotorstudio_report: charts written offscreen to PNG, input checks and the application session.

#include <gtest/gtest.h>

#include <QApplication>
#include <QColor>
#include <QImage>
#include <QSet>
#include <QString>

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>

#include "rotorstudio/report/report_plots.hpp"

namespace report = rotorstudio::report;

namespace {

std::filesystem::path outputDir() {
  const auto dir = std::filesystem::temp_directory_path() / "rotorstudio_test_report";
  std::filesystem::create_directories(dir);
  return dir;
}

report::BarChart sampleBars() {
  report::BarChart chart;
  chart.title = "4/rev hub-load reduction";
  chart.y_label = "reduction (%)";
  chart.categories = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  chart.series = {"paper", "RotorStudio"};
  chart.values = {{62.0, 55.0, 80.0, 41.0, -12.0, 30.0}, {58.5, 49.0, 77.2, 45.0, -8.5, 27.0}};
  return chart;
}

report::LineChart sampleLines() {
  report::LineChart chart;
  chart.title = "Objective convergence";
  chart.x_label = "generation";
  chart.y_label = "objective";
  report::Curve best{"best", {}, {}};
  report::Curve mean{"population mean", {}, {}, true};
  for (int g = 0; g <= 40; ++g) {
    best.x.push_back(g);
    best.y.push_back(1.0 / (1.0 + 0.2 * g));
    mean.x.push_back(g);
    mean.y.push_back(1.3 / (1.0 + 0.12 * g));
  }
  chart.curves = {best, mean};
  return chart;
}

// Number of distinct colours, stopping early once past `limit`.
int distinctColours(const QImage& image, int limit = 64) {
  QSet<QRgb> colours;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      colours.insert(image.pixel(x, y));
      if (colours.size() > limit)
        return static_cast<int>(colours.size());
    }
  }
  return static_cast<int>(colours.size());
}

int pixelsOf(const QImage& image, QRgb colour) {
  int count = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      count += (image.pixel(x, y) & 0xffffff) == (colour & 0xffffff) ? 1 : 0;
  return count;
}

template <typename Chart>
std::string invalidMessage(const Chart& chart) {
  try {
    report::renderPng(chart, (outputDir() / "invalid.png").string());
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  ADD_FAILURE() << "no std::invalid_argument";
  return {};
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST(ReportPlots, BarChartWritesPngOfRequestedSize) {
  const report::OffscreenSession session;
  const std::string path = (outputDir() / "bar.png").string();
  std::filesystem::remove(path);
  report::renderPng(sampleBars(), path, 800, 500);
  const QImage image(QString::fromStdString(path));
  ASSERT_FALSE(image.isNull());
  EXPECT_EQ(image.width(), 800);
  EXPECT_EQ(image.height(), 500);
  EXPECT_GT(distinctColours(image), 4);
  // Both series' bars are drawn in their own colours (tab10 blue and orange).
  EXPECT_GT(pixelsOf(image, 0x1f77b4), 1000);
  EXPECT_GT(pixelsOf(image, 0xff7f0e), 1000);
}

TEST(ReportPlots, LineChartWritesPngOfRequestedSize) {
  const report::OffscreenSession session;
  const std::string path = (outputDir() / "line.png").string();
  std::filesystem::remove(path);
  report::renderPng(sampleLines(), path);
  const QImage image(QString::fromStdString(path));
  ASSERT_FALSE(image.isNull());
  EXPECT_EQ(image.width(), 900);
  EXPECT_EQ(image.height(), 540);
  EXPECT_GT(distinctColours(image), 4);
}

TEST(ReportPlots, BarChartSizeMismatchThrowsNamingTheProblem) {
  const report::OffscreenSession session;
  report::BarChart rows = sampleBars();
  rows.values.pop_back();
  std::string message = invalidMessage(rows);
  EXPECT_TRUE(contains(message, "4/rev hub-load reduction")) << message;
  EXPECT_TRUE(contains(message, "1 rows but there are 2 series")) << message;

  report::BarChart columns = sampleBars();
  columns.values[1].pop_back();
  message = invalidMessage(columns);
  EXPECT_TRUE(contains(message, "series 'RotorStudio' has 5 values but there are 6 categories"))
      << message;
}

TEST(ReportPlots, BarChartNanThrowsNamingTheSeries) {
  const report::OffscreenSession session;
  report::BarChart chart = sampleBars();
  chart.values[0][2] = std::numeric_limits<double>::quiet_NaN();
  const std::string message = invalidMessage(chart);
  EXPECT_TRUE(contains(message, "4/rev hub-load reduction")) << message;
  EXPECT_TRUE(contains(message, "series 'paper' has a non-finite value")) << message;
  EXPECT_TRUE(contains(message, "index 2")) << message;
}

TEST(ReportPlots, LineChartSizeMismatchThrowsNamingTheCurve) {
  const report::OffscreenSession session;
  report::LineChart chart = sampleLines();
  chart.curves[1].y.pop_back();
  const std::string message = invalidMessage(chart);
  EXPECT_TRUE(contains(message, "Objective convergence")) << message;
  EXPECT_TRUE(contains(message, "curve 'population mean' has 41 x values but 40 y values"))
      << message;
}

TEST(ReportPlots, LineChartNonFiniteThrowsNamingTheCurve) {
  const report::OffscreenSession session;
  report::LineChart chart = sampleLines();
  chart.curves[0].x[3] = std::numeric_limits<double>::infinity();
  const std::string message = invalidMessage(chart);
  EXPECT_TRUE(contains(message, "curve 'best' x has a non-finite value")) << message;
}

TEST(ReportPlots, EmptyChartsAndBadSizesThrow) {
  const report::OffscreenSession session;
  EXPECT_TRUE(contains(invalidMessage(report::LineChart{"empty", "x", "y", {}}), "no curves"));
  report::BarChart bars = sampleBars();
  bars.categories.clear();
  bars.values = {{}, {}};
  EXPECT_TRUE(contains(invalidMessage(bars), "no categories"));
  EXPECT_THROW(report::renderPng(sampleBars(), (outputDir() / "zero.png").string(), 0, 100),
               std::invalid_argument);
}

TEST(ReportPlots, UnwritablePathThrowsRuntimeErrorNamingThePath) {
  const report::OffscreenSession session;
  const std::string path = "/nonexistent/dir/x.png";
  for (int kind = 0; kind < 2; ++kind) {
    try {
      if (kind == 0)
        report::renderPng(sampleBars(), path);
      else
        report::renderPng(sampleLines(), path);
      ADD_FAILURE() << "no std::runtime_error";
    } catch (const std::runtime_error& error) {
      EXPECT_TRUE(contains(error.what(), path)) << error.what();
    }
  }
}

TEST(OffscreenSession, NestedAndRepeatedSessionsShareOneApplication) {
  {
    const report::OffscreenSession outer;
    ASSERT_NE(qApp, nullptr);
    EXPECT_TRUE(outer.ownsApplication());  // no test keeps an application alive between tests
    const report::OffscreenSession inner;
    EXPECT_FALSE(inner.ownsApplication());
    report::renderPng(sampleLines(), (outputDir() / "nested.png").string(), 320, 200);
  }
  EXPECT_EQ(qApp, nullptr);
  const report::OffscreenSession again;
  EXPECT_TRUE(again.ownsApplication());
  report::renderPng(sampleBars(), (outputDir() / "again.png").string(), 320, 200);
  EXPECT_FALSE(QImage(QString::fromStdString((outputDir() / "again.png").string())).isNull());
}

TEST(OffscreenSession, RenderWithoutSessionUsesATemporaryOne) {
  ASSERT_EQ(qApp, nullptr);
  const std::string path = (outputDir() / "temporary.png").string();
  report::renderPng(sampleBars(), path, 400, 300);
  EXPECT_EQ(qApp, nullptr);
  EXPECT_EQ(QImage(QString::fromStdString(path)).size(), QSize(400, 300));
}
