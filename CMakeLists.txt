cmake_minimum_required(VERSION 3.25)
project(Feint VERSION 0.1.0 LANGUAGES CXX)

# C++17, not C++20: websocketpp 0.8.2's headers do not compile as C++20.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Compile through ccache when it is installed (.ci/setup installs it): a rebuild, or a fresh
# clone built again on the same machine, then takes seconds instead of minutes. .ci/test sets
# CCACHE_BASEDIR and CCACHE_NOHASHDIR so that clones at other paths share the cache; the
# checkout's path reaches the compile command lines of a handful of files only (the
# FEINT_*_DIR definitions and tests/TestPaths.h).
option(FEINT_CCACHE "Compile through ccache when it is installed" ON)
if(FEINT_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(FEINT_CCACHE_PROGRAM ccache)
  if(FEINT_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${FEINT_CCACHE_PROGRAM})
  endif()
endif()

# Every binary lands in build/bin (for the release preset; other presets use build/<preset>/bin).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(FEINT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(FEINT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# The "fuzz" preset (clang): coverage for libFuzzer plus ASan+UBSan on everything; the targets
# under tests/fuzz then link libFuzzer itself.
option(FEINT_FUZZ "Build tests/fuzz as libFuzzer targets (clang only), with ASan and UBSan" OFF)
if(FEINT_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings are errors in our own code; third-party headers come in through imported targets,
# whose include directories CMake marks SYSTEM.
add_library(feint_warnings INTERFACE)
add_library(feint::warnings ALIAS feint_warnings)
target_compile_options(feint_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Werror)
if(FEINT_SANITIZE)
  # GCC 12's -Wmaybe-uninitialized misfires under -fsanitize inside libstdc++'s std::function
  # and <regex> (instantiated from third-party headers); it stays on in every other build.
  target_compile_options(feint_warnings INTERFACE -Wno-maybe-uninitialized)
endif()

find_package(nlohmann_json 3.11 REQUIRED CONFIG)
find_package(glm REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(Catch2 2.13 REQUIRED CONFIG)
find_package(valijson REQUIRED CONFIG)
find_package(websocketpp 0.8.2 EXACT REQUIRED CONFIG)
find_package(prometheus-cpp REQUIRED CONFIG)
find_package(spdlog REQUIRED CONFIG)
find_package(Threads REQUIRED)

include(cmake/EmbedText.cmake)

# The project's data (motion library, scenes, experiments) is read from here by default.
set(FEINT_SCENARIOS_DIR ${CMAKE_SOURCE_DIR}/scenarios)

add_subdirectory(protocol)
add_subdirectory(server)
add_subdirectory(clients)

enable_testing()
add_subdirectory(tests)
