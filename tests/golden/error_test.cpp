#include "bdda/error.h"

#include <gtest/gtest.h>

TEST(InputError, NamesFileLineColumnAndCause) {
  bdda::InputError e("part.nc", 12, 5, "expected a number after 'X'");
  EXPECT_STREQ(e.what(), "part.nc:12:5: error: expected a number after 'X'");
  EXPECT_EQ(e.line(), 12);
  EXPECT_EQ(e.column(), 5);
}

TEST(InputError, OmitsUnknownLocation) {
  bdda::InputError e("part.nc", 0, 0, "cannot open");
  EXPECT_STREQ(e.what(), "part.nc: error: cannot open");
}
