#include "sim/render/egl_context.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>

namespace dve {
namespace {

using ::testing::HasSubstr;

TEST(EglContextTest, NamesErrorCodesInHex) {
  EXPECT_EQ(EglErrorName(0x3001), "EGL_NOT_INITIALIZED (0x3001)");
  EXPECT_EQ(EglErrorName(0x300C), "EGL_BAD_PARAMETER (0x300C)");
  EXPECT_EQ(EglErrorName(0x1234), "unknown EGL error (0x1234)");
}

// CTest runs this executable twice: once as usual, and once with the EGL vendor list pointing
// at a file that does not exist (DVE_EXPECT_EGL_FAILURE=1), which is what a machine without
// Mesa's EGL looks like to libglvnd.
TEST(EglContextTest, StartsHeadlessOrExplainsWhyNot) {
  if (std::getenv("DVE_EXPECT_EGL_FAILURE") == nullptr) {
    EglContext context;
    EXPECT_FALSE(context.renderer().empty());
    EXPECT_THAT(context.platform(), ::testing::AnyOf(HasSubstr("surfaceless"),
                                                     HasSubstr("EGL device")));
    context.MakeCurrent();
    return;
  }
  try {
    EglContext context;
    FAIL() << "EGL started without a vendor library";
  } catch (const EglError& e) {
    const std::string message = e.what();
    EXPECT_THAT(message, ::testing::ContainsRegex("\\(0x3[0-9A-F]{3}\\)"));  // the EGL code
    EXPECT_THAT(message, HasSubstr("libegl-mesa0"));                          // what to install
    EXPECT_THAT(message, HasSubstr("__EGL_VENDOR_LIBRARY_FILENAMES"));        // what to set
  }
}

}  // namespace
}  // namespace dve
