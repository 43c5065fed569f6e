# Shaders live as .glsl files under shaders/ and are embedded into the binary at build
# time: one generated .cpp holds every file as a raw string, keyed by its path relative
# to shaders/. `#include "x.glsl"` is resolved when a program is built (ShaderLibrary),
# which inserts `#line` directives so driver errors name the original file and line.
# FUNCTION name: the list is dermis::gl::name() instead of embeddedShaders(), for a tool's
# own shaders (bench/shaders), handed to ShaderLibrary as its `extra` sources.
function(dermis_embed_shaders target shader_dir)
    cmake_parse_arguments(PARSE_ARGV 2 arg "" "FUNCTION" "")
    if(NOT arg_FUNCTION)
        set(arg_FUNCTION embeddedShaders)
    endif()
    file(GLOB_RECURSE shader_files CONFIGURE_DEPENDS "${shader_dir}/*.glsl" "${shader_dir}/*.vert"
        "${shader_dir}/*.frag" "${shader_dir}/*.comp" "${shader_dir}/*.h")
    if(arg_FUNCTION STREQUAL "embeddedShaders")
        set(out "${CMAKE_CURRENT_BINARY_DIR}/EmbeddedShaders.cpp")
    else()
        set(out "${CMAKE_CURRENT_BINARY_DIR}/${arg_FUNCTION}.cpp")
    endif()
    add_custom_command(
        OUTPUT "${out}"
        COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${shader_dir} -DOUT=${out} -DFUNCTION=${arg_FUNCTION}
                -P "${PROJECT_SOURCE_DIR}/cmake/EmbedShadersScript.cmake"
        DEPENDS ${shader_files} "${PROJECT_SOURCE_DIR}/cmake/EmbedShadersScript.cmake"
        COMMENT "Embedding GLSL shaders"
        VERBATIM)
    target_sources(${target} PRIVATE "${out}")
endfunction()
