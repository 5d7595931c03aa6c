// core/printable: whatever bytes a message quotes, it stays one printable line of bounded
// length (issue 16, class 8).
#include "core/printable.h"

#include <gtest/gtest.h>

#include <string>

namespace sdhcal {
namespace {

TEST(PrintableTest, ControlBytesAreEscaped) {
  EXPECT_EQ(Printable(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(Printable("x\ry\nz\tw"), "x\\ry\\nz\\tw");
  EXPECT_EQ(Printable("\x1b[31mred"), "\\x1b[31mred");
  EXPECT_EQ(Printable("\x7f"), "\\x7f");
}

TEST(PrintableTest, Utf8IsKeptAndOtherHighBytesEscaped) {
  EXPECT_EQ(Printable("θ = 1 … 2"), "θ = 1 … 2");
  EXPECT_EQ(Printable("\xff\xfe"), "\\xff\\xfe");
  EXPECT_EQ(Printable("\xc3"), "\\xc3");          // a lead byte without its continuation
  EXPECT_EQ(Printable("\xc0\xaf"), "\\xc0\\xaf");  // an overlong '/'
  EXPECT_EQ(Printable("\xed\xa0\x80"), "\\xed\\xa0\\x80");  // a surrogate
}

TEST(PrintableTest, CutsAtTheLimitButNeverInsideACharacter) {
  EXPECT_EQ(Printable(std::string(100, 'x'), 10), std::string(10, 'x') + "…");
  EXPECT_EQ(Printable("abcdefghi", 9), "abcdefghi");
  // "é" is 2 bytes at offsets 3-4: a cut after 4 bytes stops before it.
  EXPECT_EQ(Printable("abcédef", 4), "abc…");
}

TEST(MessageLineTest, LongMessagesSayHowMuchWasCut) {
  const std::string m = "f.csv:2: " + std::string(60000, 'x');
  const std::string line = MessageLine(m);
  EXPECT_EQ(line.rfind("f.csv:2: xxx", 0), 0u);
  EXPECT_NE(line.find("… (" + std::to_string(m.size() - kMaxMessageBytes) + " more bytes)"),
            std::string::npos);
  EXPECT_LT(line.size(), kMaxMessageBytes + 40);
  EXPECT_EQ(MessageLine("short\r\n"), "short\\r\\n");
}

}  // namespace
}  // namespace sdhcal
