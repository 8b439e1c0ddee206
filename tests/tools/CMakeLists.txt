# Project tools that generate documentation from the code (not shipped).
add_executable(hexamill-paper-report paper_report.cpp)
target_link_libraries(hexamill-paper-report PRIVATE hexamill::core_internal hexamill::cli Qt6::Widgets
                      QCustomPlotQt6::QCustomPlotQt6 hexamill::warnings hexamill::sanitizers)
target_compile_definitions(hexamill-paper-report PRIVATE
    HEXAMILL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The report must always be reproducible from the code: build it into the build tree.
add_test(NAME paper_report
         COMMAND hexamill-paper-report "${CMAKE_CURRENT_BINARY_DIR}/paper-report")
set_tests_properties(paper_report PROPERTIES LABELS "docs" TIMEOUT 300
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
