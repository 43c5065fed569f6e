# Shaders live as .glsl files under shaders/ and are embedded into the binary at build
# time: one generated .cpp holds every file as a raw string, keyed by its path relative
# to shaders/. `#include "x.glsl"` is resolved when a program is built (ShaderLibrary),
# which inserts `#line` directives so driver errors name the original file and line.
function(dermis_embed_shaders target shader_dir)
    file(GLOB_RECURSE shader_files CONFIGURE_DEPENDS "${shader_dir}/*.glsl" "${shader_dir}/*.vert"
        "${shader_dir}/*.frag" "${shader_dir}/*.comp" "${shader_dir}/*.h")
    set(out "${CMAKE_CURRENT_BINARY_DIR}/EmbeddedShaders.cpp")
    add_custom_command(
        OUTPUT "${out}"
        COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${shader_dir} -DOUT=${out}
                -P "${PROJECT_SOURCE_DIR}/cmake/EmbedShadersScript.cmake"
        DEPENDS ${shader_files} "${PROJECT_SOURCE_DIR}/cmake/EmbedShadersScript.cmake"
        COMMENT "Embedding GLSL shaders"
        VERBATIM)
    target_sources(${target} PRIVATE "${out}")
endfunction()
