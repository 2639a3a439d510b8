#include "estimator/core/config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

namespace dve {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(ConfigTest, FormatValueGivesTheShortestRoundTripForm) {
  EXPECT_EQ(FormatValue(0.1), "0.1");
  EXPECT_EQ(FormatValue(-6.11e-5), "-6.11e-05");
  EXPECT_EQ(FormatValue(1.0 / 3.0), "0.3333333333333333");
}

TEST(ConfigTest, EachCheckNamesTheKeyAndTheValue) {
  EXPECT_THAT([] { RequireAtLeast("a.b", -1.5, 0.0); },
              ThrowsMessage<ConfigError>(HasSubstr("a.b: must be >= 0, got -1.5")));
  EXPECT_THAT([] { RequirePositive("rate", 0.0); },
              ThrowsMessage<ConfigError>(HasSubstr("rate: must be > 0, got 0")));
  EXPECT_THAT([] { RequireInRange("gamma", 1.5, 0.0, 1.0); },
              ThrowsMessage<ConfigError>(HasSubstr("gamma: must be in [0, 1], got 1.5")));
  EXPECT_THAT([] { RequireFinite("x", std::numeric_limits<double>::quiet_NaN()); },
              ThrowsMessage<ConfigError>(HasSubstr("x: must be finite, got nan")));
  EXPECT_THAT([] { RequireOneOf("mode", "fast", {"a", "b"}); },
              ThrowsMessage<ConfigError>(HasSubstr("mode: must be one of {a, b}, got 'fast'")));
}

TEST(ConfigTest, ChecksAcceptValuesInRange) {
  EXPECT_NO_THROW(RequireAtLeast("a", 0.0, 0.0));
  EXPECT_NO_THROW(RequireInRange("a", 1.0, 0.0, 1.0));
  EXPECT_NO_THROW(RequireOneOf("a", "b", {"a", "b"}));
}

struct Inner {
  double value = 1.0;
  void Validate() const { RequirePositive("value", value); }
};

TEST(ConfigTest, ValidateNestedPrefixesTheKeyPath) {
  try {
    ValidateNested("outer", Inner{-2.0});
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "outer.value");
    EXPECT_EQ(e.problem(), "must be > 0, got -2");
  }
}

}  // namespace
}  // namespace dve
