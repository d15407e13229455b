find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)
file(GLOB AFNAV_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(_core ${AFNAV_BINDING_SOURCES})
target_link_libraries(_core PRIVATE afnav::control afnav_control_internal afnav::sim afnav_fp)
# Outside a wheel build, _core lands in <build>/afnav_core; python/afnav finds it through the
# AFNAV_CORE_DIR environment variable (see python/afnav/__init__.py).
set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/afnav_core)
install(TARGETS _core DESTINATION afnav COMPONENT python)
