// trim_spaces: white space off both ends, nothing else touched.
#include "dcshape/util/text.h"

#include <gtest/gtest.h>

namespace dcshape {
namespace {

TEST(Text, TrimSpaces) {
  EXPECT_EQ(trim_spaces("  a b \t\n"), "a b");
  EXPECT_EQ(trim_spaces(""), "");
  EXPECT_EQ(trim_spaces(" \t "), "");
  EXPECT_EQ(trim_spaces("x"), "x");
}

}  // namespace
}  // namespace dcshape
