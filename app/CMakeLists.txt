# hexamill: the one binary - GUI, and the headless subcommands (which never need a display).
add_executable(hexamill main.cpp)
target_link_libraries(hexamill PRIVATE hexamill::cli hexamill::core hexamill::warnings hexamill::sanitizers)
if(HEXAMILL_BUILD_UI)
    target_link_libraries(hexamill PRIVATE hexamill::ui)
    target_compile_definitions(hexamill PRIVATE HEXAMILL_WITH_GUI)
endif()
install(TARGETS hexamill RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
