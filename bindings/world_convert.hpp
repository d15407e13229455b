#pragma once
// Conversions shared by the world, guidance and loop bindings: numpy arrays of points, per-tick
// arrays, collision events.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "afnav/control/error.hpp"
#include "afnav/sim/world/collision_event.hpp"

namespace afnav::bindings {
namespace py = pybind11;
using WorldDoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using afnav::sim::CollisionEvent;
using afnav::sim::to_string;

inline Eigen::Vector2d xy(const std::pair<double, double>& p) { return {p.first, p.second}; }

inline std::vector<Eigen::Vector2d> points(const WorldDoubleArray& a, const char* what) {
  if (a.ndim() != 2 || a.shape(1) != 2)
    throw InvalidArgument(std::string(what) + ": expected an array of shape (n, 2)");
  std::vector<Eigen::Vector2d> out;
  for (py::ssize_t i = 0; i < a.shape(0); ++i) out.emplace_back(a.at(i, 0), a.at(i, 1));
  return out;
}

template <typename T>
inline WorldDoubleArray to_array(const std::vector<T>& v) {
  WorldDoubleArray a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

inline py::array_t<std::int32_t> to_int_array(const std::vector<int>& v) {
  py::array_t<std::int32_t> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

inline py::dict event_dict(const CollisionEvent& e) {
  py::dict d;
  d["t_s"] = e.t_s;
  d["x_m"] = e.x_m;
  d["y_m"] = e.y_m;
  d["robot_x_m"] = e.robot_x_m;
  d["robot_y_m"] = e.robot_y_m;
  d["kind"] = to_string(e.kind);
  d["index"] = e.index;
  d["what"] = e.what;
  return d;
}

inline py::list events(const std::vector<CollisionEvent>& v) {
  py::list l;
  for (const auto& e : v) l.append(event_dict(e));
  return l;
}


}  // namespace afnav::bindings
