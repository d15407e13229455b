#include "afnav/sim/scene.hpp"

#include <string>

#include "afnav/control/error.hpp"

namespace afnav::sim {

void WallSegment::validate() const {
  for (int i = 0; i < 2; ++i) {
    require_finite("WallSegment", std::string("a_m[") + char('0' + i) + "]", a_m[i]);
    require_finite("WallSegment", std::string("b_m[") + char('0' + i) + "]", b_m[i]);
  }
  if ((b_m - a_m).norm() <= 0.0) fail_argument("WallSegment", "length_m", 0.0, "must be > 0");
  require_non_negative("WallSegment", "reflectivity", reflectivity);
  if (reflectivity > 1.0) fail_argument("WallSegment", "reflectivity", reflectivity, "must be <= 1");
  require_non_negative("WallSegment", "roughness", roughness);
}

void CircleObstacle::validate() const {
  require_finite("CircleObstacle", "center_m[0]", center_m[0]);
  require_finite("CircleObstacle", "center_m[1]", center_m[1]);
  require_positive("CircleObstacle", "radius_m", radius_m);
  require_non_negative("CircleObstacle", "reflectivity", reflectivity);
  if (reflectivity > 1.0) fail_argument("CircleObstacle", "reflectivity", reflectivity, "must be <= 1");
}

void Scene::validate() const {
  for (std::size_t i = 0; i < segments.size(); ++i) {
    try {
      segments[i].validate();
    } catch (const InvalidArgument& e) {
      throw InvalidArgument("Scene.segments[" + std::to_string(i) + "]: " + e.what());
    }
  }
  for (std::size_t i = 0; i < circles.size(); ++i) {
    try {
      circles[i].validate();
    } catch (const InvalidArgument& e) {
      throw InvalidArgument("Scene.circles[" + std::to_string(i) + "]: " + e.what());
    }
  }
}

}  // namespace afnav::sim
