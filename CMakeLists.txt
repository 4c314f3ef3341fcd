cmake_minimum_required(VERSION 3.18)
project(tinydem LANGUAGES CXX)
# A static library's files compile without waiting for the libraries it
# links to: the step's long files (solver/fast/step_family_*.cpp) then
# share the cores with the rest of the build.
set(CMAKE_OPTIMIZE_DEPENDENCIES ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TINYDEM_PORTABLE "Build without -march=native" OFF)
option(TINYDEM_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)

add_compile_options(-Wall -Wextra)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-O3)
  if(NOT TINYDEM_PORTABLE)
    add_compile_options(-march=native)
  endif()
endif()
# Bitwise reproducibility: no contraction into FMA that could differ between
# instantiations, no fast-math reassociation.
add_compile_options(-ffp-contract=off)
if(TINYDEM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

option(TINYDEM_TESTS "Build the tests" ON)
if(TINYDEM_TESTS)
  include(CTest)
endif()

find_package(OpenMP REQUIRED)
find_package(Threads REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 CONFIG REQUIRED)  # Debian: /usr/share/cmake/CLI11, header-only

# solver/: the model; solver/fast/: the speed machinery (see solver/README.md).
file(GLOB SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/solver/*.cpp ${CMAKE_SOURCE_DIR}/solver/fast/*.cpp)
add_library(tinydem_solver STATIC ${SOLVER_SOURCES})
target_include_directories(tinydem_solver PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tinydem_solver PUBLIC OpenMP::OpenMP_CXX)
# So that the batched contact kernel vectorises: sqrt without the errno
# check, and selects between values computed either way (a division may be
# evaluated for a lane that does not use it). Neither changes a result: the
# solver reads neither errno nor the floating-point exception flags.
target_compile_options(tinydem_solver PRIVATE -fno-math-errno -fno-trapping-math)

# render/: offscreen frames with OSMesa (never libGL), GLM, stb. Reads solver state only.
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/render/*.cpp)
add_library(tinydem_render STATIC ${RENDER_SOURCES})
target_include_directories(tinydem_render PUBLIC ${CMAKE_SOURCE_DIR} PRIVATE ${STB_INCLUDE_DIR})
target_compile_definitions(tinydem_render PUBLIC GL_GLEXT_PROTOTYPES)
target_link_libraries(tinydem_render PUBLIC tinydem_solver ${OSMESA_LIBRARY} Threads::Threads)

# scenes/: in layers, one folder per concern (scenes/README.md): files, mesh,
# builders, scene_file, run, output, study, cli; the built-in scene files in
# scenes/builtin/.
file(GLOB SCENES_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenes/*/*.cpp)
list(FILTER SCENES_SOURCES EXCLUDE REGEX ".*/scenes/(cli/[^/]*|mesh/check)\\.cpp$")
# CGAL (header-only) only in scenes/mesh/check.cpp: its target adds -frounding-math
# and its headers compile slowly, so it is a library of its own, linked privately.
find_package(CGAL REQUIRED)
add_library(tinydem_mesh_check STATIC ${CMAKE_SOURCE_DIR}/scenes/mesh/check.cpp)
target_link_libraries(tinydem_mesh_check PUBLIC tinydem_solver PRIVATE CGAL::CGAL)
add_library(tinydem_scenes STATIC ${SCENES_SOURCES})
target_link_libraries(tinydem_scenes PUBLIC tinydem_render tinydem_solver tinydem_mesh_check tomlplusplus::tomlplusplus)
target_compile_definitions(tinydem_scenes PUBLIC TINYDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The command line (scenes/cli/), the top layer, parses its arguments with
# CLI11; its commands.hpp does not include it, so nothing else needs it.
# CLI11 is header-only and its headers are most of each command's compile
# time: they are parsed once, into a precompiled header.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenes/cli/*.cpp)
list(FILTER CLI_SOURCES EXCLUDE REGEX ".*/scenes/cli/main\\.cpp$")
add_library(tinydem_cli STATIC ${CLI_SOURCES})
target_link_libraries(tinydem_cli PUBLIC tinydem_scenes PRIVATE CLI11::CLI11)
target_precompile_headers(tinydem_cli PRIVATE <CLI/CLI.hpp>)

add_executable(tinydem ${CMAKE_SOURCE_DIR}/scenes/cli/main.cpp)
target_link_libraries(tinydem PRIVATE tinydem_cli CLI11::CLI11)

# tests/ (CTest is included near the top: CGAL's package would otherwise
# define BUILD_TESTING OFF on a fresh configure, and ctest finds no tests)
if(TINYDEM_TESTS)
  find_package(Catch2 REQUIRED)
  include(Catch)
  file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp ${CMAKE_SOURCE_DIR}/tests/stability/*.cpp ${CMAKE_SOURCE_DIR}/tests/course/*.cpp)
  add_executable(tinydem_tests ${TEST_SOURCES})
  target_link_libraries(tinydem_tests PRIVATE tinydem_cli Catch2::Catch2)
  # The test code itself is not what a test times or measures (the
  # libraries keep their flags): -O1 compiles it in two thirds of the time
  # of -O3. Without FMA contraction or fast-math, no level changes a
  # floating-point result.
  if(CMAKE_BUILD_TYPE STREQUAL "Release")
    target_compile_options(tinydem_tests PRIVATE -O1)
  endif()
  target_compile_definitions(tinydem_tests PRIVATE TINYDEM_BINARY="$<TARGET_FILE:tinydem>")
  # Catch2's single header, parsed once for every test file instead of once
  # each (tests/main.cpp, which defines CATCH_CONFIG_MAIN before it, apart).
  target_precompile_headers(tinydem_tests PRIVATE <catch2/catch.hpp>)
  set_source_files_properties(${CMAKE_SOURCE_DIR}/tests/main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
  add_dependencies(tinydem_tests tinydem)
  catch_discover_tests(tinydem_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  # The figures quoted in the docs (scripts/doc_figures.sh --check): the tables
  # of docs/accuracy.md against docs/accuracy/*.csv (no runs), and the quick
  # scenes' figures in docs/scenes.md against this build's runs (35 s of CPU;
  # named "scene ..." so that the sanitizer build, which skips the scene runs,
  # skips it too). CMP0110: names with spaces and colons (CMake 3.19 on).
  if(POLICY CMP0110)
    cmake_policy(SET CMP0110 NEW)
  endif()
  add_test(NAME "docs: the tables of docs/accuracy.md match docs/accuracy/*.csv"
    COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/doc_figures.sh --check --only accuracy)
  add_test(NAME "scene quick forms: the figures of docs/scenes.md"
    COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/doc_figures.sh --check --only scenes --tinydem $<TARGET_FILE:tinydem>)
endif()

# bench/: one executable per bench_*.cpp
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/bench_*.cpp)
foreach(src ${BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE tinydem_solver)
endforeach()
if(TARGET bench_render)
  target_link_libraries(bench_render PRIVATE tinydem_render)
endif()

# --- fuzz targets (begin) ---
# libFuzzer targets for the readers (tests/fuzz/fuzz_*.cpp), Clang only:
#   CXX=clang++ cmake -S . -B build-fuzz -DTINYDEM_FUZZ=ON -DTINYDEM_TESTS=OFF
# (scripts/fuzz.sh does this and runs them). Every target above is compiled
# with -fsanitize=address,undefined, and the libraries that hold the readers
# (tinydem_scenes, tinydem_mesh_check) with the fuzzer's coverage
# instrumentation too (-fsanitize=fuzzer-no-link): the others gave it no
# guidance and cost a tenth of the build and of the tests' run. The fuzz
# executables link with -fsanitize=fuzzer,address,undefined. UBSan reports
# abort, so that the fuzzer counts them as findings. Line tables (-g1) are
# what the sanitizers' stack traces need.
option(TINYDEM_FUZZ "Build the libFuzzer targets in tests/fuzz (needs Clang)" OFF)
if(TINYDEM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TINYDEM_FUZZ=ON needs Clang: configure with CXX=clang++ (compiler here: ${CMAKE_CXX_COMPILER_ID})")
  endif()
  set(TINYDEM_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g1)
  get_property(tinydem_fuzz_existing DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t ${tinydem_fuzz_existing})
    get_target_property(tinydem_fuzz_type ${t} TYPE)
    if(tinydem_fuzz_type MATCHES "^(STATIC_LIBRARY|SHARED_LIBRARY|OBJECT_LIBRARY|EXECUTABLE)$")
      target_compile_options(${t} PRIVATE ${TINYDEM_FUZZ_FLAGS})
    endif()
    if(t MATCHES "^tinydem_(scenes|mesh_check)$")
      target_compile_options(${t} PRIVATE -fsanitize=fuzzer-no-link)
    endif()
    if(tinydem_fuzz_type STREQUAL "EXECUTABLE")
      target_link_options(${t} PRIVATE -fsanitize=address,undefined)
    endif()
  endforeach()
  file(GLOB TINYDEM_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/fuzz/fuzz_*.cpp)
  foreach(src ${TINYDEM_FUZZ_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE tinydem_scenes)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
                                           -fno-omit-frame-pointer -g1)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
endif()
# --- fuzz targets (end) ---
