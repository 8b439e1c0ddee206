# Sources of the G-code front end (relative to core/).
set(HEXAMILL_GCODE_SOURCES
    gcode/code_table.cpp
    gcode/diagnostic_sink.cpp
    gcode/dump.cpp
    gcode/interpreter.cpp
    gcode/interpreter_decode.cpp
    gcode/interpreter_modal.cpp
    gcode/interpreter_motion.cpp
    gcode/lexer.cpp
    gcode/lexer_comments.cpp
    gcode/lexer_errors.cpp
    gcode/lexer_number.cpp
    gcode/parser.cpp
    gcode/program.cpp
)
