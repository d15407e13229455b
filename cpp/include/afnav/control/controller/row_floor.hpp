#pragma once
// The clutter floor of every range row of one sensor's energyscape, which CA, OA and RCF subtract
// from each cell (region_sums.hpp):
//   floor[i] = max(clutter_floor, clutter_floor_row_fraction x max_k E[i, k]),
// the row maximum taken over the whole row (all azimuths) of the sanitised image. A strong echo's
// azimuth sidelobes lie in its own range row at about -20 dB of its peak (the 32-microphone
// array's point-spread function; docs/controller.md "Clutter floor"), so a floor relative to the
// row's peak removes them wherever that echo is, while a weak echo in a row with no strong one
// (a convex corner, a wall at grazing incidence) stays above it. A fraction of 0 gives the
// absolute floor alone (the previous behaviour).
#include <cstddef>

namespace afnav {

// Writes floor[i] for rows 0..n_rows-1 of energyscape (row-major, n_azimuths per row). Cells are
// sanitised as the regions read them: NaN and negatives count as 0, values above cap (and +inf)
// as cap.
void row_clutter_floors(const float* energyscape, int n_rows, int n_azimuths, float cap, float clutter_floor,
                        float row_fraction, float* floor_out);

}  // namespace afnav
