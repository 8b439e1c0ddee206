# G-code front end tests (owned by the G-code work).
hexamill_add_test(tst_gcode_lexer SOURCES tst_gcode_lexer.cpp LABELS core gcode)
hexamill_add_test(tst_gcode_parser SOURCES tst_gcode_parser.cpp LABELS core gcode)
hexamill_add_test(tst_gcode_golden SOURCES tst_gcode_golden.cpp LABELS core gcode)
hexamill_add_test(tst_gcode_corpus SOURCES tst_gcode_corpus.cpp LABELS core gcode)
hexamill_add_test(tst_gcode_language SOURCES tst_gcode_language.cpp LABELS core gcode)
hexamill_add_test(tst_gcode_splines SOURCES tst_gcode_splines.cpp LABELS core gcode)
# The benchmark's program generator is tested here too: the planner and validator benchmarks
# rely on its program being valid and reachable.
hexamill_add_test(tst_gcode_generator
    SOURCES tst_gcode_generator.cpp "${PROJECT_SOURCE_DIR}/tests/bench/program_generator.cpp"
    LABELS core gcode)
target_include_directories(tst_gcode_generator PRIVATE "${PROJECT_SOURCE_DIR}/tests/bench")
hexamill_add_test(tst_gcode_cutter_comp SOURCES tst_gcode_cutter_comp.cpp LABELS core gcode)
