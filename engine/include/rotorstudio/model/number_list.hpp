#pragma once
// Comma-separated numbers from a command line or a text field ("0.0108,0.0268,0.00615,1").
#include <string>
#include <vector>

namespace rotorstudio::model {

// One finite number per name, in order. Throws InputError(source, name, problem) for an item
// that is not a number or not finite, and InputError(source, "", "expected N numbers a,b,...")
// for the wrong count.
std::vector<double> parseNumberList(const std::string& text, const std::string& source,
                                    const std::vector<std::string>& names);

}  // namespace rotorstudio::model
