// Error messages are printable: bytes that are not printable or not UTF-8
// (a binary file's bytes echoed by the JSON parser) are escaped as \xHH, so stderr stays valid
// UTF-8 on one line; printable ASCII and valid UTF-8 pass unchanged.
#include <gtest/gtest.h>

#include <string>

#include "rotorstudio/input_error.hpp"
#include "rotorstudio/printable_text.hpp"

using rotorstudio::printableText;

TEST(PrintableText, EscapesControlAndInvalidBytesOnly) {
  EXPECT_EQ(printableText("rotor.json: blades: missing key"), "rotor.json: blades: missing key");
  EXPECT_EQ(printableText("\xc3\xa9t\xc3\xa9 \xe2\x80\x94 ok"),
            "\xc3\xa9t\xc3\xa9 \xe2\x80\x94 ok");
  EXPECT_EQ(printableText(std::string("last read: '\xff\xfe\x80'")),
            "last read: '\\xFF\\xFE\\x80'");
  EXPECT_EQ(printableText(std::string("a\nb\tc\x01", 6)), "a\\x0Ab\\x09c\\x01");
  EXPECT_EQ(printableText(std::string("nul\0end", 7)), "nul\\x00end");
  EXPECT_EQ(printableText("\xc3"), "\\xC3");                    // a sequence cut short
  EXPECT_EQ(printableText("\xe2\x80"), "\\xE2\\x80");           // cut short too
  EXPECT_EQ(printableText("\xc0\xaf"), "\\xC0\\xAF");           // overlong
  EXPECT_EQ(printableText("\xed\xa0\x80"), "\\xED\\xA0\\x80");  // a surrogate
  EXPECT_EQ(printableText("\x7f"), "\\x7F");
}

TEST(PrintableText, InputErrorsArePrintable) {
  const rotorstudio::InputError e("bin\x01.json", "(file)", std::string("last read: '\xff'"));
  EXPECT_EQ(std::string(e.what()), "bin\\x01.json: (file): last read: '\\xFF'");
}
