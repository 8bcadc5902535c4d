#include "rotorstudio/ui/rotor_document.hpp"

#include <QSaveFile>
#include <QScopedValueRollback>
#include <QUndoStack>

#include <cmath>
#include <exception>
#include <memory>
#include <string>

#include "rotorstudio/input_error.hpp"
#include "rotorstudio/model/rotor_file.hpp"
#include "rotorstudio/ui/set_rotor_value_command.hpp"
#include "rotorstudio/ui/station_command.hpp"

namespace rotorstudio::ui {

namespace {

std::size_t toIndex(int i) {
  return static_cast<std::size_t>(i);
}

}  // namespace

RotorDocument::RotorDocument(const model::RotorSpec& rotor, QObject* parent)
    : QObject(parent), rotor_(rotor), undo_(new QUndoStack(this)) {}

void RotorDocument::load(const model::RotorSpec& rotor) {
  {
    const QScopedValueRollback<bool> guard(loading_, true);
    emit aboutToLoad();
    rotor_ = rotor;
    emit loaded();
    undo_->clear();
  }
  emit changed();
}

QString RotorDocument::importFile(const QString& path) {
  try {
    load(model::readRotorFile(path.toStdString()));
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

QString RotorDocument::exportFile(const QString& path) {
  QSaveFile file(path);
  const std::string text = model::writeRotor(rotor_);
  if (!file.open(QIODevice::WriteOnly) ||
      file.write(text.data(), static_cast<qint64>(text.size())) !=
          static_cast<qint64>(text.size()) ||
      !file.commit())
    return tr("%1: could not write the rotor file (%2)").arg(path, file.errorString());
  undo_->setClean();
  return {};
}

QString RotorDocument::problemOf(const model::RotorSpec& candidate) {
  try {
    model::validateRotor(candidate, "rotor");
  } catch (const InputError& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

QString RotorDocument::setValue(const RotorValueKey& key, double value) {
  if (!std::isfinite(value))
    return tr("rotor: %1: not a finite number").arg(key.name());
  model::RotorSpec candidate = rotor_;
  key.write(candidate, value);
  const double old_value = key.read(rotor_);
  const double new_value = key.read(candidate);  // as stored: integers and choices rounded
  if (new_value == old_value)
    return {};
  if (const QString problem = problemOf(candidate); !problem.isEmpty())
    return problem;
  record(new SetRotorValueCommand(this, key, old_value, new_value));
  return {};
}

QString RotorDocument::insertStation(int row) {
  if (row < 1 || row >= stationCount())
    return tr("rotor: sections: a new station goes between two stations");
  const auto& s = rotor_.sections;
  const model::SectionProperties station =
      model::SectionProperties::lerp(s[toIndex(row - 1)], s[toIndex(row)], 0.5);
  model::RotorSpec candidate = rotor_;
  candidate.sections.insert(candidate.sections.begin() + row, station);
  if (const QString problem = problemOf(candidate); !problem.isEmpty())
    return problem;
  record(new StationCommand(this, StationCommand::Action::Insert, row, station));
  return {};
}

QString RotorDocument::removeStation(int row) {
  if (row < 1 || row >= stationCount() - 1)
    return tr("rotor: sections: the first and the last station (x = 0 and x = 1) stay");
  record(
      new StationCommand(this, StationCommand::Action::Remove, row, rotor_.sections[toIndex(row)]));
  return {};
}

void RotorDocument::applyValue(const RotorValueKey& key, double value) {
  key.write(rotor_, value);
  if (key.kind == RotorValueKey::Kind::Section)
    emit sectionValueChanged(key.row, key.index);
  else
    emit parameterChanged(key.index);
  emit changed();
}

void RotorDocument::applyInsert(int row, const model::SectionProperties& station) {
  emit stationAboutToBeInserted(row);
  rotor_.sections.insert(rotor_.sections.begin() + row, station);
  emit stationInserted(row);
  emit changed();
}

void RotorDocument::applyRemove(int row) {
  emit stationAboutToBeRemoved(row);
  rotor_.sections.erase(rotor_.sections.begin() + row);
  emit stationRemoved(row);
  emit changed();
}

void RotorDocument::record(QUndoCommand* command) {
  if (loading_) {
    const std::unique_ptr<QUndoCommand> discarded(command);
    discarded->redo();
    return;
  }
  undo_->push(command);
}

}  // namespace rotorstudio::ui
