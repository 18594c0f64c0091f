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
option(HEV_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang only)" OFF)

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
if(HEV_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HEV_FUZZ needs clang (libFuzzer): configure with CC=clang")
  endif()
  # everything instrumented for coverage and checked by ASan + UBSan; the
  # harnesses alone link libFuzzer's main (tests/fuzz, below)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the repository's data and the shared reference data live, so that the
# built program finds them without installation (overridable at run time by
# HEVSIM_DATA_PATH / HEVSIM_CYCLE_PATH).
add_compile_definitions(
  HEV_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  HEV_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  HEV_SHARED_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../shared"
  HEV_PROJECT_VERSION="${PROJECT_VERSION}") # io/version_text.h: CSV comments, man page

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
# cJSON: private to the library (results_json.c); the CLI links it itself
target_link_libraries(hevsim_obj PUBLIC PkgConfig::FYAML PRIVATE PkgConfig::CJSON)
set_target_properties(hevsim_obj PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(hevsim_static STATIC $<TARGET_OBJECTS:hevsim_obj>)
set_target_properties(hevsim_static PROPERTIES OUTPUT_NAME hevsim)
target_include_directories(hevsim_static PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hevsim_static PUBLIC PkgConfig::FYAML m PRIVATE PkgConfig::CJSON)

add_library(hevsim_shared SHARED $<TARGET_OBJECTS:hevsim_obj>)
set_target_properties(hevsim_shared PROPERTIES OUTPUT_NAME hevsim
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_link_libraries(hevsim_shared PUBLIC PkgConfig::FYAML m PRIVATE PkgConfig::CJSON)

# ---- command line ----------------------------------------------------------
file(GLOB HEV_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.c)
add_executable(hevsim ${HEV_CLI_SOURCES})
target_include_directories(hevsim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
                                          ${CMAKE_CURRENT_SOURCE_DIR}/src/cli)
target_link_libraries(hevsim PRIVATE hevsim_static PkgConfig::CJSON PkgConfig::PLPLOT)
# man/hevsim.1 from the command and option tables (tests/cli_manpage.sh checks it)
add_custom_target(manpage COMMAND sh -c "$<TARGET_FILE:hevsim> help --man > man/hevsim.1"
                  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} DEPENDS hevsim VERBATIM)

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

# ---- fuzzers (tests/fuzz; HEV_FUZZ=ON with clang) -------------------------
# Each harness gets a smoke test (label "fuzz"): a fixed number of executions
# from a fixed seed over its seed corpora (the shipped data/ files, the shared
# cycles read in place) with its dictionary. scripts/fuzz.sh runs them long.
if(HEV_FUZZ)
  set(HEV_FUZZ_RUNS 3000 CACHE STRING "executions of each fuzz smoke test")
  set(HEV_SHARED_CYCLES "${CMAKE_CURRENT_SOURCE_DIR}/../shared/cycles")
  set(D "${CMAKE_CURRENT_SOURCE_DIR}/data")
  set(F "${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz")
  set(fuzz_yaml_seeds ${D}/vehicles ${D}/engines ${D}/motors ${D}/batteries ${D}/ultracaps
      ${D}/transmissions ${D}/ecvt ${D}/chemistries)
  set(fuzz_cycle_seeds ${D}/cycles ${HEV_SHARED_CYCLES})
  set(fuzz_set_seeds ${F}/set_seeds)
  foreach(h yaml cycle set)
    add_executable(fuzz_${h} tests/fuzz/fuzz_${h}.c)
    target_include_directories(fuzz_${h} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(fuzz_${h} PRIVATE hevsim_static)
    target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
    add_test(NAME fuzz_${h}_smoke
             COMMAND bash ${F}/smoke.sh $<TARGET_FILE:fuzz_${h}> ${F}/${h}.dict ${HEV_FUZZ_RUNS}
                     ${fuzz_${h}_seeds})
    set_tests_properties(fuzz_${h}_smoke PROPERTIES LABELS fuzz TIMEOUT 600)
  endforeach()
endif()

# ---- benchmarks (print figures; never pass/fail on time) -------------------
file(GLOB HEV_BENCH CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_*.c)
foreach(src ${HEV_BENCH})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
                                             ${CMAKE_CURRENT_SOURCE_DIR}/bench)
  target_link_libraries(${name} PRIVATE hevsim_static)
endforeach()
