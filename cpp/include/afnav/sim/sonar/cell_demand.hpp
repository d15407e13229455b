#pragma once
// A cell demand: the energyscape cells a consumer reads (e.g. LayeredController::cells_read), so a
// renderer can compute only those. Built once (it sorts and merges), read every tick; it holds, per
// azimuth column, the ascending disjoint intervals [begin, end) of range bins, and the same
// intervals merged into spans for renderers that compute kSpanChunkBins bins at a time (the tail
// loop of the full chain's delay-and-sum): two intervals are joined when the span over both costs no more chunks
// than the two apart. A demand is tied to a grid shape (n_ranges x n_azimuths).
//
//   afnav::sim::CellDemand demand(sim.grid(), controller.cells_read(j));   // once
//   sim.energyscape(scene, pose, seed, out, mode, &demand);               // every tick: only those cells
#include <cstddef>
#include <cstdint>
#include <vector>

#include "afnav/control/polar_grid.hpp"

namespace afnav::sim {

struct RangeInterval {
  std::int32_t begin = 0;  // first range bin
  std::int32_t end = 0;    // one past the last range bin
};

// Demanded cells of one range bin in consecutive columns: the bin-major positions
// [cell, cell + length) are the columns [column, column + length).
struct CellRun {
  std::uint32_t cell = 0;
  std::uint32_t column = 0;
  std::uint32_t length = 0;
};

class CellDemand {
 public:
  static constexpr int kSpanChunkBins = 4;

  CellDemand() = default;  // no grid, no cells
  // cells: flat indices range * n_azimuths + azimuth on grid, in any order, repeats allowed.
  // Throws afnav::InvalidArgument for an invalid grid or naming the first cell outside it.
  CellDemand(const PolarGrid& grid, const std::uint32_t* cells, std::size_t n);
  CellDemand(const PolarGrid& grid, const std::vector<std::uint32_t>& cells)
      : CellDemand(grid, cells.data(), cells.size()) {}

  int n_ranges() const { return n_ranges_; }
  int n_azimuths() const { return n_azimuths_; }
  std::size_t cell_count() const { return cell_count_; }  // distinct cells
  double fraction() const;                                // of the grid's cells
  // True if the grid has this demand's shape.
  bool fits(const PolarGrid& grid) const { return grid.n_ranges == n_ranges_ && grid.n_azimuths == n_azimuths_; }
  // Throws afnav::InvalidArgument("<where>: demand ...") unless the shape is n_ranges x n_azimuths.
  void require_shape(const char* where, int n_ranges, int n_azimuths) const;

  // Column k's intervals: [intervals_begin(k), intervals_end(k)).
  const RangeInterval* intervals_begin(int k) const { return intervals_.data() + interval_at_[static_cast<std::size_t>(k)]; }
  const RangeInterval* intervals_end(int k) const { return intervals_.data() + interval_at_[static_cast<std::size_t>(k) + 1]; }
  // Column k's spans (unions of neighbouring intervals, see above): [spans_begin(k), spans_end(k)).
  const RangeInterval* spans_begin(int k) const { return spans_.data() + span_at_[static_cast<std::size_t>(k)]; }
  const RangeInterval* spans_end(int k) const { return spans_.data() + span_at_[static_cast<std::size_t>(k) + 1]; }
  std::size_t interval_count() const { return intervals_.size(); }
  std::size_t span_count() const { return spans_.size(); }

  // Columns that may hold demanded cells among range bins [i0, i1): mask (mask_words() words,
  // bit k % 64 of word k / 64 for column k) gets every column with a demanded cell in the blocks of
  // kColumnBlockBins range bins that [i0, i1) meets (a superset; no column with a demanded cell
  // in [i0, i1) is left out). For renderers that visit the columns an echo reaches.
  static constexpr int kColumnBlockBins = 8;
  int mask_words() const { return mask_words_; }
  void columns_meeting(int i0, int i1, std::uint64_t* mask) const;

  // The same cells range bin by range bin (bin-major, columns ascending within a bin), for
  // renderers that keep one compact accumulator per demanded cell: range bin i's cells are the
  // positions [bin_cells_begin(i), bin_cells_begin(i + 1)) of that order, bin_cell_column(c) is
  // cell c's azimuth column. bin_cells_begin(n_ranges()) == cell_count().
  std::uint32_t bin_cells_begin(int range_index) const { return bin_cell_at_[static_cast<std::size_t>(range_index)]; }
  const std::uint32_t* bin_cell_columns() const { return bin_cell_column_.data(); }
  // The same order as maximal runs of consecutive columns: range bin i's runs are
  // [bin_runs() + bin_runs_begin(i), bin_runs() + bin_runs_begin(i + 1)), ascending; for renderers
  // that read or write a bin's cells as contiguous rows (noise tiles, the output image).
  std::uint32_t bin_runs_begin(int range_index) const { return bin_run_at_[static_cast<std::size_t>(range_index)]; }
  const CellRun* bin_runs() const { return bin_runs_.data(); }
  std::size_t run_count() const { return bin_runs_.size(); }

  bool contains(int range_index, int azimuth_index) const;
  std::vector<std::uint32_t> cells() const;  // flat indices, sorted

 private:
  int n_ranges_ = 0, n_azimuths_ = 0;
  std::size_t cell_count_ = 0;
  std::vector<RangeInterval> intervals_, spans_;       // column after column
  std::vector<std::uint32_t> interval_at_{0}, span_at_{0};  // per column + 1: first entry
  int mask_words_ = 0;
  std::vector<std::uint64_t> column_masks_;  // [range block][word]: columns with a demanded cell in the block
  std::vector<std::uint32_t> bin_cell_at_{0};     // per range bin + 1: first cell in bin-major order
  std::vector<std::uint32_t> bin_cell_column_;    // per cell in bin-major order: its azimuth column
  std::vector<std::uint32_t> bin_run_at_{0};      // per range bin + 1: first run
  std::vector<CellRun> bin_runs_;                 // runs of consecutive columns, bin after bin
};

}  // namespace afnav::sim
