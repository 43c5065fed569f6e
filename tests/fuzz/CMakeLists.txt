# libFuzzer targets for every reader of outside data (docs/architecture.md §Tests,
# "Fuzzing"); run them with scripts/fuzz. Added by the top CMakeLists when DERMIS_FUZZ is
# ON, which needs clang and is meant for a build of its own with DERMIS_SANITIZE=ON:
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14 \
#         -DDERMIS_FUZZ=ON -DDERMIS_SANITIZE=ON -DDERMIS_BUILD_TESTS=OFF -DDERMIS_BUILD_VIEWER=OFF
# Each target is tests/fuzz/Fuzz<Name>.cpp → build-fuzz/fuzz/fuzz_<name>; seeds are in
# tests/fuzz/corpus/<name>/.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DERMIS_FUZZ needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14 "
                        "-DCMAKE_C_COMPILER=clang-14; the compiler is ${CMAKE_CXX_COMPILER_ID}")
endif()
if(NOT DERMIS_SANITIZE)
    message(WARNING "DERMIS_FUZZ without DERMIS_SANITIZE: the libraries are not built with "
                    "AddressSanitizer/UBSan, so memory errors inside them go unseen")
endif()

# Coverage instrumentation for the libraries the targets exercise (the targets themselves
# get -fsanitize=fuzzer, which also links libFuzzer's main).
foreach(lib dermis_base dermis_physics dermis_asset dermis_io dermis_scene dermis_tools)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

set(dermis_fuzz_targets)
function(dermis_fuzz_target name source)
    add_executable(fuzz_${name} ${source} ${ARGN})
    target_include_directories(fuzz_${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
    target_link_libraries(fuzz_${name} PRIVATE dermis_tools dermis_scene dermis_io dermis_physics
                          nlohmann_json::nlohmann_json dermis_sanitizers)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined
                           -fno-omit-frame-pointer)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                          "${PROJECT_BINARY_DIR}/fuzz")
    set(dermis_fuzz_targets ${dermis_fuzz_targets} fuzz_${name} PARENT_SCOPE)
endfunction()

dermis_fuzz_target(scene FuzzScene.cpp)
dermis_fuzz_target(gltf FuzzGltf.cpp)
dermis_fuzz_target(glb FuzzGlb.cpp)
dermis_fuzz_target(obj FuzzObj.cpp)
dermis_fuzz_target(image8 FuzzImage8.cpp)
dermis_fuzz_target(imagef FuzzImageF.cpp)
dermis_fuzz_target(fitparams FuzzFitParams.cpp)

# `cmake --build build-fuzz --target dermis_fuzz` builds the targets and nothing else.
add_custom_target(dermis_fuzz DEPENDS ${dermis_fuzz_targets})
