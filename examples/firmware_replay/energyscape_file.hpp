#pragma once
// The AFES file: a recorded sequence of energyscapes with the layout and the input velocities.
// All numbers little-endian.
//
//   header   char[4] "AFES"; uint32 version = 1; uint32 n_sensors (1..8);
//            uint32 n_ranges; uint32 n_azimuths;
//            float64 r_min_m, r_max_m, az_min_rad, az_max_rad;       (the PolarGrid)
//            n_sensors x { float64 alpha_rad, beta_rad, l_m };        (the SensorMounts)
//            uint32 n_ticks
//   per tick float64 t_s, v_in_m_s, omega_in_rad_s;
//            uint32 present (bit j set: sensor j's energyscape follows, else it is missing);
//            for each present sensor, in order: n_ranges x n_azimuths float32, row-major
//            [range, azimuth], ranges and azimuths ascending.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <afnav/control/polar_grid.hpp>
#include <afnav/control/sensor_mount.hpp>

namespace replay {

struct Header {
  afnav::PolarGrid grid;
  std::vector<afnav::SensorMount> layout;
  std::uint32_t n_ticks = 0;
};

struct TickHeader {
  double t_s = 0.0, v_in_m_s = 0.0, omega_in_rad_s = 0.0;
  std::uint32_t present = 0;
};

class Reader {
 public:
  // Opens and reads the header; ok() tells whether that worked, error() why not.
  explicit Reader(const std::string& path);
  ~Reader();
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  const Header& header() const { return header_; }
  // Reads the next tick into the caller's buffers (one of grid.size() floats per sensor); a missing
  // sensor's buffer is left alone and its pointer set to nullptr. No allocation.
  bool next(TickHeader& tick, std::vector<std::vector<float>>& buffers, const float** pointers);

 private:
  std::FILE* f_ = nullptr;
  Header header_;
  std::string error_;
};

class Writer {
 public:
  Writer(const std::string& path, const Header& header);
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;
  bool ok() const { return f_ != nullptr; }
  // energyscapes[j] == nullptr: sensor j missing this tick.
  void write_tick(const TickHeader& tick, const float* const* energyscapes);

 private:
  std::FILE* f_ = nullptr;
  std::size_t cells_ = 0;
  std::size_t sensors_ = 0;
};

}  // namespace replay
