#include <gtest/gtest.h>
#include <sstream>
#include "quadsplit/io.hpp"
TEST(PolyReader, Smoke) {
  std::istringstream in("4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n");
  auto d = quadsplit::read_poly(in, "sq.poly");
  EXPECT_EQ(d.loops.size(), 1u);
}
