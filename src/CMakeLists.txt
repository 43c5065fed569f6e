# dermis is a stack of small libraries, each built only on the ones below it (see
# docs/architecture.md for the diagram):
#   base      errors and asserts, file access and its size limits, message text, bounded JSON
#   physics   profiles, fitting, BRDF, LUTs, blur kernels, sRGB curves (pure C++, no files)
#   asset     CPU data the loaders make and the renderer uploads: images, meshes, rigs and
#             animation sampling, tangents (MikkTSpace), procedural meshes
#   io        one reader per format: image/ (stb, Radiance, EXR), mesh/ (glTF, OBJ, checks)
#   scene     scene files: the key table, parsing, validation, --set, asset search, views
#   bake      offline maps (ambient occlusion with Embree)
#   gl        RAII wrappers over OpenGL 4.5 DSA objects, shader library (libepoxy)
#   render    the renderer: resources/ (upload, targets, uniforms), passes/, the frame
#   platform  EGL headless and GLFW window contexts
#   tools     the CPU side of the subcommands: fitting parameters and plots, the gallery,
#             the viewer's window-free parts
#   app       the dermis executable: commands/ (one file per subcommand) and viewer/
# Each library is one folder with its own include root: its public headers live in
# <folder>/include/dermis/<name>/ and are included as "dermis/<name>/X.h"; the rest of its
# headers are private (included relative to <folder>). A target sees only the include roots
# of the targets it links, so an include of a higher layer does not compile.
set(dermis_generated_include "${CMAKE_CURRENT_BINARY_DIR}/include")
# shaders/common/limits.h is shared by GLSL and C++; C++ includes it as
# "dermis/shaders/limits.h" from a copy in the build tree (re-copied when it changes).
configure_file("${PROJECT_SOURCE_DIR}/shaders/common/limits.h"
               "${dermis_generated_include}/dermis/shaders/limits.h" COPYONLY)
add_library(dermis_shader_limits INTERFACE)
set_target_properties(dermis_shader_limits PROPERTIES EXPORT_NAME shader_limits)
target_include_directories(dermis_shader_limits INTERFACE
    "$<BUILD_INTERFACE:${dermis_generated_include}>" "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")

set(dermis_libraries)
# dermis_library(NAME FOLDER): the static library dermis_NAME (alias dermis::NAME) from
# every .cpp under FOLDER, with FOLDER/include as its public include root.
function(dermis_library name folder)
    set(dir "${CMAKE_CURRENT_SOURCE_DIR}/${folder}")
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${dir}/*.cpp")
    add_library(dermis_${name} STATIC ${sources})
    add_library(dermis::${name} ALIAS dermis_${name})
    set_target_properties(dermis_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON
                          DERMIS_FOLDER "${folder}")
    target_include_directories(dermis_${name}
        PUBLIC "$<BUILD_INTERFACE:${dir}/include>" "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>"
        PRIVATE "${dir}")
    target_link_libraries(dermis_${name} PUBLIC glm::glm fmt::fmt dermis_sanitizers
                          PRIVATE dermis_warnings)
    target_compile_definitions(dermis_${name} PUBLIC DERMIS_VERSION="${PROJECT_VERSION}")
    set(dermis_libraries ${dermis_libraries} dermis_${name} PARENT_SCOPE)
endfunction()

dermis_library(base core/base)
target_link_libraries(dermis_base PUBLIC nlohmann_json::nlohmann_json)

dermis_library(physics core/physics)
target_link_libraries(dermis_physics PUBLIC dermis_base)

dermis_library(asset core/asset)
target_link_libraries(dermis_asset PUBLIC dermis_physics dermis_base dermis_shader_limits)

dermis_library(io core/io)
target_link_libraries(dermis_io PUBLIC dermis_asset dermis_base
    PRIVATE tinygltf tinyobjloader::tinyobjloader tinyexr::tinyexr PkgConfig::STB)

dermis_library(metrics core/metrics)
target_link_libraries(dermis_metrics PUBLIC dermis_asset dermis_base)

# The reference renderer: its transport (media, boundaries, random walks, exact solutions,
# profile probes) and the path tracer of a scene (dermis reference).
dermis_library(reference core/reference)
target_link_libraries(dermis_reference PUBLIC dermis_scene dermis_raycast dermis_asset dermis_physics
                      dermis_base PRIVATE Threads::Threads)

dermis_library(scene core/scene)
target_link_libraries(dermis_scene PUBLIC dermis_io dermis_asset dermis_physics dermis_base
                      dermis_shader_limits nlohmann_json::nlohmann_json)

# Embree behind one class: a triangle list's BVH and its closest hits.
dermis_library(raycast core/raycast)
target_link_libraries(dermis_raycast PUBLIC dermis_base PRIVATE embree)

dermis_library(bake core/bake)
target_link_libraries(dermis_bake PUBLIC dermis_asset dermis_raycast dermis_base
    PRIVATE embree Threads::Threads)

dermis_library(gl core/gl)
target_link_libraries(dermis_gl PUBLIC dermis_base PkgConfig::EPOXY)
dermis_embed_shaders(dermis_gl "${PROJECT_SOURCE_DIR}/shaders")

dermis_library(render core/render)
target_link_libraries(dermis_render PUBLIC dermis_gl dermis_scene dermis_io dermis_asset
                      dermis_physics dermis_base dermis_shader_limits PRIVATE Threads::Threads)

# dermis::core: the renderer and everything below it, for applications that embed dermis.
add_library(dermis_core INTERFACE)
add_library(dermis::core ALIAS dermis_core)
set_target_properties(dermis_core PROPERTIES EXPORT_NAME core)
target_link_libraries(dermis_core INTERFACE dermis_render dermis_gl dermis_scene dermis_bake
                      dermis_io dermis_asset dermis_physics dermis_base)

# dermis::platform: EGL headless and GLFW window contexts.
dermis_library(platform platform)
if(NOT DERMIS_BUILD_VIEWER)
    get_target_property(platform_sources dermis_platform SOURCES)
    list(FILTER platform_sources EXCLUDE REGEX "Glfw")
    set_property(TARGET dermis_platform PROPERTY SOURCES ${platform_sources})
endif()
target_link_libraries(dermis_platform PUBLIC dermis_gl dermis_base PkgConfig::EGL)
if(DERMIS_BUILD_VIEWER)
    target_link_libraries(dermis_platform PUBLIC glfw)
    target_compile_definitions(dermis_platform PUBLIC DERMIS_HAVE_GLFW=1)
endif()

# dermis::tools: the subcommands' CPU side (not installed: the executable's own library).
dermis_library(tools tools)
target_link_libraries(dermis_tools PUBLIC dermis_scene dermis_io dermis_asset dermis_physics
                      dermis_base nlohmann_json::nlohmann_json)
list(REMOVE_ITEM dermis_libraries dermis_tools)

# The dermis executable: main.cpp, commands/ (one file per subcommand), viewer/.
file(GLOB app_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/app/commands/*.cpp")
if(DERMIS_BUILD_VIEWER)
    set(imgui_backend_dir /usr/share/doc/libimgui-dev/examples/backends)
    add_library(dermis_imgui_backends STATIC
        ${imgui_backend_dir}/imgui_impl_glfw.cpp ${imgui_backend_dir}/imgui_impl_opengl3.cpp)
    target_include_directories(dermis_imgui_backends PUBLIC /usr/include/imgui/backends)
    target_link_libraries(dermis_imgui_backends PUBLIC PkgConfig::IMGUI glfw)
    # The viewer's UI (app/viewer/): ImGui panels over the renderer, only with GLFW.
    file(GLOB_RECURSE viewer_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/app/viewer/*.cpp")
    list(APPEND app_sources ${viewer_sources})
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
add_executable(dermis ${app_sources})
target_include_directories(dermis PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/app"
                           "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_compile_definitions(dermis PRIVATE DERMIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(dermis PRIVATE dermis_tools dermis_metrics dermis_reference dermis_core dermis_platform CLI11::CLI11
                      dermis_warnings)
if(DERMIS_BUILD_VIEWER)
    target_link_libraries(dermis PRIVATE dermis_imgui_backends)
    target_compile_definitions(dermis PRIVATE DERMIS_HAVE_VIEWER=1)
endif()
set_target_properties(dermis PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")

# Every public header compiles on its own (tests/CMakeLists.txt runs this target).
function(dermis_header_check)
    set(sources)
    foreach(lib IN LISTS ARGN)
        string(REPLACE "dermis_" "" name ${lib})
        if(name STREQUAL "platform" OR name STREQUAL "tools")
            set(dir "${CMAKE_CURRENT_SOURCE_DIR}/${name}/include")
        else()
            set(dir "${CMAKE_CURRENT_SOURCE_DIR}/core/${name}/include")
        endif()
        file(GLOB_RECURSE headers CONFIGURE_DEPENDS RELATIVE "${dir}" "${dir}/*.h")
        foreach(h IN LISTS headers)
            string(MAKE_C_IDENTIFIER "${h}" id)
            set(tu "${CMAKE_CURRENT_BINARY_DIR}/header-check/${id}.cpp")
            file(CONFIGURE OUTPUT "${tu}" CONTENT "#include \"${h}\"  // compiles on its own\n")
            list(APPEND sources "${tu}")
        endforeach()
    endforeach()
    add_library(dermis_header_check OBJECT EXCLUDE_FROM_ALL ${sources})
    target_link_libraries(dermis_header_check PRIVATE ${ARGN} dermis_warnings)
endfunction()
dermis_header_check(${dermis_libraries} dermis_tools)

# cmake --install: the libraries, their public headers (include/dermis/<name>/...), the
# shared limits header, and a package config so applications can find_package(dermis).
include(CMakePackageConfigHelpers)
install(TARGETS ${dermis_libraries} dermis_core dermis_shader_limits dermis_warnings dermis_sanitizers
        EXPORT dermisTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(lib IN LISTS dermis_libraries)
    # The folder dermis_library was given, so a new library's headers install without a
    # second list to keep in step.
    get_target_property(folder ${lib} DERMIS_FOLDER)
    install(DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/include/" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(FILES "${dermis_generated_include}/dermis/shaders/limits.h"
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/dermis/shaders)
install(TARGETS dermis RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT dermisTargets NAMESPACE dermis:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dermis)
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/dermisConfig.cmake.in"
    "${PROJECT_BINARY_DIR}/dermisConfig.cmake" INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dermis)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/dermisConfigVersion.cmake"
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/dermisConfig.cmake" "${PROJECT_BINARY_DIR}/dermisConfigVersion.cmake"
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dermis)
