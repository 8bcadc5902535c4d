#pragma once
// The columns of the spanwise blade property table: one per member of model::SectionProperties,
// in rotor-file order, each with the rule the rotor file reader applies to it alone (the order
// of the stations is checked on the whole rotor by model::validateRotor).
#include <QString>

#include <array>

#include "rotorstudio/model/section_properties.hpp"

namespace rotorstudio::ui {

struct SectionColumn {
  // Station: 0 <= x <= 1; Positive: > 0; NonNegative: >= 0; Any: any finite number.
  enum class Rule { Station, Positive, NonNegative, Any };

  QString key;      // the rotor-file key of a section
  QString tooltip;  // what it is, in model units
  double model::SectionProperties::*member = nullptr;
  Rule rule = Rule::Any;

  // The widest range an editor may accept for this column (inclusive).
  double lowest() const;
  double highest() const;
};

inline constexpr int kSectionColumnCount = 10;
const std::array<SectionColumn, kSectionColumnCount>& sectionColumns();

}  // namespace rotorstudio::ui
