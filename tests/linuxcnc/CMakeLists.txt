# The LinuxCNC export: its own checks (no LinuxCNC needed), and the real LinuxCNC 2.9 started
# headless on the export, its genhexkins compared with `hexamill ik` (package linuxcnc-uspace;
# without it the test is skipped, except in CI (CI=true), where it fails).
# The linuxcncrsh client against a fake linuxcncrsh (fake_rsh_server.h) that misbehaves on
# purpose: fast, no LinuxCNC needed.
if(TARGET hexamill_linuxcnc)
    # Qt6::Network is imported in linuxcnc/'s scope only; the fake server needs it here too
    # (the ASan preset, without the GUI, finds Qt nowhere else).
    find_package(Qt6 6.4 REQUIRED COMPONENTS Core Network)
    hexamill_add_test(tst_linuxcnc_client SOURCES tst_linuxcnc_client.cpp fake_rsh_server.h
                      LIBS hexamill::linuxcnc Qt6::Network LABELS "linuxcnc;cli" TIMEOUT 120)
endif()

find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_FOUND)
    return()
endif()
add_test(NAME linuxcnc_export
         COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/check_export.py"
                 --hexamill $<TARGET_FILE:hexamill>
                 --machine "${PROJECT_SOURCE_DIR}/resources/machines/paper.json")
set_tests_properties(linuxcnc_export PROPERTIES LABELS "linuxcnc;cli" TIMEOUT 120)
add_test(NAME linuxcnc_genhexkins
         COMMAND ${CMAKE_COMMAND} -E env "HEXAMILL_ORACLE_REQUIRE=$ENV{CI}"
                 ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/check_linuxcnc.py"
                 --hexamill $<TARGET_FILE:hexamill> --timeout 100
                 --report "${CMAKE_CURRENT_BINARY_DIR}/linuxcnc_genhexkins.json")
# 100 s for start-up and moves (about 75 s needed) + at most ~75 s of forced shutdown stay
# under the 180 s limit, so CTest never kills the script with LinuxCNC still running.
# One LinuxCNC per host (HAL shared memory, /tmp/linuxcnc.lock): never two at once.
set_tests_properties(linuxcnc_genhexkins PROPERTIES
                     LABELS "linuxcnc;slow" TIMEOUT 180 SKIP_RETURN_CODE 77
                     RESOURCE_LOCK linuxcnc)
# `hexamill run --linuxcnc` of the reachable paper square on the real LinuxCNC: exit 0, the
# final pose, no LinuxCNC error, and the max deviation of its joints from the planned legs;
# then a mismatched machine file and a frozen linuxcncrsh. The square takes ~55 s; all of it
# ~75 s, under --timeout 100 s.
if(TARGET hexamill_linuxcnc)
    add_test(NAME linuxcnc_run
             COMMAND ${CMAKE_COMMAND} -E env "HEXAMILL_ORACLE_REQUIRE=$ENV{CI}"
                     ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/check_run.py"
                     --hexamill $<TARGET_FILE:hexamill> --timeout 100
                     --program "${PROJECT_SOURCE_DIR}/resources/examples/paper-square-reachable.nc"
                     --default-machine "${PROJECT_SOURCE_DIR}/resources/machines/paper.json"
                     --report "${CMAKE_CURRENT_BINARY_DIR}/linuxcnc_run.json")
    set_tests_properties(linuxcnc_run PROPERTIES
                         LABELS "linuxcnc;slow" TIMEOUT 180 SKIP_RETURN_CODE 77
                         RESOURCE_LOCK linuxcnc)
endif()
