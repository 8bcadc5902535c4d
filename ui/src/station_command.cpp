#include "rotorstudio/ui/station_command.hpp"

#include <QLocale>
#include <QObject>

#include "rotorstudio/ui/rotor_document.hpp"

namespace rotorstudio::ui {

StationCommand::StationCommand(RotorDocument* document, Action action, int row,
                               const model::SectionProperties& station)
    : document_(document), action_(action), row_(row), station_(station) {
  const QString x = QLocale::c().toString(station.x, 'g', 4);
  setText(action == Action::Insert ? QObject::tr("add the station at x = %1").arg(x)
                                   : QObject::tr("remove the station at x = %1").arg(x));
}

void StationCommand::redo() {
  action_ == Action::Insert ? insert() : remove();
}

void StationCommand::undo() {
  action_ == Action::Insert ? remove() : insert();
}

void StationCommand::insert() {
  document_->applyInsert(row_, station_);
}

void StationCommand::remove() {
  document_->applyRemove(row_);
}

}  // namespace rotorstudio::ui
