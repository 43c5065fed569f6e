find_package(GTest REQUIRED)
include(GoogleTest)

# Each folder is one executable with one CTest label (docs/architecture.md §Tests):
#   unit   no GL context         gpu   EGL on llvmpipe vs CPU references
#   golden scene → image → diff  cli   the dermis executable's exit codes and messages
set(DERMIS_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
# A suite is tests/<folder>/**/*.cpp (tests/unit/<area>, tests/gpu/{gl,passes,frame}, ...),
# one executable, dermis_<folder>_tests (dermis_<EXECUTABLE>_tests if given); `libs` are the
# libraries it needs, so a unit suite for physics builds without GL.
function(dermis_test_suite name label)
    cmake_parse_arguments(PARSE_ARGV 2 suite "" "EXECUTABLE" "")
    set(libs ${suite_UNPARSED_ARGUMENTS})
    if(NOT libs)
        set(libs dermis_core dermis_platform)
    endif()
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp")
    if(NOT sources)
        return()
    endif()
    string(REPLACE "/" "_" name "${name}")
    if(suite_EXECUTABLE)
        set(name "${suite_EXECUTABLE}")
    endif()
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

# unit/<layer> mirrors src/core/<layer> (and src/tools): each suite links its library alone.
dermis_test_suite(unit/physics unit dermis_physics)
# MikkTSpace and the rig are checked on meshes the glTF reader loads (dermis_io).
dermis_test_suite(unit/asset unit dermis_asset dermis_io)
dermis_test_suite(unit/io unit dermis_io)
# Image metrics (FLIP, SSIM, relMSE) on images made in the test.
dermis_test_suite(unit/metrics unit dermis_metrics)
# The reference transport against exact radiative transfer (Chandrasekhar's H-function);
# the shipped meshes (loaded by dermis_io) as closed boundaries.
dermis_test_suite(unit/reference unit dermis_reference dermis_io)
dermis_test_suite(unit/scene unit dermis_scene)
# The renderer's CPU side (the frame plan): pure functions, no GL context.
dermis_test_suite(unit/render unit dermis_render)
dermis_test_suite(unit/bake unit dermis_bake dermis_io)
# The subcommands' CPU side: the gallery's rows, measures and page, the viewer's camera
# moves and script parsing.
dermis_test_suite(unit/tools unit dermis_tools)
# Hostile input, one file per reader of outside data (files, meshes, images, scenes, the
# `fit` parameters): the hand-made inputs with the message each must give, and the fuzz
# targets' corpus and regression inputs. Label unit (no GL); named dermis_unit_hostile_tests
# so scripts/test-sanitize, which builds the dermis_unit_*_tests targets, runs it.
dermis_test_suite(hostile unit EXECUTABLE unit_hostile dermis_io dermis_scene dermis_tools)
# gl/ the GL layer; passes/ one file per pass against its CPU reference; frame/ whole
# frames: invalidation, culling, deformation, setScene, the colour contract, GL hygiene.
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

# Every shell command of the docs' ```sh blocks (and complete inline ones), run shrunk (small sizes, 2 frames) in a
# scratch copy of the checkout, so a doc command that stopped working fails (label "cli",
# scripts/run-doc-commands --help has the rules); about 2 min on 2 cores, skipped (77)
# without the head's assets. Its `dermis view` lines run under xvfb-run -a, hence the lock.
# Not in the sanitizer build (scripts/test-sanitize runs label cli): there it would double
# the time for commands the cli suite already covers; the self-test still runs.
if(NOT DERMIS_SANITIZE)
    set(doc_commands_args --dermis "$<TARGET_FILE:dermis>" --build-dir "${PROJECT_BINARY_DIR}")
    if(NOT DERMIS_BUILD_VIEWER)
        list(APPEND doc_commands_args --no-viewer)
    endif()
    add_test(NAME DocCommandsRun
             COMMAND "${PROJECT_SOURCE_DIR}/scripts/run-doc-commands" ${doc_commands_args})
    set_tests_properties(DocCommandsRun PROPERTIES LABELS cli TIMEOUT 600 RESOURCE_LOCK xvfb
                         SKIP_RETURN_CODE 77)
endif()
# ... and that it can fail: a made-up page with good and bad commands (no assets needed).
add_test(NAME DocCommandsSelfTest
         COMMAND "${PROJECT_SOURCE_DIR}/scripts/run-doc-commands" --self-test
                 --dermis "$<TARGET_FILE:dermis>")
set_tests_properties(DocCommandsSelfTest PROPERTIES LABELS cli TIMEOUT 120)

# Every public header compiles on its own (src/CMakeLists.txt, dermis_header_check).
add_test(NAME PublicHeadersCompileOnTheirOwn
         COMMAND "${CMAKE_COMMAND}" --build "${PROJECT_BINARY_DIR}" --target dermis_header_check)
set_tests_properties(PublicHeadersCompileOnTheirOwn PROPERTIES LABELS unit TIMEOUT 900)

# The installed package: cmake --install, then examples/embed built against it with
# find_package(dermis) and run (label "embed").
add_test(NAME EmbedExampleBuildsAgainstInstalledPackage
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/embed/run-embed-example.sh" "${PROJECT_BINARY_DIR}" "${PROJECT_SOURCE_DIR}")
set_tests_properties(EmbedExampleBuildsAgainstInstalledPackage PROPERTIES LABELS embed TIMEOUT 900)
