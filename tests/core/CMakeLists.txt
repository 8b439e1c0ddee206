hexamill_add_test(tst_kinematics SOURCES tst_kinematics.cpp LABELS core)
hexamill_add_test(tst_machine SOURCES tst_machine.cpp LABELS core)
hexamill_add_test(tst_cli SOURCES tst_cli.cpp LABELS core cli)
hexamill_add_test(tst_scurve SOURCES tst_scurve.cpp LABELS core motion)
hexamill_add_test(tst_motion SOURCES tst_motion.cpp LABELS core motion TIMEOUT 900)
hexamill_add_test(tst_validate SOURCES tst_validate.cpp LABELS core validate)
# Streaming validation against the whole-trajectory path (issue 17 item 2).
hexamill_add_test(tst_validate_stream SOURCES tst_validate_stream.cpp ../bench/program_generator.cpp
    LABELS core validate TIMEOUT 900)
hexamill_add_test(tst_stock SOURCES tst_stock.cpp LABELS core validate TIMEOUT 60)
hexamill_add_test(tst_manual_core SOURCES tst_manual_core.cpp LABELS core gcode validate)
hexamill_add_test(tst_path_sampler SOURCES tst_path_sampler.cpp LABELS core motion)
hexamill_add_test(tst_control SOURCES tst_control.cpp LABELS core control TIMEOUT 600)
hexamill_add_test(tst_drive SOURCES tst_drive.cpp LABELS core control)
# Under the sanitizers the stress test outlasts Qt Test's 5-minute limit per function.
hexamill_add_test(tst_runner SOURCES tst_runner.cpp LABELS core control threads TIMEOUT 900
    ENVIRONMENT QTEST_FUNCTION_TIMEOUT=840000)
include(gcode.cmake)
include(hostile.cmake)
