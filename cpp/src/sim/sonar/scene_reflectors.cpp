#include "afnav/sim/sonar/scene_reflectors.hpp"

#include <algorithm>
#include <cmath>

#include "afnav/control/error.hpp"
#include "afnav/sim/sonar/echo_synthesis.hpp"
#include "afnav/sim/sonar/ray_cast.hpp"
#include "afnav/sim/sonar/segment_occlusion.hpp"

namespace afnav::sim {

void ReflectorModelParams::validate() const {
  const char* where = "ReflectorModelParams";
  require_non_negative(where, "specular_gain", specular_gain);
  require_positive(where, "specular_lobe_rad", specular_lobe_rad);
  require_positive(where, "diffuse_spacing_m", diffuse_spacing_m);
  require_non_negative(where, "diffuse_strength", diffuse_strength);
  require_non_negative(where, "edge_strength", edge_strength);
  require_non_negative(where, "corner_gain", corner_gain);
  require_non_negative(where, "circle_gain", circle_gain);
  require_positive(where, "joint_tolerance_m", joint_tolerance_m);
  require_non_negative(where, "min_range_m", min_range_m);
  require_finite(where, "max_range_m", max_range_m);
  if (!(max_range_m > min_range_m)) fail_argument(where, "max_range_m", max_range_m, "must be > min_range_m");
  require_positive(where, "max_abs_azimuth_rad", max_abs_azimuth_rad);
}

namespace {
double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }

// (p - q).norm() < tol, without the square root when a coordinate alone is more than 2 tol apart
// (the norm is then >= that coordinate's difference, to within far less than a factor 2).
bool near(const Eigen::Vector2d& p, const Eigen::Vector2d& q, double tol) {
  if (std::abs(p.x() - q.x()) > 2.0 * tol || std::abs(p.y() - q.y()) > 2.0 * tol) return false;
  return (p - q).norm() < tol;
}

// A fixed pseudo-random number in [0, 1) for scatterer j of segment i.
double unit_hash(std::uint64_t i, std::uint64_t j, std::uint64_t salt) {
  std::uint64_t state = (i * 0x100000001B3ull) ^ (j * 0x9E3779B97F4A7C15ull) ^ salt;
  return static_cast<double>(splitmix64(state) >> 11) * (1.0 / 9007199254740992.0);
}
}  // namespace

SceneReflectors::SceneReflectors(const ReflectorModelParams& params, std::size_t capacity)
    : params_(params), capacity_(capacity) {
  params_.validate();
  out_.reserve(capacity_);
}

void SceneReflectors::add(const Eigen::Vector2d& p, double strength, ReflectorKind kind) {
  if (strength <= 0.0) return;
  if (out_.size() >= capacity_) {
    ++dropped_;
    return;
  }
  PointReflector r;
  r.position_m = Eigen::Vector3d(p.x(), p.y(), 0.0);
  r.strength = strength;
  r.kind = kind;
  out_.push_back(r);
}

bool SceneReflectors::visible(const Eigen::Vector2d& p, int skip_a, int skip_b, int skip_circle) const {
  const double r = p.norm();
  if (r < params_.min_range_m || r > params_.max_range_m) return false;
  // |atan2| <= pi/2 (rounded) in front of the sensor: atan2 only behind it, unless the limit is narrower.
  if ((p.x() < 0.0 || params_.max_abs_azimuth_rad < 1.6) &&
      std::abs(std::atan2(p.y(), p.x())) > params_.max_abs_azimuth_rad)
    return false;
  const Eigen::Vector2d o(0.0, 0.0);
  const double t_max = 1.0 - 1e-9;
  // Any segment that blocks decides; the one that blocked last is tried first (neighbouring
  // scatterers are hidden by the same wall), which changes no answer.
  const int ns = static_cast<int>(a_.size());
  if (last_blocker_ >= 0 && last_blocker_ < ns && last_blocker_ != skip_a && last_blocker_ != skip_b &&
      ray_from_origin_hits_before(p, a_[last_blocker_], b_[last_blocker_], t_max))
    return false;
  // Then all of them, several at a time (last_blocker_ again: it does not block, as just seen).
  const int i = first_blocking_segment(seg_ax_.data(), seg_ay_.data(), seg_ex_.data(), seg_ey_.data(), ns, p.x(),
                                       p.y(), skip_a, skip_b, t_max);
  if (i >= 0) {
    last_blocker_ = i;
    return false;
  }
  for (int i = 0; i < static_cast<int>(centers_.size()); ++i) {
    if (i == skip_circle) continue;
    if (ray_circle_hit(o, p, centers_[i], radii_[i]) < t_max) return false;
  }
  return true;
}

const std::vector<PointReflector>& SceneReflectors::extract(const Scene& scene, const Pose2D& pose) {
  out_.clear();
  dropped_ = 0;
  to_sensor_frame(scene, pose);
  find_joints();
  for (int i = 0; i < static_cast<int>(a_.size()); ++i) {
    const WallSegment& seg = scene.segments[i];
    const Eigen::Vector2d a = a_[i], e = b_[i] - a_[i];
    const double len = e.norm();
    const Eigen::Vector2d n(-e.y() / len, e.x() / len);  // a unit normal
    // Nearest point of the segment; skip segments entirely out of range.
    const double t = std::clamp(-a.dot(e) / (len * len), 0.0, 1.0);
    const Eigen::Vector2d q = a + t * e;
    const double d = q.norm();
    if (d > params_.max_range_m || d <= 0.0) continue;
    add_specular(i, seg, n, q, t, d);
    add_diffuse(i, seg, a, e, n, len);
    add_endpoints(i, scene);
  }
  add_circles(scene);
  return out_;
}

void SceneReflectors::to_sensor_frame(const Scene& scene, const Pose2D& pose) {
  const double ch = std::cos(pose.heading_rad), sh = std::sin(pose.heading_rad);
  auto to_sensor = [&](const Eigen::Vector2d& w) {
    const double dx = w.x() - pose.x_m, dy = w.y() - pose.y_m;
    return Eigen::Vector2d(ch * dx + sh * dy, -sh * dx + ch * dy);
  };
  const int ns = static_cast<int>(scene.segments.size()), nc = static_cast<int>(scene.circles.size());
  a_.resize(ns);
  b_.resize(ns);
  const std::size_t padded = static_cast<std::size_t>((ns + kSegmentLanes - 1) / kSegmentLanes * kSegmentLanes);
  seg_ax_.assign(padded, 0.0);
  seg_ay_.assign(padded, 0.0);
  seg_ex_.assign(padded, 0.0);
  seg_ey_.assign(padded, 0.0);
  for (int i = 0; i < ns; ++i) {
    a_[i] = to_sensor(scene.segments[i].a_m);
    b_[i] = to_sensor(scene.segments[i].b_m);
    seg_ax_[i] = a_[i].x();
    seg_ay_[i] = a_[i].y();
    seg_ex_[i] = b_[i].x() - a_[i].x();  // as ray_from_origin_hits_before computes e
    seg_ey_[i] = b_[i].y() - a_[i].y();
  }
  centers_.resize(nc);
  radii_.resize(nc);
  for (int i = 0; i < nc; ++i) {
    centers_[i] = to_sensor(scene.circles[i].center_m);
    radii_[i] = scene.circles[i].radius_m;
  }
}

void SceneReflectors::find_joints() {
  const int ns = static_cast<int>(a_.size());
  joint_a_.assign(ns, -1);
  joint_b_.assign(ns, -1);
  const double tol = params_.joint_tolerance_m;
  for (int i = 0; i < ns; ++i)
    for (int j = 0; j < ns; ++j) {
      if (i == j) continue;
      for (int e = 0; e < 2; ++e) {
        const Eigen::Vector2d& p = e == 0 ? a_[i] : b_[i];
        int& slot = e == 0 ? joint_a_[i] : joint_b_[i];
        if (slot < 0 && (near(p, a_[j], tol) || near(p, b_[j], tol))) slot = j;
      }
    }
}

void SceneReflectors::add_specular(int i, const WallSegment& seg, const Eigen::Vector2d& n, const Eigen::Vector2d& q,
                                   double t, double d) {
  // The mirror (image-source) echo 1 / (2 d), i.e. strength d / 2; off the segment's ends a lobe.
  const double b2 = 2.0 * params_.specular_lobe_rad * params_.specular_lobe_rad;
  double lobe = 1.0;
  if (t <= 0.0 || t >= 1.0) {
    const double cos_a = std::min(1.0, std::abs(n.dot(q)) / d);
    const double ang = std::acos(cos_a);
    lobe = std::exp(-ang * ang / b2);
  }
  const int partner = t <= 0.0 ? joint_a_[i] : (t >= 1.0 ? joint_b_[i] : -1);
  if (lobe > 1e-3 && visible(q, i, partner, -1))
    add(q, params_.specular_gain * seg.reflectivity * 0.5 * d * lobe, ReflectorKind::specular);
}

void SceneReflectors::add_diffuse(int i, const WallSegment& seg, const Eigen::Vector2d& a, const Eigen::Vector2d& e,
                                  const Eigen::Vector2d& n, double len) {
  if (!(seg.roughness > 0.0 && params_.diffuse_strength > 0.0)) return;
  const double spacing = params_.diffuse_spacing_m;
  const double base = params_.diffuse_strength * std::sqrt(spacing / 0.05) * seg.roughness;
  const int count = static_cast<int>(std::floor(len / spacing));
  for (int j = 0; j < count; ++j) {
    const double s = (j + 0.5 + 0.8 * (unit_hash(i, j, 1) - 0.5)) * spacing;
    const Eigen::Vector2d p = a + (s / len) * e;
    const double r = p.norm();
    if (r < params_.min_range_m || r > params_.max_range_m) continue;
    const double cos_inc = std::abs(n.dot(p)) / r;
    const double w = std::sqrt(-std::log(std::max(1e-12, 1.0 - unit_hash(i, j, 2))));  // Rayleigh, E[w^2] = 1
    const double strength = base * cos_inc * w;
    if (strength > 0.0 && visible(p, i, -1, -1)) add(p, strength, ReflectorKind::diffuse);
  }
}

void SceneReflectors::add_endpoints(int i, const Scene& scene) {
  const WallSegment& seg = scene.segments[i];
  const double tol = params_.joint_tolerance_m;
  for (int end = 0; end < 2; ++end) {
    const Eigen::Vector2d v = end == 0 ? a_[i] : b_[i];
    const Eigen::Vector2d other = end == 0 ? b_[i] : a_[i];
    const int partner = end == 0 ? joint_a_[i] : joint_b_[i];
    if (partner < 0) {
      if (visible(v, i, -1, -1)) add(v, params_.edge_strength * seg.reflectivity, ReflectorKind::edge);
      continue;
    }
    if (partner < i) continue;  // once per joint
    const Eigen::Vector2d far = (a_[partner] - v).norm() < tol ? b_[partner] : a_[partner];
    const Eigen::Vector2d u1 = other - v, u2 = far - v, s = -v;  // s: from the joint to the sensor
    const double wedge = cross(u1, u2);
    if (std::abs(wedge) < 1e-9 * u1.norm() * u2.norm()) continue;  // straight continuation
    const bool inside = (cross(u1, s) * wedge > 0.0) && (cross(s, u2) * wedge > 0.0);
    const double refl = std::min(seg.reflectivity, scene.segments[partner].reflectivity);
    if (!visible(v, i, partner, -1)) continue;
    if (inside)
      add(v, params_.corner_gain * refl * 0.5 * v.norm(), ReflectorKind::corner);
    else
      add(v, params_.edge_strength * refl, ReflectorKind::edge);
  }
}

void SceneReflectors::add_circles(const Scene& scene) {
  for (int i = 0; i < static_cast<int>(centers_.size()); ++i) {
    const double dc = centers_[i].norm(), a = radii_[i];
    if (dc <= a) continue;
    const Eigen::Vector2d q = centers_[i] * (1.0 - a / dc);
    const double d = dc - a;
    if (visible(q, -1, -1, i))
      add(q, params_.circle_gain * scene.circles[i].reflectivity * 0.5 * d * std::sqrt(a / (a + d)),
          ReflectorKind::circle);
  }
}

}  // namespace afnav::sim
