// SharedLibrary: a library opened by soname gives its functions; a missing library or function is
// an error that names it and what to install. Source: sim/render/shared_library.h.
#include "sim/render/shared_library.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

namespace dsloc {
namespace {

using ::testing::HasSubstr;

TEST(SharedLibrary, FunctionsOfAnOpenedLibraryAreCallable) {
  const SharedLibrary libm("libm.so.6", "libc6");
  const auto cosine = libm.Function<double (*)(double)>("cos");
  EXPECT_EQ(cosine(0.0), 1.0);
}

TEST(SharedLibrary, MissingLibrariesAndFunctionsNameWhatIsMissing) {
  try {
    SharedLibrary("libdsloc_no_such_library.so.1", "the-package (Debian 12)");
    FAIL() << "a missing library opened";
  } catch (const LibraryLoadError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot load libdsloc_no_such_library.so.1"));
    EXPECT_THAT(e.what(), HasSubstr("install the-package (Debian 12)"));
  }
  const SharedLibrary libm("libm.so.6", "libc6");
  try {
    libm.Symbol("dsloc_no_such_function");
    FAIL() << "a missing function was found";
  } catch (const LibraryLoadError& e) {
    EXPECT_THAT(e.what(), HasSubstr("libm.so.6 has no function dsloc_no_such_function"));
  }
}

}  // namespace
}  // namespace dsloc
