# afnav::control: frames, flow model, regions and masks, layered controller, waypoint guidance.
# Eigen and the standard library only: this is what firmware links.
file(GLOB AFNAV_CONTROL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_library(afnav_control STATIC ${AFNAV_CONTROL_SOURCES})
add_library(afnav::control ALIAS afnav_control)
set_target_properties(afnav_control PROPERTIES EXPORT_NAME control)
target_include_directories(afnav_control PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/cpp/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The controller's internal headers (masks, sums, filters, the echo memory) live next to their
# sources and are not installed: "control/controller/...". afnav's own tests and bindings, which
# reach into them, link afnav_control_internal.
target_include_directories(afnav_control PRIVATE ${PROJECT_SOURCE_DIR}/cpp/src)
add_library(afnav_control_internal INTERFACE)
target_include_directories(afnav_control_internal INTERFACE ${PROJECT_SOURCE_DIR}/cpp/src)
target_link_libraries(afnav_control_internal INTERFACE afnav_control)
target_link_libraries(afnav_control PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:afnav_warnings>
                      $<BUILD_INTERFACE:afnav_fp>)
target_compile_features(afnav_control PUBLIC cxx_std_17)
