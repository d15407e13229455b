// PolarGrid's equality and text: the closed loop refuses a controller whose masks are over another
// grid than the sonar's images (bindings/bind_world.cpp), so equality must see every field.
#include <gtest/gtest.h>

#include "afnav/control/polar_grid.hpp"

namespace afnav {
namespace {

TEST(PolarGrid, ACopyIsEqualAndEveryFieldMakesADifference) {
  const PolarGrid g;
  PolarGrid copy = g;
  EXPECT_TRUE(copy == g);
  EXPECT_FALSE(copy != g);
  const auto differs = [&g](auto change) {
    PolarGrid h = g;
    change(h);
    return h != g && !(h == g);
  };
  EXPECT_TRUE(differs([](PolarGrid& h) { h.r_min_m = 0.25; }));
  EXPECT_TRUE(differs([](PolarGrid& h) { h.r_max_m = 4.0; }));
  EXPECT_TRUE(differs([](PolarGrid& h) { h.n_ranges = 1180; }));
  EXPECT_TRUE(differs([](PolarGrid& h) { h.az_min_rad = -1.0; }));
  EXPECT_TRUE(differs([](PolarGrid& h) { h.az_max_rad = 1.0; }));
  EXPECT_TRUE(differs([](PolarGrid& h) { h.n_azimuths = 91; }));
}

TEST(PolarGrid, TextNamesEveryField) {
  PolarGrid g;
  g.r_min_m = 0.25;
  g.n_ranges = 1247;
  const std::string t = g.text();
  for (const char* part : {"r_min_m=0.25", "r_max_m=5", "n_ranges=1247", "az_min_rad=-1.57", "az_max_rad=1.57",
                           "n_azimuths=181"})
    EXPECT_NE(t.find(part), std::string::npos) << part << " not in " << t;
}

}  // namespace
}  // namespace afnav
