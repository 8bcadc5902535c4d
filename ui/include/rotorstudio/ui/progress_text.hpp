#pragma once
// The status bar's texts for a run's progress: the generation, the evaluation rate and the
// estimated time left: the candidates still to send times the mean measured time of this run's
// candidates (CandidateTiming), over the candidates evaluated at once. Until a candidate has been
// timed it says "estimating". Candidates the cache answers cost nothing, so the estimate is high
// for an optimizer that revisits designs, and a run that stalls ends earlier.
#include <QString>

#include "rotorstudio/ui/run_snapshot.hpp"

namespace rotorstudio::ui {

struct ProgressText {
  QString generation;  // "generation 3 of 8"
  QString rate;        // "4.2 evaluations/s"
  QString remaining;   // "about 1 min 20 s left"
};

ProgressText progressText(const RunSnapshot& snapshot);
// Before the first generation: "starting", no rate, the time left being estimated.
ProgressText startingText();
// A sweep's progress: "3 of 12 points, about 8 s left", the points left times the mean measured
// time of the points done (`mean_point_s`); "time left: estimating…" before the first point.
QString sweepProgressText(int done, int total, double mean_point_s);
// A duration for people: "45 s", "3 min 05 s", "2 h 10 min".
QString durationText(double seconds);

}  // namespace rotorstudio::ui
