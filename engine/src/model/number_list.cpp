#include "rotorstudio/model/number_list.hpp"

#include <cmath>
#include <sstream>

#include "rotorstudio/input_error.hpp"

namespace rotorstudio::model {

std::vector<double> parseNumberList(const std::string& text, const std::string& source,
                                    const std::vector<std::string>& names) {
  std::string expected = "expected " + std::to_string(names.size()) + " numbers ";
  for (std::size_t i = 0; i < names.size(); ++i)
    expected += (i > 0 ? "," : "") + names[i];
  std::vector<double> values;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (values.size() == names.size())
      throw InputError(source, "", expected);
    const std::string& name = names[values.size()];
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size())
      throw InputError(source, name, "\"" + item + "\" is not a number");
    if (!std::isfinite(value))
      throw InputError(source, name, "must be a finite number");
    values.push_back(value);
  }
  if (values.size() != names.size())
    throw InputError(source, "", expected);
  return values;
}

}  // namespace rotorstudio::model
