# dermis::core is a handful of small libraries, one per folder of src/core, each built
# on the ones above it, so the pure-CPU parts build and test without GL:
#   physics  profiles, fitting, BRDF and blur maths; Error.h (no GL, no files)
#   io       images and meshes in and out (CPU structs only)
#   scene    scene files: the key table, parsing, validation, overrides, views, limits,
#            asset search and loading (SceneAssets)
#   bake     offline maps (ambient occlusion with Embree)
#   gl       RAII wrappers over OpenGL 4.5 DSA objects, shader library (libepoxy)
#   render   the renderer, GPU upload, targets, pass timer, and passes/ (one file per pass)
# Headers are included as "core/<layer>/X.h"; shaders/common/limits.h is shared with GLSL.
set(dermis_include_dirs
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>" "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>"
    "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/dermis>")
function(dermis_core_library name)
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/core/${name}/*.cpp")
    add_library(dermis_${name} STATIC ${sources})
    add_library(dermis::${name} ALIAS dermis_${name})
    set_target_properties(dermis_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
    target_include_directories(dermis_${name} PUBLIC ${dermis_include_dirs})
    target_link_libraries(dermis_${name} PUBLIC glm::glm fmt::fmt dermis_sanitizers
                          PRIVATE dermis_warnings)
    target_compile_definitions(dermis_${name} PUBLIC DERMIS_VERSION="${PROJECT_VERSION}")
endfunction()

dermis_core_library(physics)

dermis_core_library(io)
target_link_libraries(dermis_io PUBLIC dermis_physics
    PRIVATE tinygltf tinyobjloader::tinyobjloader tinyexr::tinyexr PkgConfig::STB)

dermis_core_library(scene)
target_link_libraries(dermis_scene PUBLIC dermis_physics dermis_io nlohmann_json::nlohmann_json)

dermis_core_library(bake)
target_link_libraries(dermis_bake PUBLIC dermis_io PRIVATE embree Threads::Threads)

dermis_core_library(gl)
target_link_libraries(dermis_gl PUBLIC dermis_physics PkgConfig::EPOXY)
dermis_embed_shaders(dermis_gl "${PROJECT_SOURCE_DIR}/shaders")

dermis_core_library(render)
target_link_libraries(dermis_render PUBLIC dermis_gl dermis_scene dermis_io dermis_physics
                      PRIVATE Threads::Threads)

add_library(dermis_core INTERFACE)
add_library(dermis::core ALIAS dermis_core)
set_target_properties(dermis_core PROPERTIES EXPORT_NAME core)
target_link_libraries(dermis_core INTERFACE dermis_render dermis_gl dermis_scene dermis_bake dermis_io dermis_physics)

# dermis::platform: EGL headless and GLFW window contexts.
file(GLOB platform_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/platform/*.cpp")
if(NOT DERMIS_BUILD_VIEWER)
    list(FILTER platform_sources EXCLUDE REGEX "Glfw")
endif()
add_library(dermis_platform STATIC ${platform_sources})
add_library(dermis::platform ALIAS dermis_platform)
set_target_properties(dermis_platform PROPERTIES EXPORT_NAME platform)
target_link_libraries(dermis_platform PUBLIC dermis_core PkgConfig::EGL PRIVATE dermis_warnings)
if(DERMIS_BUILD_VIEWER)
    target_link_libraries(dermis_platform PUBLIC glfw)
    target_compile_definitions(dermis_platform PUBLIC DERMIS_HAVE_GLFW=1)
endif()

# The dermis executable: one file per subcommand.
file(GLOB app_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp")
if(DERMIS_BUILD_VIEWER)
    set(imgui_backend_dir /usr/share/doc/libimgui-dev/examples/backends)
    add_library(dermis_imgui_backends STATIC
        ${imgui_backend_dir}/imgui_impl_glfw.cpp ${imgui_backend_dir}/imgui_impl_opengl3.cpp)
    target_include_directories(dermis_imgui_backends PUBLIC /usr/include/imgui/backends)
    target_link_libraries(dermis_imgui_backends PUBLIC PkgConfig::IMGUI glfw)
endif()
# The default scenes (scenes/head.json, and scenes/procedural.json when the head's assets
# are not found) are compiled in, so `dermis render` works from any folder.
file(READ "${PROJECT_SOURCE_DIR}/scenes/head.json" DERMIS_HEAD_SCENE_JSON)
file(READ "${PROJECT_SOURCE_DIR}/scenes/procedural.json" DERMIS_PROCEDURAL_SCENE_JSON)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/scenes/head.json"
             "${PROJECT_SOURCE_DIR}/scenes/procedural.json")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/generated/DefaultScenes.h.tmp"
    "#pragma once\n// Generated from scenes/head.json and scenes/procedural.json at configure time.\n"
    "inline constexpr const char* kHeadSceneJson = R\"dermis_scene(${DERMIS_HEAD_SCENE_JSON})dermis_scene\";\n"
    "inline constexpr const char* kProceduralSceneJson = R\"dermis_scene(${DERMIS_PROCEDURAL_SCENE_JSON})dermis_scene\";\n")
file(COPY_FILE "${CMAKE_CURRENT_BINARY_DIR}/generated/DefaultScenes.h.tmp"
     "${CMAKE_CURRENT_BINARY_DIR}/generated/DefaultScenes.h" ONLY_IF_DIFFERENT)
if(DERMIS_BUILD_VIEWER)
    # The viewer's UI (src/app/viewer/): ImGui panels over the renderer, only with GLFW.
    file(GLOB_RECURSE viewer_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/app/viewer/*.cpp")
    list(APPEND app_sources ${viewer_sources})
endif()
add_executable(dermis ${app_sources})
target_include_directories(dermis PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_compile_definitions(dermis PRIVATE DERMIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(dermis PRIVATE dermis_core dermis_platform CLI11::CLI11 dermis_warnings)
if(DERMIS_BUILD_VIEWER)
    target_link_libraries(dermis PRIVATE dermis_imgui_backends)
    target_compile_definitions(dermis PRIVATE DERMIS_HAVE_VIEWER=1)
endif()
set_target_properties(dermis PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")

# cmake --install: the libraries, their headers (include/dermis/core/...), the shared
# limits header, and a package config so applications can find_package(dermis).
include(CMakePackageConfigHelpers)
install(TARGETS dermis_physics dermis_io dermis_scene dermis_bake dermis_gl dermis_render dermis_core
                dermis_platform dermis_warnings dermis_sanitizers
        EXPORT dermisTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/dermis)
install(DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/core" "${CMAKE_CURRENT_SOURCE_DIR}/platform"
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/dermis FILES_MATCHING PATTERN "*.h")
install(FILES "${PROJECT_SOURCE_DIR}/shaders/common/limits.h"
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/dermis/shaders/common)
install(TARGETS dermis RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT dermisTargets NAMESPACE dermis:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dermis)
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/dermisConfig.cmake.in"
    "${PROJECT_BINARY_DIR}/dermisConfig.cmake" INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dermis)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/dermisConfigVersion.cmake"
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/dermisConfig.cmake" "${PROJECT_BINARY_DIR}/dermisConfigVersion.cmake"
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dermis)
