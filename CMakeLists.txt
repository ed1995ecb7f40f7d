cmake_minimum_required(VERSION 3.16)
project(flexbeam VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FLEXBEAM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(FLEXBEAM_BUILD_VALIDATION "Build the validation programs" ON)
option(FLEXBEAM_BUILD_EXAMPLES "Build the examples" ON)

# AddressSanitizer and UndefinedBehaviorSanitizer over every target (the
# libraries, tests, examples, validation): `tests/sanitize.sh` configures
# build-asan with this option and runs the whole suite. A UB finding aborts
# the program (-fno-sanitize-recover), so it fails its test. Tests that cannot
# run sanitized are left out by tests/CMakeLists.txt, each with its reason.
option(FLEXBEAM_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)
if(FLEXBEAM_SANITIZE)
    set(FLEXBEAM_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
        -fno-omit-frame-pointer)
    add_compile_options(${FLEXBEAM_SANITIZE_FLAGS} -g)
    add_link_options(${FLEXBEAM_SANITIZE_FLAGS})
    message(STATUS "flexbeam: FLEXBEAM_SANITIZE=ON: every target built with ${FLEXBEAM_SANITIZE_FLAGS}")
endif()

# libFuzzer targets of the readers of user files (tests/fuzz/, which says how
# to build and run them): clang++ only.
option(FLEXBEAM_FUZZ "Build the libFuzzer targets of the file readers (clang++)" OFF)
if(FLEXBEAM_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "flexbeam: FLEXBEAM_FUZZ=ON needs clang++ (libFuzzer); "
                        "configure with CXX=clang++")
endif()

find_package(Simbody REQUIRED CONFIG)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# JSON files (sweep results and shards, the validation's outputs): nlohmann-json,
# header-only (Debian package nlohmann-json3-dev).
find_package(nlohmann_json 3.11 REQUIRED)

if(FLEXBEAM_BUILD_TESTS)
    enable_testing()
endif()
# API documentation: `cmake --build build --target docs` runs Doxygen over the
# public headers, the README and the design notes (build/docs/html/index.html).
# Doxygen is optional (Debian package doxygen); without it there is no target.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
    set(DOXYGEN_PROJECT_BRIEF "Flexible finite-element beams in Simbody multibody models")
    set(DOXYGEN_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/docs")
    set(DOXYGEN_USE_MDFILE_AS_MAINPAGE "${CMAKE_SOURCE_DIR}/README.md")
    set(DOXYGEN_EXCLUDE_PATTERNS "*/detail/*")
    set(DOXYGEN_EXCLUDE_SYMBOLS "flexbeam::detail" "flexbeam::detail::*")
    set(DOXYGEN_EXTRACT_ALL NO)
    set(DOXYGEN_WARN_IF_UNDOCUMENTED YES)
    set(DOXYGEN_WARN_LOGFILE "${CMAKE_BINARY_DIR}/docs/warnings.log")
    set(DOXYGEN_GENERATE_LATEX NO)
    set(DOXYGEN_HAVE_DOT NO)
    set(DOXYGEN_QUIET YES)
    set(DOXYGEN_STRIP_FROM_PATH "${CMAKE_SOURCE_DIR}/source")
    set(DOXYGEN_STRIP_FROM_INC_PATH "${CMAKE_SOURCE_DIR}/source")
    file(GLOB_RECURSE FLEXBEAM_PUBLIC_HEADERS "${CMAKE_SOURCE_DIR}/source/flexbeam/*.h")
    list(FILTER FLEXBEAM_PUBLIC_HEADERS EXCLUDE REGEX "/detail/")
    doxygen_add_docs(docs
        "${CMAKE_SOURCE_DIR}/README.md" "${CMAKE_SOURCE_DIR}/source/DESIGN.md"
        ${FLEXBEAM_PUBLIC_HEADERS}
        COMMENT "Doxygen: API documentation in ${CMAKE_BINARY_DIR}/docs/html")
endif()

add_subdirectory(source)
if(FLEXBEAM_BUILD_EXAMPLES)
    add_subdirectory(examples)
endif()
if(FLEXBEAM_BUILD_VALIDATION)
    add_subdirectory(validation)
endif()
if(FLEXBEAM_BUILD_TESTS)
    add_subdirectory(tests)
endif()
if(FLEXBEAM_FUZZ)
    add_subdirectory(tests/fuzz)
endif()

