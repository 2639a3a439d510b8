#include "sim/eval/html_report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace dve::eval {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

TEST(HtmlReportTest, ShowsMetricsCriteriaAndFigures) {
  HtmlReport report{"Run <1>", {"seed 3"},
                    {{"ATE RMSE [m]", "0.042", "<= 0.10", true},
                     {"drift [%]", "2.1", "<= 1.5", false},
                     {"frames", "600", "", true}},
                    {{"top_view.png", "Top view"}, {"onboard.mp4", "Onboard view"}}};
  const std::string html = RenderHtmlReport(report);
  EXPECT_THAT(html, HasSubstr("<title>Run &lt;1&gt;</title>"));
  EXPECT_THAT(html, HasSubstr("<td>&lt;= 0.10</td><td class=\"pass\">pass</td>"));
  EXPECT_THAT(html, HasSubstr("<td class=\"fail\">FAIL</td>"));
  EXPECT_THAT(html, HasSubstr("Pass criteria failed."));
  EXPECT_THAT(html, HasSubstr("<img src=\"top_view.png\""));
  EXPECT_THAT(html, HasSubstr("<video controls src=\"onboard.mp4\">"));
}

TEST(HtmlReportTest, WithoutCriteriaThereIsNoVerdict) {
  const std::string html = RenderHtmlReport({"Score", {}, {{"pairs", "10", "", true}}, {}});
  EXPECT_THAT(html, Not(HasSubstr("criterion")));
  EXPECT_THAT(html, Not(HasSubstr("Pass criteria")));
}

}  // namespace
}  // namespace dve::eval
