#include "afnav/sim/sonar/array.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "afnav/control/error.hpp"

namespace afnav::sim {

void ArrayParams::validate() const {
  const char* where = "ArrayParams";
  if (mic_positions_m.rows() < 2)
    fail_argument(where, "mic_positions_m.rows", mic_positions_m.rows(),
                  "must be >= 2 (a beamformer needs at least 2 microphones)");
  for (Eigen::Index m = 0; m < mic_positions_m.rows(); ++m)
    for (int k = 0; k < 3; ++k)
      require_finite(where, "mic_positions_m[" + std::to_string(m) + "][" + std::to_string(k) + "]",
                     mic_positions_m(m, k));
  for (int k = 0; k < 3; ++k)
    require_finite(where, "emitter_position_m[" + std::to_string(k) + "]", emitter_position_m[k]);
  require_non_negative(where, "emitter_directivity_p", emitter_directivity_p);
  if (emitter_directivity_p > 1.0) fail_argument(where, "emitter_directivity_p", emitter_directivity_p, "must be <= 1");
  require_non_negative(where, "mic_directivity_p", mic_directivity_p);
  if (mic_directivity_p > 1.0) fail_argument(where, "mic_directivity_p", mic_directivity_p, "must be <= 1");
}

MicPositions load_microphone_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InvalidArgument("load_microphone_csv: cannot open '" + path + "'");
  std::vector<Eigen::Vector3d> rows;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::stringstream cells(line);
    std::string name, cell;
    std::getline(cells, name, ',');
    Eigen::Vector3d p;
    int k = 0;
    bool numeric = true;
    while (k < 3 && std::getline(cells, cell, ',')) {
      char* end = nullptr;
      p[k] = std::strtod(cell.c_str(), &end);
      if (end == cell.c_str()) numeric = false;
      ++k;
    }
    if (rows.empty() && !numeric) continue;  // header
    if (k != 3 || !numeric)
      throw InvalidArgument("load_microphone_csv: '" + path + "' line " + std::to_string(line_no) +
                            ": expected name,x,y,z in metres, got '" + line + "'");
    rows.push_back(p);
  }
  MicPositions out(static_cast<Eigen::Index>(rows.size()), 3);
  for (std::size_t i = 0; i < rows.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = rows[i].transpose();
  return out;
}

}  // namespace afnav::sim
