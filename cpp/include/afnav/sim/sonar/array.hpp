#pragma once
// The eRTIS microphone array and its emitter, in the sensor frame (x = boresight, y = left, z = up).
#include <string>

#include <Eigen/Core>

namespace afnav::sim {

// One microphone per row: (x, y, z) [m] in the sensor frame. Row-major so numpy (n, 3) maps onto it.
using MicPositions = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

struct ArrayParams {
  // Microphone positions [m]. No default layout in C++: load the shipped eRTIS v3D1 file
  // (python/afnav/data/ertis_v3d1_microphones_m.csv) with load_microphone_csv(); Python does it for you.
  MicPositions mic_positions_m;
  Eigen::Vector3d emitter_position_m = Eigen::Vector3d::Zero();  // emitter [m], default the array origin
  // Directivity (1 - P) + P cos(angle off the +x axis): P = 0 omnidirectional, 0.5 cardioid, 1 cosine.
  double emitter_directivity_p = 0.5;
  double mic_directivity_p = 0.0;

  // Throws InvalidArgument naming the field and value: fewer than 2 microphones, non-finite
  // positions, P outside [0, 1].
  void validate() const;
};

// Reads "name,x,y,z" rows [m]; lines starting with '#' and a header line without numbers are skipped.
// Throws InvalidArgument when the file cannot be read or a row does not parse.
MicPositions load_microphone_csv(const std::string& path);

}  // namespace afnav::sim
