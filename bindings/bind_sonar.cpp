// The eRTIS sonar simulator (submodule afnav._core.sonar; use afnav.sonar). Scenes cross as arrays
// (segments (k, 4) [ax, ay, bx, by] m, circles (c, 3) [cx, cy, r] m, pose (x, y, heading)); the GIL is
// released while C++ works; results are fresh numpy arrays written in place (no extra copy).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <string>

#include "afnav/control/error.hpp"
#include "afnav/sim/sonar/ertis_simulator.hpp"
#include "bind.hpp"

namespace py = pybind11;

namespace afnav::bindings {
namespace {
using namespace afnav::sim;
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

SonarMode parse_mode(const std::string& mode) {
  if (mode == "full") return SonarMode::full_chain;
  if (mode == "fast") return SonarMode::fast_path;
  throw InvalidArgument("ErtisSimulator: mode = '" + mode + "' must be 'full' or 'fast'");
}

std::vector<PointReflector> point_list(const DoubleArray& positions, const DoubleArray& strengths) {
  if (positions.ndim() != 2 || positions.shape(1) != 3)
    throw InvalidArgument("ErtisSimulator: positions_m must have shape (n, 3) [m, sensor frame]");
  if (strengths.ndim() != 1 || strengths.shape(0) != positions.shape(0))
    throw InvalidArgument("ErtisSimulator: strengths must have shape (n,) with n = " + std::to_string(positions.shape(0)));
  std::vector<PointReflector> out(static_cast<std::size_t>(positions.shape(0)));
  for (py::ssize_t i = 0; i < positions.shape(0); ++i) {
    for (int k = 0; k < 3; ++k) {
      out[i].position_m[k] = positions.at(i, k);
      require_finite("ErtisSimulator", "positions_m[" + std::to_string(i) + "][" + std::to_string(k) + "]",
                     out[i].position_m[k]);
    }
    out[i].strength = strengths.at(i);
    require_finite("ErtisSimulator", "strengths[" + std::to_string(i) + "]", out[i].strength);
  }
  return out;
}

Scene scene_of(const DoubleArray& segments, const DoubleArray& seg_reflectivity, const DoubleArray& seg_roughness,
               const DoubleArray& circles, const DoubleArray& circle_reflectivity) {
  Scene s;
  if (segments.size() > 0) {
    if (segments.ndim() != 2 || segments.shape(1) != 4)
      throw InvalidArgument("ErtisSimulator: segments_m must have shape (k, 4) [ax, ay, bx, by]");
    const py::ssize_t k = segments.shape(0);
    if (seg_reflectivity.size() != k || seg_roughness.size() != k)
      throw InvalidArgument("ErtisSimulator: reflectivity and roughness need one value per segment (" +
                            std::to_string(k) + ")");
    for (py::ssize_t i = 0; i < k; ++i) {
      WallSegment w;
      w.a_m = {segments.at(i, 0), segments.at(i, 1)};
      w.b_m = {segments.at(i, 2), segments.at(i, 3)};
      w.reflectivity = seg_reflectivity.data()[i];
      w.roughness = seg_roughness.data()[i];
      s.segments.push_back(w);
    }
  }
  if (circles.size() > 0) {
    if (circles.ndim() != 2 || circles.shape(1) != 3)
      throw InvalidArgument("ErtisSimulator: circles_m must have shape (c, 3) [cx, cy, radius]");
    if (circle_reflectivity.size() != circles.shape(0))
      throw InvalidArgument("ErtisSimulator: circle_reflectivity needs one value per circle");
    for (py::ssize_t i = 0; i < circles.shape(0); ++i) {
      CircleObstacle c;
      c.center_m = {circles.at(i, 0), circles.at(i, 1)};
      c.radius_m = circles.at(i, 2);
      c.reflectivity = circle_reflectivity.data()[i];
      s.circles.push_back(c);
    }
  }
  s.validate();
  return s;
}

Pose2D pose_of(const DoubleArray& pose) {
  if (pose.size() != 3) throw InvalidArgument("ErtisSimulator: sensor_pose must be (x_m, y_m, heading_rad)");
  Pose2D p{pose.data()[0], pose.data()[1], pose.data()[2]};
  require_finite("ErtisSimulator", "sensor_pose.x_m", p.x_m);
  require_finite("ErtisSimulator", "sensor_pose.y_m", p.y_m);
  require_finite("ErtisSimulator", "sensor_pose.heading_rad", p.heading_rad);
  return p;
}

py::array_t<float> image(const ErtisSimulator& s) {
  return py::array_t<float>({s.grid().n_ranges, s.grid().n_azimuths});
}

#define AFNAV_SCENE_ARGS                                                                               \
  const DoubleArray &segments, const DoubleArray &seg_reflectivity, const DoubleArray &seg_roughness, \
      const DoubleArray &circles, const DoubleArray &circle_reflectivity, const DoubleArray &pose
#define AFNAV_SCENE_PYARGS                                                                    \
  py::arg("segments_m"), py::arg("segment_reflectivity"), py::arg("segment_roughness"), \
      py::arg("circles_m"), py::arg("circle_reflectivity"), py::arg("sensor_pose")
// The parameter structs of ErtisParams, and the microphone CSV reader.
void bind_sonar_params(py::module_& m) {
  py::class_<ArrayParams>(m, "ArrayParams", "Microphone array and emitter, sensor frame (x boresight, y left, z up).")
      .def(py::init<>())
      .def_readwrite("mic_positions_m", &ArrayParams::mic_positions_m, "(n, 3) microphone positions [m]")
      .def_readwrite("emitter_position_m", &ArrayParams::emitter_position_m, "emitter position [m]")
      .def_readwrite("emitter_directivity_p", &ArrayParams::emitter_directivity_p, "P of (1-P)+P cos")
      .def_readwrite("mic_directivity_p", &ArrayParams::mic_directivity_p, "P of (1-P)+P cos");
  py::class_<CallParams>(m, "CallParams", "Hyperbolic FM call and sampling rate.")
      .def(py::init<>())
      .def_readwrite("f_start_hz", &CallParams::f_start_hz)
      .def_readwrite("f_end_hz", &CallParams::f_end_hz)
      .def_readwrite("duration_s", &CallParams::duration_s)
      .def_readwrite("taper_fraction", &CallParams::taper_fraction)
      .def_readwrite("fs_hz", &CallParams::fs_hz);
  py::class_<MediumParams>(m, "MediumParams", "Speed of sound and air absorption alpha(f) = slope f[kHz] + offset [dB/m].")
      .def(py::init<>())
      .def_readwrite("speed_of_sound_m_s", &MediumParams::speed_of_sound_m_s)
      .def_readwrite("absorption_db_per_m_per_khz", &MediumParams::absorption_db_per_m_per_khz)
      .def_readwrite("absorption_offset_db_per_m", &MediumParams::absorption_offset_db_per_m);
  py::class_<ReflectorModelParams>(m, "ReflectorModelParams", "How a Scene turns into reflectors.")
      .def(py::init<>())
      .def_readwrite("specular_gain", &ReflectorModelParams::specular_gain)
      .def_readwrite("specular_lobe_rad", &ReflectorModelParams::specular_lobe_rad)
      .def_readwrite("diffuse_spacing_m", &ReflectorModelParams::diffuse_spacing_m)
      .def_readwrite("diffuse_strength", &ReflectorModelParams::diffuse_strength)
      .def_readwrite("edge_strength", &ReflectorModelParams::edge_strength)
      .def_readwrite("corner_gain", &ReflectorModelParams::corner_gain)
      .def_readwrite("circle_gain", &ReflectorModelParams::circle_gain)
      .def_readwrite("joint_tolerance_m", &ReflectorModelParams::joint_tolerance_m)
      .def_readwrite("min_range_m", &ReflectorModelParams::min_range_m)
      .def_readwrite("max_range_m", &ReflectorModelParams::max_range_m)
      .def_readwrite("max_abs_azimuth_rad", &ReflectorModelParams::max_abs_azimuth_rad);
  py::enum_<Steering>(m, "Steering",
                      "Steering delays of the delay-and-sum: whole_sample (as on the eRTIS hardware), carrier_phase "
                      "(whole-sample envelope, exact carrier phase; default), linear_baseband (also interpolates "
                      "the envelope).")
      .value("whole_sample", Steering::whole_sample)
      .value("carrier_phase", Steering::carrier_phase)
      .value("linear_baseband", Steering::linear_baseband);
  py::class_<ProcessingParams>(m, "ProcessingParams", "Energyscape grid and synthesis/processing settings.")
      .def(py::init<>())
      .def_readwrite("grid", &ProcessingParams::grid)
      .def_readwrite("pulse_half_length_samples", &ProcessingParams::pulse_half_length_samples)
      .def_readwrite("fractional_delay_steps", &ProcessingParams::fractional_delay_steps)
      .def_readwrite("pulse_table_path_step_m", &ProcessingParams::pulse_table_path_step_m)
      .def_readwrite("range_block_bins", &ProcessingParams::range_block_bins)
      .def_readwrite("steering", &ProcessingParams::steering,
                     "Steering delays of the delay-and-sum (see Steering).")
      .def_readwrite("pulse_tail_noise_fraction", &ProcessingParams::pulse_tail_noise_fraction,
                     "Full chain with noise: each echo's pulse is cut where its left-out samples stay below this "
                     "fraction of the image's noise RMS in every cell (0: whole pulses).")
      .def_readwrite("single_tap_max_abs_azimuth_rad", &ProcessingParams::single_tap_max_abs_azimuth_rad,
                     "linear_baseband: azimuths within this angle of boresight use one tap (carrier phase) [rad].")
      .def_readwrite("max_reflectors", &ProcessingParams::max_reflectors);
  py::class_<FastPathParams>(m, "FastPathParams", "Point-spread-function table of the fast path.")
      .def(py::init<>())
      .def_readwrite("du", &FastPathParams::du)
      .def_readwrite("half_length_samples", &FastPathParams::half_length_samples)
      .def_readwrite("psf_threshold", &FastPathParams::psf_threshold)
      .def_readwrite("noise_images", &FastPathParams::noise_images)
      .def_readwrite("noise_block_bins", &FastPathParams::noise_block_bins)
      .def_property(
          "psf_ranges_m", [](const FastPathParams& f) { return std::vector<double>(f.psf_ranges_m, f.psf_ranges_m + 6); },
          [](FastPathParams& f, const std::vector<double>& v) {
            if (v.size() != 6) throw InvalidArgument("FastPathParams: psf_ranges_m needs 6 ranges");
            std::copy(v.begin(), v.end(), f.psf_ranges_m);
          });
  py::class_<ErtisParams>(m, "ErtisParams", "Everything an ErtisSimulator is built from (eRTIS defaults).")
      .def(py::init<>())
      .def_readwrite("array", &ErtisParams::array)
      .def_readwrite("call", &ErtisParams::call)
      .def_readwrite("medium", &ErtisParams::medium)
      .def_readwrite("reflectors", &ErtisParams::reflectors)
      .def_readwrite("processing", &ErtisParams::processing)
      .def_readwrite("fast_path", &ErtisParams::fast_path)
      .def_readwrite("noise_std", &ErtisParams::noise_std)
      .def("validate", &ErtisParams::validate);

  m.def("load_microphone_csv", &load_microphone_csv, py::arg("path"), "(n, 3) microphone positions [m] from a CSV.");
}

// CellDemand: the cells of an energyscape to render.
void bind_cell_demand(py::module_& m) {
  py::class_<CellDemand>(m, "CellDemand",
                         "The cells of an energyscape to render (e.g. LayeredController.cells_read(j)), built "
                         "once: per azimuth column the intervals of range bins. Pass it as `demand` to "
                         "ErtisSimulator.energyscape: only those cells are computed (exactly the full render's "
                         "values there), every other cell is 0.")
      .def(py::init([](const PolarGrid& grid, const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& cells) {
             if (cells.ndim() != 1) throw InvalidArgument("CellDemand: cells must be 1-D flat indices (range * n_azimuths + azimuth)");
             std::vector<std::uint32_t> c(static_cast<std::size_t>(cells.shape(0)));
             const std::int64_t limit = static_cast<std::int64_t>(grid.size());
             for (std::size_t q = 0; q < c.size(); ++q) {
               const std::int64_t v = cells.data()[q];
               if (v < 0 || v >= limit)
                 fail_argument("CellDemand", "cells[" + std::to_string(q) + "]", v,
                               "is outside the grid (" + std::to_string(grid.n_ranges) + " x " +
                                   std::to_string(grid.n_azimuths) + " = " + std::to_string(limit) + " cells)");
               c[q] = static_cast<std::uint32_t>(v);
             }
             return CellDemand(grid, c);
           }),
           py::arg("grid"), py::arg("cells"))
      .def_property_readonly("n_ranges", &CellDemand::n_ranges)
      .def_property_readonly("n_azimuths", &CellDemand::n_azimuths)
      .def_property_readonly("cell_count", &CellDemand::cell_count)
      .def_property_readonly("fraction", &CellDemand::fraction, "Demanded cells / grid cells.")
      .def_property_readonly("interval_count", &CellDemand::interval_count)
      .def("cells", [](const CellDemand& d) {
            const std::vector<std::uint32_t> c = d.cells();
            py::array_t<std::uint32_t> a(static_cast<py::ssize_t>(c.size()));
            std::copy(c.begin(), c.end(), a.mutable_data());
            return a;
          }, "Flat indices of the demanded cells, sorted.")
      .def("mask", [](const CellDemand& d) {
            py::array_t<bool> a({d.n_ranges(), d.n_azimuths()});
            bool* m = a.mutable_data();
            std::fill(m, m + static_cast<std::size_t>(d.n_ranges()) * d.n_azimuths(), false);
            for (std::uint32_t q : d.cells()) m[q] = true;
            return a;
          }, "Boolean [range, azimuth] image of the demand.");
}

// ErtisSimulator: construction and what it holds; its energyscapes and microphone signals are
// bound by bind_ertis_rendering, its reflectors and processing by bind_ertis_processing.
py::class_<ErtisSimulator> bind_ertis_simulator(py::module_& m) {
  py::class_<ErtisSimulator> c(m, "ErtisSimulator", "C++ eRTIS simulator; use afnav.sonar.ErtisSimulator.");
  c.def(py::init([](const ErtisParams& p) {
             py::gil_scoped_release release;
             return std::make_unique<ErtisSimulator>(p);
           }),
           py::arg("params"))
      .def_property_readonly("grid", &ErtisSimulator::grid)
      .def_property_readonly("n_mics", &ErtisSimulator::n_mics)
      .def_property_readonly("recording_samples", &ErtisSimulator::recording_samples)
      .def_property_readonly("calibration", &ErtisSimulator::calibration)
      .def_property("noise_scale", &ErtisSimulator::noise_scale, &ErtisSimulator::set_noise_scale,
                    "factor on params.noise_std of the energyscapes that follow (1: as built)")
      .def_property_readonly("memory_bytes", &ErtisSimulator::memory_bytes)
      .def_property_readonly("params", &ErtisSimulator::params)
      .def("sidelobe_envelope",
           [](ErtisSimulator& s, double max_range_m, double du_step, double window_m) {
             std::vector<float> g;
             {
               py::gil_scoped_release release;
               g = s.sidelobe_envelope(max_range_m, du_step, window_m);
             }
             py::array_t<float> a(static_cast<py::ssize_t>(g.size()));
             std::copy(g.begin(), g.end(), a.mutable_data());
             return a;
           },
           py::arg("max_range_m") = 1.2, py::arg("du_step") = 0.01, py::arg("window_m") = 0.045,
           "The array's azimuth sidelobe envelope G(du) from full-chain point-reflector images (0 over "
           "the main lobe), du = (j - (n - 1) / 2) x du_step: EchoMemoryParams.sidelobe_envelope")
      .def_property_readonly("call", [](const ErtisSimulator& s) {
        py::array_t<float> a(static_cast<py::ssize_t>(s.call().size()));
        std::copy(s.call().begin(), s.call().end(), a.mutable_data());
        return a;
      });
  return c;
}

void bind_ertis_rendering(py::class_<ErtisSimulator>& c) {
  c.def("_energyscape_points",
           [](ErtisSimulator& s, const DoubleArray& pos, const DoubleArray& str, std::uint64_t seed, const std::string& mode,
              const CellDemand* demand) {
             const auto refl = point_list(pos, str);
             const SonarMode md = parse_mode(mode);
             auto out = image(s);
             float* dst = out.mutable_data();
             py::gil_scoped_release release;
             s.energyscape(refl.data(), refl.size(), seed, dst, md, demand);
             return out;
           },
           py::arg("positions_m"), py::arg("strengths"), py::arg("noise_seed"), py::arg("mode"),
           py::arg("demand") = nullptr)
      .def("_energyscape_scene",
           [](ErtisSimulator& s, AFNAV_SCENE_ARGS, std::uint64_t seed, const std::string& mode, const CellDemand* demand) {
             const Scene scene = scene_of(segments, seg_reflectivity, seg_roughness, circles, circle_reflectivity);
             const Pose2D p = pose_of(pose);
             const SonarMode md = parse_mode(mode);
             auto out = image(s);
             float* dst = out.mutable_data();
             py::gil_scoped_release release;
             s.energyscape(scene, p, seed, dst, md, demand);
             return out;
           },
           AFNAV_SCENE_PYARGS, py::arg("noise_seed"), py::arg("mode"), py::arg("demand") = nullptr)
      .def("_mic_signals_points",
           [](ErtisSimulator& s, const DoubleArray& pos, const DoubleArray& str, std::uint64_t seed) {
             const auto refl = point_list(pos, str);
             py::array_t<float> out({s.n_mics(), s.recording_samples()});
             float* dst = out.mutable_data();
             py::gil_scoped_release release;
             s.mic_signals(refl.data(), refl.size(), seed, dst);
             return out;
           },
           py::arg("positions_m"), py::arg("strengths"), py::arg("noise_seed"))
      .def("_mic_signals_scene",
           [](ErtisSimulator& s, AFNAV_SCENE_ARGS, std::uint64_t seed) {
             const Scene scene = scene_of(segments, seg_reflectivity, seg_roughness, circles, circle_reflectivity);
             const Pose2D p = pose_of(pose);
             py::array_t<float> out({s.n_mics(), s.recording_samples()});
             float* dst = out.mutable_data();
             py::gil_scoped_release release;
             s.mic_signals(scene, p, seed, dst);
             return out;
           },
           AFNAV_SCENE_PYARGS, py::arg("noise_seed"));
}

// The simulator's reflectors of a scene and its processing of recordings.
void bind_ertis_processing(py::class_<ErtisSimulator>& c) {
  c.def("_reflectors_scene",
           [](ErtisSimulator& s, AFNAV_SCENE_ARGS) {
             const Scene scene = scene_of(segments, seg_reflectivity, seg_roughness, circles, circle_reflectivity);
             const auto& r = s.reflectors(scene, pose_of(pose));
             const py::ssize_t n = static_cast<py::ssize_t>(r.size());
             py::array_t<double> pos({n, py::ssize_t(3)}), str(n);
             py::array_t<std::int8_t> kind(n);
             for (py::ssize_t i = 0; i < n; ++i) {
               for (int k = 0; k < 3; ++k) pos.mutable_at(i, k) = r[i].position_m[k];
               str.mutable_at(i) = r[i].strength;
               kind.mutable_at(i) = static_cast<std::int8_t>(r[i].kind);
             }
             return py::make_tuple(pos, str, kind);
           },
           AFNAV_SCENE_PYARGS)
      .def("_process",
           [](ErtisSimulator& s, const FloatArray& rec) {
             if (rec.ndim() != 2) throw InvalidArgument("ErtisSimulator.process: recording must be 2-D (channels, samples)");
             const int ch = static_cast<int>(rec.shape(0)), n = static_cast<int>(rec.shape(1));
             auto out = image(s);
             float* dst = out.mutable_data();
             const float* src = rec.data();
             py::gil_scoped_release release;
             s.process(src, ch, n, dst);
             return out;
           },
           py::arg("recording"))
      .def("_process_directions",
           [](ErtisSimulator& s, const FloatArray& rec, const DoubleArray& az, const DoubleArray& el) {
             if (rec.ndim() != 2) throw InvalidArgument("ErtisSimulator.process: recording must be 2-D (channels, samples)");
             if (az.ndim() != 1 || el.ndim() != 1 || az.shape(0) != el.shape(0))
               throw InvalidArgument("ErtisSimulator.process: azimuth_rad and elevation_rad must be 1-D of one length");
             std::vector<Eigen::Vector2d> dirs;
             for (py::ssize_t i = 0; i < az.shape(0); ++i) dirs.emplace_back(az.at(i), el.at(i));
             const int ch = static_cast<int>(rec.shape(0)), n = static_cast<int>(rec.shape(1));
             py::array_t<float> out({static_cast<py::ssize_t>(s.grid().n_ranges), az.shape(0)});
             float* dst = out.mutable_data();
             const float* src = rec.data();
             py::gil_scoped_release release;
             s.process_directions(src, ch, n, dirs, dst);
             return out;
           },
           py::arg("recording"), py::arg("azimuth_rad"), py::arg("elevation_rad"));
}
}  // namespace

void bind_sonar(py::module_& parent) {
  py::module_ m = parent.def_submodule("sonar", "eRTIS sonar simulator (C++ core; use afnav.sonar).");
  bind_sonar_params(m);
  bind_cell_demand(m);
  py::class_<ErtisSimulator> simulator = bind_ertis_simulator(m);
  bind_ertis_rendering(simulator);
  bind_ertis_processing(simulator);
}

}  // namespace afnav::bindings
