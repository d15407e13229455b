# afnav::sim: world (Box2D), robot, moving agents, sonar simulator (KissFFT), clearance (FCL),
# closed-loop runner. Uses afnav::control.
# Debian's kissfft (and older) package configs call cmake_minimum_required(< 3.5), which CMake 4
# refuses; let them load with the 3.5 policies.
set(CMAKE_POLICY_VERSION_MINIMUM 3.5)
find_package(box2d REQUIRED)
find_package(fcl REQUIRED)
find_package(kissfft REQUIRED COMPONENTS SHARED)  # provides kissfft::kissfft-float
file(GLOB AFNAV_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_library(afnav_sim STATIC ${AFNAV_SIM_SOURCES})
add_library(afnav::sim ALIAS afnav_sim)
target_include_directories(afnav_sim PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/cpp/include>)
target_link_libraries(afnav_sim PUBLIC afnav::control box2d::box2d fcl kissfft::kissfft-float
                      PRIVATE afnav_warnings afnav_fp)
