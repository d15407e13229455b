# Example programs, built against the installed afnav (the afnav_installed fixture and the prefix
# ${consumer_prefix} of tests/CMakeLists.txt) and run as smoke tests.
set(firmware_replay_build ${CMAKE_CURRENT_BINARY_DIR}/firmware-replay-build)
add_test(NAME example_firmware_replay_configure
         COMMAND ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR}/examples/firmware_replay -B ${firmware_replay_build}
                 -DCMAKE_PREFIX_PATH=${consumer_prefix} -DCMAKE_BUILD_TYPE=Release ${consumer_flags})
add_test(NAME example_firmware_replay_build COMMAND ${CMAKE_COMMAND} --build ${firmware_replay_build})
add_test(NAME example_firmware_replay_generate
         COMMAND ${firmware_replay_build}/afnav_firmware_replay --generate ${firmware_replay_build}/sample.afes)
add_test(NAME example_firmware_replay_run
         COMMAND ${firmware_replay_build}/afnav_firmware_replay ${firmware_replay_build}/sample.afes)
set_tests_properties(example_firmware_replay_configure PROPERTIES FIXTURES_REQUIRED afnav_installed
                     FIXTURES_SETUP firmware_replay_configured LABELS "cpp;example")
set_tests_properties(example_firmware_replay_build PROPERTIES FIXTURES_REQUIRED firmware_replay_configured
                     FIXTURES_SETUP firmware_replay_built LABELS "cpp;example")
set_tests_properties(example_firmware_replay_generate PROPERTIES FIXTURES_REQUIRED firmware_replay_built
                     FIXTURES_SETUP firmware_replay_sample LABELS "cpp;example")
# The sample drives along a wall towards a post: the run must follow the wall, avoid and then stop.
set_tests_properties(example_firmware_replay_run PROPERTIES FIXTURES_REQUIRED firmware_replay_sample
                     LABELS "cpp;example"
                     PASS_REGULAR_EXPRESSION "afnav firmware_replay ok: 14 ticks; layers seen: collision_avoidance obstacle_avoidance flow_single_wall")
