// Unit tests of Printable and Quoted (core/error.h): outside text repeated in an InputError
// must leave the message one line, whatever bytes the input held, and read as it was typed
// when it is ordinary text.
#include "core/error.h"

#include <string>

#include <gtest/gtest.h>

namespace dlmsim {
namespace {

TEST(PrintableTest, OrdinaryTextIsUnchanged) {
  EXPECT_EQ(Printable("settings.sway_hz"), "settings.sway_hz");
  EXPECT_EQ(Printable("a b 'c' \"d\" \\e"), "a b 'c' \"d\" \\e");
  EXPECT_EQ(Printable(""), "");
}

TEST(PrintableTest, NonAsciiUtf8IsKept) {
  EXPECT_EQ(Printable("θ_H ±π/3 \xF0\x9F\x99\x82"), "θ_H ±π/3 \xF0\x9F\x99\x82");
}

TEST(PrintableTest, LineBreaksAndOtherControlBytesAreEscaped) {
  EXPECT_EQ(Printable("sway_h\nz"), "sway_h\\x0Az");
  EXPECT_EQ(Printable("sway_h\rz"), "sway_h\\x0Dz");
  EXPECT_EQ(Printable("a\tb\x1B[2Jc\x7F"), "a\\x09b\\x1B[2Jc\\x7F");
  EXPECT_EQ(Printable(std::string("a\0b", 3)), "a\\x00b");
}

TEST(PrintableTest, UnicodeLineBreaksAndC1ControlsAreEscaped) {
  EXPECT_EQ(Printable("a\xC2\x85z"), "a\\xC2\\x85z");           // U+0085 NEXT LINE
  EXPECT_EQ(Printable("a\xE2\x80\xA8z"), "a\\xE2\\x80\\xA8z");  // U+2028 LINE SEPARATOR
  EXPECT_EQ(Printable("a\xE2\x80\xA9z"), "a\\xE2\\x80\\xA9z");  // U+2029 PARAGRAPH SEPARATOR
  EXPECT_EQ(Printable("a\xC2\xA0z"), "a\xC2\xA0z");             // U+00A0 is printable
}

TEST(PrintableTest, BytesThatAreNotUtf8AreEscaped) {
  EXPECT_EQ(Printable("caf\xE9"), "caf\\xE9");              // Latin-1
  EXPECT_EQ(Printable("\xC0\xAF"), "\\xC0\\xAF");           // overlong '/'
  EXPECT_EQ(Printable("\xED\xA0\x80"), "\\xED\\xA0\\x80");  // UTF-16 surrogate
  EXPECT_EQ(Printable("x\xE2\x82"), "x\\xE2\\x82");         // cut sequence at the end
}

TEST(PrintableTest, LongTextIsCutOnACharacterBoundary) {
  EXPECT_EQ(Printable("abcdef", 4), "abcd...");
  EXPECT_EQ(Printable("abcd", 4), "abcd");
  EXPECT_EQ(Printable("abπd", 3), "ab...");        // π is 2 bytes: never cut inside it
  EXPECT_EQ(Printable("a\nbcd", 2), "a\\x0A...");  // the limit counts input bytes
}

TEST(QuotedTest, WrapsPrintableInSingleQuotes) {
  EXPECT_EQ(Quoted("heavy"), "'heavy'");
  EXPECT_EQ(Quoted("a\r\nb"), "'a\\x0D\\x0Ab'");
  EXPECT_EQ(Quoted("abcdef", 3), "'abc...'");
  EXPECT_EQ(Quoted(""), "''");
}

}  // namespace
}  // namespace dlmsim
