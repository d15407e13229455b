#include "afnav/control/guidance/guidance_params.hpp"

#include "afnav/control/angle.hpp"
#include "afnav/control/error.hpp"

namespace afnav {
namespace {
void require_at_most(const char* name, double value, double max, const char* text) {
  if (value > max) fail_argument("GuidanceParams", name, value, text);
}
}  // namespace

void GuidanceParams::validate() const {
  require_positive("GuidanceParams", "v_max_m_s", v_max_m_s);
  require_positive("GuidanceParams", "omega_max_rad_s", omega_max_rad_s);
  require_positive("GuidanceParams", "accel_max_m_s2", accel_max_m_s2);
  require_positive("GuidanceParams", "angular_accel_max_rad_s2", angular_accel_max_rad_s2);
  require_positive("GuidanceParams", "acceptance_radius_m", acceptance_radius_m);
  require_positive("GuidanceParams", "gamma_1_s", gamma_1_s);
  require_positive("GuidanceParams", "k_1_s", k_1_s);
  require_non_negative("GuidanceParams", "detour_after_s", detour_after_s);
  require_positive("GuidanceParams", "detour_progress_m", detour_progress_m);
  require_positive("GuidanceParams", "detour_angle_rad", detour_angle_rad);
  require_at_most("detour_angle_rad", detour_angle_rad, kPiRad / 2, "must be <= pi/2");
  require_positive("GuidanceParams", "detour_max_s", detour_max_s);
  require_non_negative("GuidanceParams", "turn_in_place_rad", turn_in_place_rad);
  require_at_most("turn_in_place_rad", turn_in_place_rad, kPiRad, "must be <= pi");
  require_non_negative("GuidanceParams", "slide_look_ahead_m", slide_look_ahead_m);
  require_positive("GuidanceParams", "slide_half_width_m", slide_half_width_m);
  require_non_negative("GuidanceParams", "slide_switch_margin_rad", slide_switch_margin_rad);
  require_positive("GuidanceParams", "slide_step_rad", slide_step_rad);
  require_at_most("slide_step_rad", slide_step_rad, kPiRad / 2, "must be <= pi/2");
  require_non_negative("GuidanceParams", "turn_stall_s", turn_stall_s);
  require_positive("GuidanceParams", "turn_stall_rate_rad_s", turn_stall_rate_rad_s);
  require_positive("GuidanceParams", "turn_stall_speed_m_s", turn_stall_speed_m_s);
  require_non_negative("GuidanceParams", "turn_stall_exit_rad", turn_stall_exit_rad);
  require_at_most("turn_stall_exit_rad", turn_stall_exit_rad, kPiRad, "must be <= pi");
  require_positive("GuidanceParams", "turn_stall_max_s", turn_stall_max_s);
}

}  // namespace afnav
