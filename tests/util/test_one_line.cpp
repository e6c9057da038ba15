// garst::one_line, the one escaping rule for text shown or copied from the input.
#include <gtest/gtest.h>

#include "garst/plot/svg.hpp"
#include "garst/util/error.hpp"

namespace garst {
namespace {

TEST(OneLine, EscapesControlBytesKeepsPrintableText) {
  EXPECT_EQ(one_line("plain text, 1 2 3"), "plain text, 1 2 3");
  EXPECT_EQ(one_line("a\nb\tc\x1b[0m\x7f"), "a\\x0ab\\x09c\\x1b[0m\\x7f");
  EXPECT_EQ(one_line(std::string_view("nul\0", 4)), "nul\\x00");
}

TEST(OneLine, KeepsWellFormedUtf8EscapesTheRest) {
  EXPECT_EQ(one_line("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x94\xa5"),
            "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x94\xa5");
  EXPECT_EQ(one_line("\xff"), "\\xff");                             // never in UTF-8
  EXPECT_EQ(one_line("\xc0\xaf"), "\\xc0\\xaf");                    // overlong '/'
  EXPECT_EQ(one_line("\xe2\x82"), "\\xe2\\x82");                    // cut short
  EXPECT_EQ(one_line("\xed\xa0\x80"), "\\xed\\xa0\\x80");           // a surrogate, U+D800
  EXPECT_EQ(one_line("\xf4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80");  // above U+10FFFF
  EXPECT_EQ(one_line("\x80"
                     "a"),
            "\\x80a");  // a stray continuation byte
}

TEST(OneLine, XmlEscapingAppliesItThenTheEntities) {
  EXPECT_EQ(plot::xml_escape("<a & 'b'>\n\xc3\xa9"), "&lt;a &amp; &apos;b&apos;&gt;\\x0a\xc3\xa9");
}

}  // namespace
}  // namespace garst
