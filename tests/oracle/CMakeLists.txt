# Differential tests against LinuxCNC's own interpreter (rs274 -g, package linuxcnc-uspace):
# the corpus, LinuxCNC's example programs, the feature programs of tests/data/ngc, and seeded
# random programs. Without rs274 they skip, except in CI (CI=true), where they fail.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_FOUND)
    return()
endif()
set(oracle "${CMAKE_CURRENT_SOURCE_DIR}/compare_rs274.py")
set(data "${PROJECT_SOURCE_DIR}/tests/data")
add_test(NAME oracle_rs274_corpus
         COMMAND ${CMAKE_COMMAND} -E env "HEXAMILL_ORACLE_REQUIRE=$ENV{CI}"
                 ${Python3_EXECUTABLE} ${oracle} --hexamill $<TARGET_FILE:hexamill>
                 --expect-differ "${CMAKE_CURRENT_SOURCE_DIR}/known_differences.txt"
                 --subroutine-path "${data}/ngc/sub"
                 "${data}/corpus" "${data}/ngc" /usr/share/linuxcnc/ncfiles
                 /usr/share/doc/linuxcnc/examples)
add_test(NAME oracle_rs274_random
         COMMAND ${CMAKE_COMMAND} -E env "HEXAMILL_ORACLE_REQUIRE=$ENV{CI}"
                 ${Python3_EXECUTABLE} ${oracle} --hexamill $<TARGET_FILE:hexamill>
                 --random 200 --seed 20261218 --allow-random-differ 0.03)
set_tests_properties(oracle_rs274_corpus oracle_rs274_random PROPERTIES
                     LABELS "oracle;gcode;slow" TIMEOUT 900)
