find_package(GTest REQUIRED)
include(GoogleTest)

# Each folder is one executable with one CTest label (docs/architecture.md §Tests):
#   unit   no GL context         gpu   EGL on llvmpipe vs CPU references
#   golden scene → image → diff  cli   the dermis executable's exit codes and messages
set(DERMIS_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
# A suite is tests/<label>/<area>/*.cpp (or tests/<label>/*.cpp); `libs` are the
# libraries it needs, so a unit suite for physics builds without GL.
function(dermis_test_suite name label)
    set(libs ${ARGN})
    if(NOT libs)
        set(libs dermis_core dermis_platform)
    endif()
    file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp")
    if(NOT sources)
        return()
    endif()
    string(REPLACE "/" "_" name "${name}")
    add_executable(dermis_${name}_tests ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/TestSupport.cpp)
    target_include_directories(dermis_${name}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(dermis_${name}_tests PRIVATE ${libs} GTest::gtest_main
                          dermis_warnings)
    target_compile_definitions(dermis_${name}_tests PRIVATE
        DERMIS_TEST_DATA_DIR="${DERMIS_TEST_DATA_DIR}"
        DERMIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        DERMIS_BINARY_DIR="${PROJECT_BINARY_DIR}"
        DERMIS_EXECUTABLE="$<TARGET_FILE:dermis>")
    if(name STREQUAL "cli" OR name STREQUAL "golden")
        add_dependencies(dermis_${name}_tests dermis)
    endif()
    # NO_PRETTY_VALUES: parameterised tests are listed by their names (name generators
    # below each INSTANTIATE_TEST_SUITE_P), not by a byte dump of the parameter.
    gtest_discover_tests(dermis_${name}_tests NO_PRETTY_VALUES
        PROPERTIES LABELS ${label} TIMEOUT 600
        DISCOVERY_TIMEOUT 60)
endfunction()

dermis_test_suite(unit/physics unit dermis_physics)
dermis_test_suite(unit/io unit dermis_io)
# FuzzRegression.FitParamsInputsParseOrThrowError runs the `fit --params` parser, which
# lives with the executable's sources (as the fuzz target builds it, tests/fuzz).
target_sources(dermis_unit_io_tests PRIVATE "${PROJECT_SOURCE_DIR}/src/app/FitParams.cpp")
target_include_directories(dermis_unit_io_tests PRIVATE "${PROJECT_SOURCE_DIR}/src")
dermis_test_suite(unit/scene unit dermis_scene)
dermis_test_suite(unit/bake unit dermis_bake)
# The viewer's window-free parts (camera moves, script parsing) live with the executable.
dermis_test_suite(unit/viewer unit dermis_scene)
target_sources(dermis_unit_viewer_tests PRIVATE "${PROJECT_SOURCE_DIR}/src/app/viewer/OrbitCamera.cpp"
               "${PROJECT_SOURCE_DIR}/src/app/viewer/ViewerScript.cpp")
target_include_directories(dermis_unit_viewer_tests PRIVATE "${PROJECT_SOURCE_DIR}/src")
# The gallery's rows, measures and page (app/Gallery.h) are pure C++ in the executable's
# sources; they need the scene library to check that every panel's --set parses.
dermis_test_suite(unit/app unit dermis_scene dermis_io)
target_sources(dermis_unit_app_tests PRIVATE "${PROJECT_SOURCE_DIR}/src/app/Gallery.cpp"
                                             "${PROJECT_SOURCE_DIR}/src/app/PixelFont.cpp")
target_include_directories(dermis_unit_app_tests PRIVATE "${PROJECT_SOURCE_DIR}/src")
dermis_test_suite(gpu gpu)
dermis_test_suite(golden golden)
dermis_test_suite(cli cli)

# The viewer in a real window (label "viewer"): each test runs `dermis view --script`
# under xvfb-run (scripts/setup installs xvfb), one at a time (RESOURCE_LOCK: xvfb-run -a
# picks a display number by looking, so two at once could pick the same one).
if(DERMIS_BUILD_VIEWER)
    add_executable(dermis_viewer_tests ${CMAKE_CURRENT_SOURCE_DIR}/viewer/ViewerTest.cpp
                   ${CMAKE_CURRENT_SOURCE_DIR}/support/TestSupport.cpp)
    target_include_directories(dermis_viewer_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(dermis_viewer_tests PRIVATE dermis_core dermis_platform GTest::gtest_main
                          dermis_warnings)
    target_compile_definitions(dermis_viewer_tests PRIVATE
        DERMIS_TEST_DATA_DIR="${DERMIS_TEST_DATA_DIR}"
        DERMIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        DERMIS_BINARY_DIR="${PROJECT_BINARY_DIR}"
        DERMIS_EXECUTABLE="$<TARGET_FILE:dermis>")
    add_dependencies(dermis_viewer_tests dermis)
    gtest_discover_tests(dermis_viewer_tests
        PROPERTIES LABELS viewer TIMEOUT 600 RESOURCE_LOCK xvfb
        DISCOVERY_TIMEOUT 60)
endif()

# The installed package: cmake --install, then examples/embed built against it with
# find_package(dermis) and run (label "embed").
add_test(NAME EmbedExampleBuildsAgainstInstalledPackage
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/embed/run-embed-example.sh" "${PROJECT_BINARY_DIR}" "${PROJECT_SOURCE_DIR}")
set_tests_properties(EmbedExampleBuildsAgainstInstalledPackage PROPERTIES LABELS embed TIMEOUT 900)
