#include "energyscape_file.hpp"

#include <cstring>

namespace replay {
namespace {
// This reader assumes a little-endian host (x86-64, AArch64 and most firmware targets).
template <typename T>
bool get(std::FILE* f, T& v) {
  return std::fread(&v, sizeof v, 1, f) == 1;
}
template <typename T>
void put(std::FILE* f, const T& v) {
  std::fwrite(&v, sizeof v, 1, f);
}
}  // namespace

Reader::Reader(const std::string& path) {
  f_ = std::fopen(path.c_str(), "rb");
  if (f_ == nullptr) {
    error_ = "cannot open " + path;
    return;
  }
  char magic[4];
  std::uint32_t version = 0, n_sensors = 0, n_ranges = 0, n_azimuths = 0;
  if (std::fread(magic, 1, 4, f_) != 4 || std::memcmp(magic, "AFES", 4) != 0) {
    error_ = path + ": not an AFES file";
    return;
  }
  if (!get(f_, version) || version != 1) {
    error_ = path + ": unsupported AFES version " + std::to_string(version);
    return;
  }
  afnav::PolarGrid& g = header_.grid;
  if (!get(f_, n_sensors) || !get(f_, n_ranges) || !get(f_, n_azimuths) || !get(f_, g.r_min_m) ||
      !get(f_, g.r_max_m) || !get(f_, g.az_min_rad) || !get(f_, g.az_max_rad) || n_sensors < 1 ||
      n_sensors > 8 || n_ranges > 100000 || n_azimuths > 10000) {
    error_ = path + ": bad header";
    return;
  }
  g.n_ranges = static_cast<int>(n_ranges);
  g.n_azimuths = static_cast<int>(n_azimuths);
  for (std::uint32_t j = 0; j < n_sensors; ++j) {
    afnav::SensorMount m;
    if (!get(f_, m.alpha_rad) || !get(f_, m.beta_rad) || !get(f_, m.l_m)) {
      error_ = path + ": truncated sensor table";
      return;
    }
    header_.layout.push_back(m);
  }
  if (!get(f_, header_.n_ticks)) error_ = path + ": truncated header";
}

Reader::~Reader() {
  if (f_ != nullptr) std::fclose(f_);
}

bool Reader::next(TickHeader& tick, std::vector<std::vector<float>>& buffers, const float** pointers) {
  if (!ok()) return false;
  if (!get(f_, tick.t_s) || !get(f_, tick.v_in_m_s) || !get(f_, tick.omega_in_rad_s) || !get(f_, tick.present))
    return false;
  const std::size_t cells = header_.grid.size();
  for (std::size_t j = 0; j < header_.layout.size(); ++j) {
    if ((tick.present >> j & 1u) == 0) {
      pointers[j] = nullptr;
      continue;
    }
    if (std::fread(buffers[j].data(), sizeof(float), cells, f_) != cells) {
      error_ = "truncated energyscape";
      return false;
    }
    pointers[j] = buffers[j].data();
  }
  return true;
}

Writer::Writer(const std::string& path, const Header& h)
    : f_(std::fopen(path.c_str(), "wb")), cells_(h.grid.size()), sensors_(h.layout.size()) {
  if (f_ == nullptr) return;
  std::fwrite("AFES", 1, 4, f_);
  put(f_, std::uint32_t{1});
  put(f_, static_cast<std::uint32_t>(h.layout.size()));
  put(f_, static_cast<std::uint32_t>(h.grid.n_ranges));
  put(f_, static_cast<std::uint32_t>(h.grid.n_azimuths));
  put(f_, h.grid.r_min_m);
  put(f_, h.grid.r_max_m);
  put(f_, h.grid.az_min_rad);
  put(f_, h.grid.az_max_rad);
  for (const afnav::SensorMount& m : h.layout) {
    put(f_, m.alpha_rad);
    put(f_, m.beta_rad);
    put(f_, m.l_m);
  }
  put(f_, h.n_ticks);
}

Writer::~Writer() {
  if (f_ != nullptr) std::fclose(f_);
}

void Writer::write_tick(const TickHeader& tick, const float* const* energyscapes) {
  std::uint32_t present = 0;
  for (std::size_t j = 0; j < sensors_; ++j)
    if (energyscapes[j] != nullptr) present |= 1u << j;
  put(f_, tick.t_s);
  put(f_, tick.v_in_m_s);
  put(f_, tick.omega_in_rad_s);
  put(f_, present);
  for (std::size_t j = 0; j < sensors_; ++j)
    if (energyscapes[j] != nullptr) std::fwrite(energyscapes[j], sizeof(float), cells_, f_);
}

}  // namespace replay
