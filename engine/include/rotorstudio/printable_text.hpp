#pragma once
// printableText: a message made safe to print on a terminal or in a log, on one line: every byte
// that is a control character (newlines included), DEL, or not part of a valid UTF-8 sequence
// (overlong forms and surrogates included) becomes "\xHH"; printable ASCII and valid UTF-8 pass
// unchanged, so applying it twice changes nothing more. Error messages that may quote input (a
// binary file's bytes echoed by the JSON parser) go through it.
#include <string>
#include <string_view>

namespace rotorstudio {

std::string printableText(std::string_view text);

}  // namespace rotorstudio
