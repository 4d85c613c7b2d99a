# SPDX-License-Identifier: MIT
# Argument parsing is a library of its own so the tests can check it without a process.
add_library(illum_cli STATIC options.cpp option_table.cpp option_values.cpp option_text.cpp
            render_options.cpp)
target_include_directories(illum_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(illum_cli PUBLIC illum_all PRIVATE illum_warnings)

add_executable(illum main.cpp)
target_link_libraries(illum PRIVATE illum_cli illum_warnings)
target_compile_definitions(illum PRIVATE ILLUM_SHADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}/shaders")

# `cmake --install build/release --prefix ~/.local` puts illum on PATH; the shaders are in the
# binary, so it needs nothing beside it.
include(GNUInstallDirs)
install(TARGETS illum RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/README.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR})
