// for_each_marked (marked_cells.hpp): every marked index once, ascending, none past n, across the
// 8-byte skips (marks at 0, 7, 8, 15, a run of 20 unmarked, the last index, and marks in the
// padding after n that must not be reported). Truth: the indices set by hand.
#include <gtest/gtest.h>

#include <vector>

#include "afnav/control/marked_cells.hpp"

namespace afnav {

TEST(MarkedCells, VisitsEveryMarkOnceAscendingAndNothingPastTheEnd) {
  const std::size_t n = 61;
  std::vector<unsigned char> marks(n + 8, 0);
  const std::vector<std::size_t> set = {0, 7, 8, 15, 36, 37, 59, 60};
  for (std::size_t i : set) marks[i] = 1;
  marks[n] = marks[n + 7] = 1;  // padding: not part of [0, n)
  std::vector<std::size_t> seen;
  for_each_marked(marks.data(), n, [&](std::size_t i) { seen.push_back(i); });
  EXPECT_EQ(seen, set);

  std::vector<unsigned char> none(n + 8, 0);
  int calls = 0;
  for_each_marked(none.data(), n, [&](std::size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

}  // namespace afnav
