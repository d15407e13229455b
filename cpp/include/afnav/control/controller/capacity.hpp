#pragma once
// Fixed capacities of the controller's per-tick data, so that a tick never touches the heap.
namespace afnav {

inline constexpr int kMaxSensors = 8;              // sensors per layout
inline constexpr int kMaxLateralDistances = 128;   // AFF lateral distances d (both sides together)

}  // namespace afnav
