# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.22)
project(sast VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # Paths below the source tree hashed relative to it, the build directory not at all: the build
  # trees of one checkout (build/, build-minimal/) then share what they compile alike, and so do
  # checkouts at other paths (worktrees, a CI clone). scripts/test's minimal configuration so
  # compiles only its few files of its own (it was 3-4 min of a cold CI run).
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
                                  CCACHE_NOHASHDIR=1 ${CCACHE_PROGRAM})
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# The default build is complete; these switch off the parts that need more than the library's
# own dependencies (docs/architecture.md).
option(SAST_WITH_VIEWER "Bundle the HTML replay's viewer (web/: needs Node.js and web/node_modules)" ON)
option(SAST_BUILD_BENCHMARKS "Build the Google Benchmark programs of bench/" ON)
option(SAST_BROWSER_TESTS "Test the HTML replay in headless Chromium (needs /usr/bin/chromium)" ON)
# The Python module `sast` (python/: pybind11, Debian's pybind11-dev), on by default where found;
# for Debian's python3 (scripts/deps installs its pytest), not another one found first on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python of the module and its tests")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
option(SAST_WITH_PYTHON "Build the Python module sast (python/: needs pybind11-dev)" ${pybind11_FOUND})
# With BUILD_TESTING: the GoogleTest programs of tests/. OFF keeps the tests that are not C++
# (Python, bench/plot, browser), which run this tree's module and `sast`: scripts/test's full
# run configures build/ so and runs the C++ suite in the sanitized tree (scripts/sanitize).
option(SAST_CXX_TESTS "Build and register the C++ tests (GoogleTest)" ON)

# The project's warnings, on every target of its own: -Wall -Wextra, and with SAST_WERROR -Werror
# too. On in scripts/test and scripts/sanitize, so that CI fails on a warning; off by default,
# so that a compiler newer than CI's, with warnings of its own, still builds a user's copy.
option(SAST_WERROR "Treat compiler warnings as errors (-Werror)" OFF)
set(SAST_WARNINGS -Wall -Wextra)
if(SAST_WERROR)
  list(APPEND SAST_WARNINGS -Werror)
endif()
if(SAST_WERROR AND SAST_SANITIZE)
  # At -O1 with ASan, GCC 12 reports maybe-uninitialized inside libstdc++'s own <regex> and
  # <functional> (robot_urdf.cpp's std::regex: a false positive of the sanitizer's inlining,
  # not seen at -O2); it stays a warning there, every other warning an error.
  list(APPEND SAST_WARNINGS -Wno-error=maybe-uninitialized)
endif()

# AddressSanitizer + UndefinedBehaviorSanitizer (GCC) for every target of the tree, and their
# runtime options and suppressions (tests/sanitize/) for every test: scripts/sanitize.
option(SAST_SANITIZE "Build with ASan + UBSan and run the tests under them" OFF)
if(SAST_SANITIZE)
  # -O1 -g1 after the build type's -O2 -g: GCC's line tables without the rest of the debug
  # information, which is all a report's stack trace needs (function, file, line), and about
  # half the compile time of -O2 -g (docs/journal/2026-12-18-sanitize.md).
  # -fsanitize-recover=alignment: UBSan honours suppressions only for checks it can recover
  # from, and tests/sanitize/ubsan.supp suppresses two alignment reports; an alignment report it
  # does not suppress still ends the program (halt_on_error, tests/sanitize/options.cpp).
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fsanitize-recover=alignment -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
  # EIGEN_MALLOC_ALREADY_ALIGNED=1: Eigen chooses its allocator by __SANITIZE_ADDRESS__ (Eigen/
  # src/Core/util/Memory.h): under ASan it stores an offset before every aligned block
  # (handmade_aligned_malloc/free), while Debian's DART and OMPL, built without ASan, use plain
  # malloc/free (glibc's 16-byte alignment suffices there). An Eigen block that DART allocates
  # and our code frees (or the reverse) is then freed with the wrong function: ASan reports a
  # heap-buffer-overflow in Eigen's aligned free (issue 15). Defining it keeps both sides on
  # malloc/free, exactly as in the ordinary build; it is true on glibc/x86-64.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  # The runtimes' options and suppressions, compiled into `sast` and the test programs.
  add_library(sast_sanitize_options OBJECT tests/sanitize/options.cpp)
  target_compile_definitions(sast_sanitize_options PRIVATE
    SAST_SANITIZE_DIR="${PROJECT_SOURCE_DIR}/tests/sanitize")
endif()

find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(DART 6.12 REQUIRED COMPONENTS utils-urdf collision-bullet collision-ode CONFIG)
find_package(ompl REQUIRED)
find_package(Threads REQUIRED)

# The library: one target per module under src/sast (sast::core, sast::sim, ...), and sast::sast
# linking them all.
add_subdirectory(src/sast)

# The thin command-line layer.
add_subdirectory(src/cli)

# The licence (BSD 3-Clause) with the installed package, where its documentation goes
# (share/doc/sast): with the README and the reference docs (docs/*.md; not the journal).
include(GNUInstallDirs)
file(GLOB reference_docs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES ${reference_docs} DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)

# Performance measurements (docs/simulator.md, docs/motion.md).
if(SAST_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The API reference, from the headers' /// comments: `cmake --build build --target sast_doc`
# writes build/doc/html/index.html (Doxygen, Debian package doxygen).
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(DOXYGEN_PROJECT_NAME "sast")
  set(DOXYGEN_PROJECT_BRIEF "Stable Arrangement Search Trees: the C++ library")
  set(DOXYGEN_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/doc)
  set(DOXYGEN_FILE_PATTERNS *.h)
  set(DOXYGEN_EXTRACT_ALL YES)
  set(DOXYGEN_EXCLUDE_SYMBOLS "*::detail" "*::@*")
  set(DOXYGEN_STRIP_FROM_PATH ${PROJECT_SOURCE_DIR}/src)
  set(DOXYGEN_STRIP_FROM_INC_PATH ${PROJECT_SOURCE_DIR}/src)
  set(DOXYGEN_GENERATE_LATEX NO)
  set(DOXYGEN_QUIET YES)
  set(DOXYGEN_WARN_IF_UNDOCUMENTED NO)
  set(DOXYGEN_USE_MDFILE_AS_MAINPAGE ${PROJECT_SOURCE_DIR}/docs/api.md)
  doxygen_add_docs(sast_doc ${PROJECT_SOURCE_DIR}/src/sast ${PROJECT_SOURCE_DIR}/docs/api.md
                   COMMENT "The API reference (build/doc/html/index.html)")
endif()

# libFuzzer targets of the loaders (scripts/fuzz: clang only).
option(SAST_FUZZ "Build the fuzz targets of tests/fuzz (needs clang)" OFF)
if(SAST_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

# The Python bindings, a thin layer too.
if(SAST_WITH_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "SAST_WITH_PYTHON needs pybind11 (Debian: pybind11-dev) and Python 3 headers")
  endif()
  add_subdirectory(python)
endif()
