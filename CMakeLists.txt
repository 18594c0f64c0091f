cmake_minimum_required(VERSION 3.18)
project(hevsim VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(HEV_WERROR "Treat warnings as errors (CI)" OFF)
option(HEV_SANITIZE "Build with AddressSanitizer + UBSan" OFF)

find_package(PkgConfig REQUIRED)
pkg_check_modules(FYAML REQUIRED IMPORTED_TARGET libfyaml)
pkg_check_modules(CJSON REQUIRED IMPORTED_TARGET libcjson)
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)
# PLplot draws `hevsim plot` figures: the command line only, not the library.
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)

set(HEV_WARN -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wmissing-prototypes
    -Wstrict-prototypes)
if(HEV_WERROR)
  list(APPEND HEV_WARN -Werror)
endif()
add_compile_options(${HEV_WARN} -ffp-contract=off -fno-semantic-interposition)
if(HEV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the repository's data and the shared reference data live, so that the
# built program finds them without installation (overridable at run time by
# HEVSIM_DATA_PATH / HEVSIM_CYCLE_PATH).
add_compile_definitions(
  HEV_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  HEV_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  HEV_SHARED_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../shared")

# ---- library: one folder per layer (docs/architecture.md), one .c per concept
set(HEV_LAYERS numerics components driveline powertrains control sim io)
set(HEV_LIB_SOURCES "")
foreach(layer ${HEV_LAYERS})
  file(GLOB layer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${layer}/*.c)
  list(APPEND HEV_LIB_SOURCES ${layer_sources})
endforeach()
add_library(hevsim_obj OBJECT ${HEV_LIB_SOURCES})
target_include_directories(hevsim_obj PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hevsim_obj PUBLIC PkgConfig::FYAML PkgConfig::CJSON)
set_target_properties(hevsim_obj PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(hevsim_static STATIC $<TARGET_OBJECTS:hevsim_obj>)
set_target_properties(hevsim_static PROPERTIES OUTPUT_NAME hevsim)
target_include_directories(hevsim_static PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hevsim_static PUBLIC PkgConfig::FYAML PkgConfig::CJSON m)

add_library(hevsim_shared SHARED $<TARGET_OBJECTS:hevsim_obj>)
set_target_properties(hevsim_shared PROPERTIES OUTPUT_NAME hevsim
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_link_libraries(hevsim_shared PUBLIC PkgConfig::FYAML PkgConfig::CJSON m)

# ---- command line ----------------------------------------------------------
file(GLOB HEV_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.c)
add_executable(hevsim ${HEV_CLI_SOURCES})
target_include_directories(hevsim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
                                          ${CMAKE_CURRENT_SOURCE_DIR}/src/cli)
target_link_libraries(hevsim PRIVATE hevsim_static PkgConfig::PLPLOT)

# ---- tests: one cmocka binary per tests/test_*.c ---------------------------
enable_testing()
file(GLOB HEV_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.c)
foreach(src ${HEV_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
                                             ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE hevsim_static PkgConfig::CMOCKA)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "HEVSIM_BIN=$<TARGET_FILE:hevsim>;HEV_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/test-tmp"
    TIMEOUT 900)
endforeach()
# CLI-level tests (exit codes, messages, no partial output) are shell scripts.
file(GLOB HEV_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_*.sh)
foreach(src ${HEV_CLI_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_test(NAME ${name} COMMAND bash ${src} $<TARGET_FILE:hevsim>
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES TIMEOUT 900)
endforeach()

# ---- benchmarks (print figures; never pass/fail on time) -------------------
file(GLOB HEV_BENCH CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_*.c)
foreach(src ${HEV_BENCH})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
                                             ${CMAKE_CURRENT_SOURCE_DIR}/bench)
  target_link_libraries(${name} PRIVATE hevsim_static)
endforeach()
