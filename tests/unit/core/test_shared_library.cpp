// SharedLibrary: a system library opened by its soname with dlopen, and its symbols.
#include "uavdyn/core/shared_library.hpp"

#include <gtest/gtest.h>

namespace uavdyn {
namespace {

TEST(SharedLibrary, BindsAFunctionThatComputesWhatTheLibraryDoes) {
  SharedLibrary libm("libm.so.6");
  double (*cosine)(double) = nullptr;
  libm.bind(cosine, "cos");
  ASSERT_TRUE(libm.usable()) << libm.error();
  ASSERT_NE(cosine, nullptr);
  EXPECT_EQ(cosine(0.0), 1.0);
  EXPECT_DOUBLE_EQ(cosine(3.141592653589793), -1.0);
}

TEST(SharedLibrary, AMissingLibraryIsUnusableAndSaysWhich) {
  SharedLibrary none("libuavdyn-no-such-library.so.7");
  void (*f)() = nullptr;
  none.bind(f, "anything");
  EXPECT_FALSE(none.usable());
  EXPECT_EQ(f, nullptr);
  EXPECT_NE(none.error().find("libuavdyn-no-such-library.so.7"), std::string::npos) << none.error();
}

TEST(SharedLibrary, AMissingSymbolIsUnusableAndNamesTheFirst) {
  SharedLibrary libm("libm.so.6");
  double (*cosine)(double) = nullptr;
  void (*missing)() = nullptr;
  void (*other)() = nullptr;
  libm.bind(cosine, "cos");
  libm.bind(missing, "uavdyn_no_such_symbol");
  libm.bind(other, "uavdyn_another_missing_symbol");
  EXPECT_FALSE(libm.usable());
  EXPECT_NE(cosine, nullptr);
  EXPECT_EQ(missing, nullptr);
  EXPECT_EQ(libm.error(), "libm.so.6: no symbol uavdyn_no_such_symbol");
}

}  // namespace
}  // namespace uavdyn
