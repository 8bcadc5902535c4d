#pragma once
// GenerationPlot<Point>: a LivePlot of one point per GA generation (Point has an int member
// `generation`): a live run's points appended as generations arrive, where a replayed generation
// replaces the one shown and those after it, or a stored run's history set at once. A subclass
// draws the points in updateCurves, which every change calls (and its constructor calls clear).
#include <algorithm>
#include <vector>

#include "rotorstudio/ui/live_plot.hpp"

namespace rotorstudio::ui {

template <class Point>
class GenerationPlot : public LivePlot {
 public:
  using LivePlot::LivePlot;

  void clear() {
    points_.clear();
    changed();
  }
  void append(const Point& point) {
    while (!points_.empty() && points_.back().generation >= point.generation)
      points_.pop_back();
    points_.push_back(point);
    changed();
  }
  void setHistory(const std::vector<Point>& points) {
    points_ = points;
    changed();
  }
  const std::vector<Point>& points() const { return points_; }

 protected:
  // Redraws the curves from points() and marks the plot dirty.
  virtual void updateCurves() = 0;
  // The bottom axis: generations 0 to the last one shown (at least 1, so that a single point is
  // not on the frame), with a tick per generation up to 10.
  void scaleGenerationAxis() {
    const int last = points_.empty() ? 1 : std::max(points_.back().generation, 1);
    setAxisScale(QwtAxis::XBottom, 0.0, last, last <= 10 ? 1.0 : 0.0);
  }

 private:
  void changed() {
    updateCurves();  // first: it fixes the generation axis, which the empty state keeps
    setHasData(!points_.empty());
  }

  std::vector<Point> points_;
};

}  // namespace rotorstudio::ui
