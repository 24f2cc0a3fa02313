#include "shellfrag/report/html.hpp"

#include <gtest/gtest.h>

namespace shellfrag::report {
namespace {

TEST(HtmlEscape, EscapesMarkupAndKeepsUtf8) {
  EXPECT_EQ(html_escape("<a href=\"x\">'&'</a>"), "&lt;a href=&quot;x&quot;&gt;&#39;&amp;&#39;&lt;/a&gt;");
  EXPECT_EQ(html_escape("τ = 1.35 ± 0.02"), "τ = 1.35 ± 0.02");
  EXPECT_EQ(html_escape(""), "");
}

}  // namespace
}  // namespace shellfrag::report
