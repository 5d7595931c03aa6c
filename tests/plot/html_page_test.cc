#include "plot/html_page.h"

#include <gtest/gtest.h>

#include <string>

namespace sdhcal::plot {
namespace {

TEST(HtmlPageTest, OneSkeletonWithTitleHeadingAndExtraStyle) {
  HtmlPage page("a <b>");
  page.max_width_px = 900;
  page.extra_css = ".x{margin:0}";
  const std::string start = HtmlPageStart(page);
  EXPECT_EQ(start.rfind("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>", 0),
            0u);
  EXPECT_NE(start.find("<title>a &lt;b&gt;</title>"), std::string::npos);
  EXPECT_NE(start.find("max-width:900px"), std::string::npos);
  EXPECT_NE(start.find(".x{margin:0}\n</style>"), std::string::npos);
  EXPECT_TRUE(start.ends_with("</head>\n<body>\n<h1>a &lt;b&gt;</h1>\n"));
  EXPECT_EQ(HtmlPageEnd(), "</body>\n</html>\n");
  HtmlPage other_page("t");
  other_page.heading = "H";
  other_page.meta_self_closing = false;
  const std::string other = HtmlPageStart(other_page);
  EXPECT_NE(other.find("<meta charset=\"utf-8\">\n"), std::string::npos);
  EXPECT_NE(other.find("<h1>H</h1>\n"), std::string::npos);
}

}  // namespace
}  // namespace sdhcal::plot
