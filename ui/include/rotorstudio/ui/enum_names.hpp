#pragma once
// The engine's enumerator spellings (model::kInflowNames and the like) as combo-box items, in
// enumerator order, so that an item's index is the enumerator's value.
#include <array>
#include <cstddef>
#include <initializer_list>

#include <QString>
#include <QStringList>

namespace rotorstudio::ui {

inline QStringList enumNames(std::initializer_list<const char*> names) {
  QStringList list;
  for (const char* name : names)
    list.append(QString::fromLatin1(name));
  return list;
}

template <std::size_t N>
QStringList enumNames(const std::array<const char*, N>& names) {
  QStringList list;
  for (const char* name : names)
    list.append(QString::fromLatin1(name));
  return list;
}

}  // namespace rotorstudio::ui
