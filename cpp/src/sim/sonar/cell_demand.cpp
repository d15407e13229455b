#include "afnav/sim/sonar/cell_demand.hpp"

#include <algorithm>
#include <string>

#include "afnav/control/error.hpp"
#include "afnav/control/marked_cells.hpp"

namespace afnav::sim {
namespace {
int chunks(int bins) { return (bins + CellDemand::kSpanChunkBins - 1) / CellDemand::kSpanChunkBins; }
}  // namespace

CellDemand::CellDemand(const PolarGrid& grid, const std::uint32_t* cells, std::size_t n)
    : n_ranges_(grid.n_ranges), n_azimuths_(grid.n_azimuths) {
  grid.validate();
  const std::size_t size = grid.size();
  if (n > 0 && cells == nullptr) fail_argument("CellDemand", "cells", "null", "with " + std::to_string(n) + " cells");
  // A mark per cell in column-major order (column k's bins at k * n_ranges + i), read column by
  // column, so each column's bins come out ascending: linear in the grid and the cells (sorting
  // the cells took most of the time).
  std::vector<unsigned char> marked(size + 8, 0);
  const auto n_az = static_cast<std::uint32_t>(n_azimuths_);
  for (std::size_t q = 0; q < n; ++q) {
    if (cells[q] >= size)
      fail_argument("CellDemand", "cells[" + std::to_string(q) + "]", cells[q],
                    "is outside the grid (" + std::to_string(n_ranges_) + " x " + std::to_string(n_azimuths_) +
                        " = " + std::to_string(size) + " cells)");
    marked[static_cast<std::size_t>(cells[q] % n_az) * n_ranges_ + cells[q] / n_az] = 1;
  }
  cell_count_ = 0;
  interval_at_.assign(static_cast<std::size_t>(n_azimuths_) + 1, 0);
  span_at_.assign(interval_at_.size(), 0);
  for (int k = 0; k < n_azimuths_; ++k) {
    interval_at_[static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(intervals_.size());
    span_at_[static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(spans_.size());
    const unsigned char* col = marked.data() + static_cast<std::size_t>(k) * n_ranges_;
    // Bins past the column's end are the next column's marks or the padding: readable.
    for_each_marked(col, static_cast<std::size_t>(n_ranges_), [&](std::size_t bin) {
      const int i = static_cast<int>(bin);
      ++cell_count_;
      if (intervals_.size() > interval_at_[static_cast<std::size_t>(k)] && intervals_.back().end == i)
        ++intervals_.back().end;
      else
        intervals_.push_back({i, i + 1});
    });
    for (std::size_t t = interval_at_[static_cast<std::size_t>(k)]; t < intervals_.size(); ++t) {
      const RangeInterval& iv = intervals_[t];
      if (spans_.size() > span_at_[static_cast<std::size_t>(k)]) {
        RangeInterval& sp = spans_.back();
        if (chunks(iv.end - sp.begin) <= chunks(sp.end - sp.begin) + chunks(iv.end - iv.begin)) {
          sp.end = iv.end;
          continue;
        }
      }
      spans_.push_back(iv);
    }
  }
  interval_at_[static_cast<std::size_t>(n_azimuths_)] = static_cast<std::uint32_t>(intervals_.size());
  span_at_[static_cast<std::size_t>(n_azimuths_)] = static_cast<std::uint32_t>(spans_.size());
  // Per block of kColumnBlockBins range bins, a bit per column with a demanded cell there.
  mask_words_ = (n_azimuths_ + 63) / 64;
  const int n_blocks = (n_ranges_ + kColumnBlockBins - 1) / kColumnBlockBins;
  column_masks_.assign(static_cast<std::size_t>(n_blocks) * mask_words_, 0u);
  for (int k = 0; k < n_azimuths_; ++k)
    for (const RangeInterval* iv = intervals_begin(k); iv != intervals_end(k); ++iv)
      for (int b = iv->begin / kColumnBlockBins; b <= (iv->end - 1) / kColumnBlockBins; ++b)
        column_masks_[static_cast<std::size_t>(b) * mask_words_ + k / 64] |= std::uint64_t{1} << (k % 64);
  // Bin-major order: count the cells per bin, then place them column by column (so ascending).
  bin_cell_at_.assign(static_cast<std::size_t>(n_ranges_) + 1, 0u);
  for (const RangeInterval& iv : intervals_)
    for (int i = iv.begin; i < iv.end; ++i) ++bin_cell_at_[static_cast<std::size_t>(i) + 1];
  for (int i = 0; i < n_ranges_; ++i) bin_cell_at_[static_cast<std::size_t>(i) + 1] += bin_cell_at_[static_cast<std::size_t>(i)];
  bin_cell_column_.assign(cell_count_, 0u);
  std::vector<std::uint32_t> next(bin_cell_at_.begin(), bin_cell_at_.end() - 1);
  for (int k = 0; k < n_azimuths_; ++k)
    for (const RangeInterval* iv = intervals_begin(k); iv != intervals_end(k); ++iv)
      for (int i = iv->begin; i < iv->end; ++i)
        bin_cell_column_[next[static_cast<std::size_t>(i)]++] = static_cast<std::uint32_t>(k);
  // The bin-major cells as runs of consecutive columns.
  bin_run_at_.assign(static_cast<std::size_t>(n_ranges_) + 1, 0u);
  bin_runs_.clear();
  for (int i = 0; i < n_ranges_; ++i) {
    const std::uint32_t c1 = bin_cell_at_[static_cast<std::size_t>(i) + 1];
    for (std::uint32_t c = bin_cell_at_[static_cast<std::size_t>(i)]; c < c1;) {
      CellRun run{c, bin_cell_column_[c], 1};
      while (c + run.length < c1 && bin_cell_column_[c + run.length] == run.column + run.length) ++run.length;
      bin_runs_.push_back(run);
      c += run.length;
    }
    bin_run_at_[static_cast<std::size_t>(i) + 1] = static_cast<std::uint32_t>(bin_runs_.size());
  }
}

void CellDemand::columns_meeting(int i0, int i1, std::uint64_t* mask) const {
  std::fill(mask, mask + mask_words_, 0u);
  i0 = std::max(i0, 0);
  i1 = std::min(i1, n_ranges_);
  if (i0 >= i1) return;
  for (int b = i0 / kColumnBlockBins; b <= (i1 - 1) / kColumnBlockBins; ++b) {
    const std::uint64_t* m = column_masks_.data() + static_cast<std::size_t>(b) * mask_words_;
    for (int w = 0; w < mask_words_; ++w) mask[w] |= m[w];
  }
}

double CellDemand::fraction() const {
  const double size = static_cast<double>(n_ranges_) * n_azimuths_;
  return size > 0.0 ? static_cast<double>(cell_count_) / size : 0.0;
}

void CellDemand::require_shape(const char* where, int n_ranges, int n_azimuths) const {
  if (n_ranges != n_ranges_ || n_azimuths != n_azimuths_)
    fail_argument(where, "demand grid", std::to_string(n_ranges_) + " x " + std::to_string(n_azimuths_),
                  "must match the renderer's grid " + std::to_string(n_ranges) + " x " + std::to_string(n_azimuths) +
                      " (n_ranges x n_azimuths)");
}

bool CellDemand::contains(int range_index, int azimuth_index) const {
  if (azimuth_index < 0 || azimuth_index >= n_azimuths_) return false;
  const RangeInterval* b = intervals_begin(azimuth_index);
  const RangeInterval* e = intervals_end(azimuth_index);
  const RangeInterval* it = std::upper_bound(b, e, range_index, [](int i, const RangeInterval& iv) { return i < iv.end; });
  return it != e && it->begin <= range_index;
}

std::vector<std::uint32_t> CellDemand::cells() const {
  std::vector<std::uint32_t> out;
  out.reserve(cell_count_);
  for (int k = 0; k < n_azimuths_; ++k)
    for (const RangeInterval* iv = intervals_begin(k); iv != intervals_end(k); ++iv)
      for (int i = iv->begin; i < iv->end; ++i)
        out.push_back(static_cast<std::uint32_t>(i) * static_cast<std::uint32_t>(n_azimuths_) + static_cast<std::uint32_t>(k));
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace afnav::sim
