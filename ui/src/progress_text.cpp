#include "rotorstudio/ui/progress_text.hpp"

#include <QCoreApplication>
#include <QLocale>

#include <algorithm>
#include <cmath>

namespace rotorstudio::ui {

namespace {

QString tr(const char* text) {
  return QCoreApplication::translate("rotorstudio::ui::ProgressText", text);
}

}  // namespace

QString durationText(double seconds) {
  const long long s = std::llround(std::max(seconds, 0.0));
  if (s < 60)
    return tr("%1 s").arg(s);
  if (s < 3600)
    return tr("%1 min %2 s").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'));
  return tr("%1 h %2 min").arg(s / 3600).arg((s % 3600) / 60, 2, 10, QLatin1Char('0'));
}

QString sweepProgressText(int done, int total, double mean_point_s) {
  const QString points = tr("%1 of %2 points").arg(done).arg(total);
  if (done == 0)
    return points + QStringLiteral(", ") + startingText().remaining;
  const int left = std::max(total - done, 0);
  return points + QStringLiteral(", ") +
         (left > 0 ? tr("about %1 left").arg(durationText(left * mean_point_s)) : tr("done"));
}

ProgressText startingText() {
  return {tr("starting"), QString(), tr("time left: estimating\u2026")};
}

ProgressText progressText(const RunSnapshot& s) {
  ProgressText t;
  t.generation = tr("generation %1 of %2").arg(s.generation).arg(s.generations);
  const QLocale c = QLocale::c();
  if (s.wall_s > 0.0)
    t.rate =
        tr("%1 evaluations/s").arg(c.toString(static_cast<double>(s.computed) / s.wall_s, 'f', 1));
  if (s.timing.count == 0) {
    t.remaining = startingText().remaining;
    return t;
  }
  const std::size_t left =
      s.total_evaluations > s.evaluations ? s.total_evaluations - s.evaluations : 0;
  const double seconds =
      static_cast<double>(left) * s.timing.mean() / static_cast<double>(std::max(s.parallel, 1));
  t.remaining = left > 0 ? tr("about %1 left").arg(durationText(seconds)) : tr("finishing");
  return t;
}

}  // namespace rotorstudio::ui
