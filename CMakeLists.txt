cmake_minimum_required(VERSION 3.18)
project(hevsim VERSION 0.9.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(HEV_WERROR "Treat warnings as errors (CI)" OFF)
option(HEV_SANITIZE "Build with AddressSanitizer + UBSan" OFF)
option(HEV_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang only)" OFF)
# What to build (docs/install.md): the library alone needs libfyaml and libm.
option(HEV_BUILD_CLI "Build the hevsim command (needs cJSON)" ON)
option(HEV_BUILD_TESTS "Build the tests (needs cmocka and the command)" ON)
option(HEV_WITH_PLPLOT "hevsim plot and run --plot with PLplot" ON)
option(HEV_BUILD_SHARED "Build the shared library besides the static one" ON)
if(HEV_BUILD_TESTS AND NOT HEV_BUILD_CLI)
  message(FATAL_ERROR "HEV_BUILD_TESTS needs HEV_BUILD_CLI (the shell tests run hevsim)")
endif()

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
# pkg-config modules the library itself links, privately (its public headers
# include none of them): one list, used for the link, hevsim.pc's
# Requires.private and the CMake package's dependencies. A module added here
# (e.g. libcjson) is carried to all three.
set(HEV_LIB_PKGS libfyaml libcjson) # libcjson: hev_results_to_json (src/io/results_json.c)
set(HEV_LIB_PKG_TARGETS "")
foreach(pkg ${HEV_LIB_PKGS})
  pkg_check_modules(HEV_${pkg} REQUIRED IMPORTED_TARGET ${pkg})
  list(APPEND HEV_LIB_PKG_TARGETS PkgConfig::HEV_${pkg})
endforeach()
if(HEV_BUILD_CLI)
  pkg_check_modules(CJSON REQUIRED IMPORTED_TARGET libcjson)
  if(HEV_WITH_PLPLOT)
    # PLplot draws `hevsim plot` figures: the command line only, not the library.
    pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
  endif()
endif()
if(HEV_BUILD_TESTS)
  pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)
endif()

set(HEV_WARN -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wmissing-prototypes
    -Wstrict-prototypes)
if(HEV_WERROR)
  list(APPEND HEV_WARN -Werror)
endif()
add_compile_options(${HEV_WARN} -ffp-contract=off -fno-semantic-interposition)
# Optimised builds (Release, RelWithDebInfo, the default) with GCC: -O3 and
# link-time optimisation, which inlines the small component functions across
# files (docs/performance.md, "Build"). Results are bit for bit those of -O2:
# -ffp-contract=off and no -ffast-math leave every floating-point operation
# as written. The library's objects are fat (machine code beside the LTO
# bytecode), so its static archive links with any toolchain. Not with the
# sanitizers or libFuzzer, whose builds stay as they are.
set(HEV_LTO OFF)
if(CMAKE_C_COMPILER_ID STREQUAL "GNU" AND NOT HEV_SANITIZE AND NOT HEV_FUZZ AND
   CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$")
  include(CheckIPOSupported)
  check_ipo_supported(RESULT HEV_LTO LANGUAGES C)
  string(REPLACE "-O2" "-O3" CMAKE_C_FLAGS_RELWITHDEBINFO "${CMAKE_C_FLAGS_RELWITHDEBINFO}")
  if(HEV_LTO)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
  endif()
endif()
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

# ---- where the data are found at run time (docs/install.md) ---------------
# Nothing of the source tree is compiled in. The library finds data/ beside
# itself or its program: <bindir or libdir>/<relative path below>, the
# installed layout; in a build tree, through the marker file written here
# (next to the programs and the library), which names the source tree.
file(RELATIVE_PATH HEV_REL_BIN_DATA "/p/${CMAKE_INSTALL_BINDIR}"
     "/p/${CMAKE_INSTALL_DATADIR}/hevsim/data")
file(RELATIVE_PATH HEV_REL_LIB_DATA "/p/${CMAKE_INSTALL_LIBDIR}"
     "/p/${CMAKE_INSTALL_DATADIR}/hevsim/data")
file(WRITE ${CMAKE_BINARY_DIR}/hevsim-build-tree.txt "${CMAKE_CURRENT_SOURCE_DIR}\n")

# ---- version: include/hevsim/version.h from project(VERSION) ---------------
set(HEV_GEN_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/include)
configure_file(include/hevsim/version.h.in ${HEV_GEN_INCLUDE}/hevsim/version.h @ONLY)

# ---- library: one folder per layer (docs/architecture.md), one .c per concept
set(HEV_LAYERS numerics components driveline powertrains control sim io)
set(HEV_LIB_SOURCES "")
foreach(layer ${HEV_LAYERS})
  file(GLOB layer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${layer}/*.c)
  list(APPEND HEV_LIB_SOURCES ${layer_sources})
endforeach()
file(GLOB HEV_PUBLIC_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/hevsim/*.h)
set(HEV_INCLUDE_DIRS $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${HEV_GEN_INCLUDE}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
add_library(hevsim_obj OBJECT ${HEV_LIB_SOURCES})
target_include_directories(hevsim_obj PUBLIC ${HEV_INCLUDE_DIRS}
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hevsim_obj PRIVATE ${HEV_LIB_PKG_TARGETS})
target_compile_definitions(hevsim_obj PRIVATE HEV_REL_BIN_DATA="${HEV_REL_BIN_DATA}"
                                              HEV_REL_LIB_DATA="${HEV_REL_LIB_DATA}")
set_target_properties(hevsim_obj PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(HEV_LTO)
  target_compile_options(hevsim_obj PRIVATE -ffat-lto-objects)
endif()

# The static library (the command and the tests link it: they use private
# functions too) and the shared one, which exports the public API only.
add_library(hevsim_static STATIC $<TARGET_OBJECTS:hevsim_obj>)
set_target_properties(hevsim_static PROPERTIES OUTPUT_NAME hevsim)
target_include_directories(hevsim_static PUBLIC ${HEV_INCLUDE_DIRS})
target_link_libraries(hevsim_static PRIVATE ${HEV_LIB_PKG_TARGETS} m)
set(HEV_INSTALL_TARGETS hevsim_static)
if(HEV_BUILD_SHARED)
  # hevsim.map: a version script of the functions and objects declared in
  # include/hevsim/*.h (cmake/exports.cmake), remade when a header changes.
  set(HEV_MAP ${CMAKE_CURRENT_BINARY_DIR}/hevsim.map)
  add_custom_command(OUTPUT ${HEV_MAP}
    COMMAND ${CMAKE_COMMAND} -DOUT=${HEV_MAP} -DVERSION=${PROJECT_VERSION_MAJOR}
            -DINCLUDE_DIRS=${CMAKE_CURRENT_SOURCE_DIR}/include/hevsim:${HEV_GEN_INCLUDE}/hevsim
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/exports.cmake
    DEPENDS ${HEV_PUBLIC_HEADERS} ${HEV_GEN_INCLUDE}/hevsim/version.h
            ${CMAKE_CURRENT_SOURCE_DIR}/cmake/exports.cmake
    COMMENT "hevsim.map: the public API of libhevsim.so")
  add_custom_target(hevsim_map DEPENDS ${HEV_MAP})
  add_library(hevsim_shared SHARED $<TARGET_OBJECTS:hevsim_obj>)
  add_dependencies(hevsim_shared hevsim_map)
  set_target_properties(hevsim_shared PROPERTIES OUTPUT_NAME hevsim EXPORT_NAME hevsim
                        VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                        LINK_DEPENDS ${HEV_MAP})
  target_include_directories(hevsim_shared PUBLIC ${HEV_INCLUDE_DIRS})
  target_link_options(hevsim_shared PRIVATE -Wl,--version-script=${HEV_MAP} -Wl,--no-undefined)
  target_link_libraries(hevsim_shared PRIVATE ${HEV_LIB_PKG_TARGETS} m)
  list(APPEND HEV_INSTALL_TARGETS hevsim_shared)
  set_target_properties(hevsim_static PROPERTIES EXPORT_NAME hevsim_static)
else()
  set_target_properties(hevsim_static PROPERTIES EXPORT_NAME hevsim)
endif()

# ---- command line ----------------------------------------------------------
if(HEV_BUILD_CLI)
  file(GLOB HEV_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.c)
  # modules of their own, loaded on demand (cmake/study.cmake, below)
  list(FILTER HEV_CLI_SOURCES EXCLUDE REGEX "/(sweep_mpi|opt_nlopt)\\.c$")
  # the figures (docs/plots.md) need PLplot: with it, the module hevsim-plot.so
  # (plot.h; plot_load.c forwards to it); without, plot_none.c. plot_csv.c
  # reads their CSV only and stays in the program.
  set(HEV_PLOT_REGEX "/(cmd_plot|cmd_report|plot_draw|plot_map|plot_modes|plot_audit|plot_module)\\.c$")
  set(HEV_PLOT_SOURCES ${HEV_CLI_SOURCES})
  list(FILTER HEV_PLOT_SOURCES INCLUDE REGEX "${HEV_PLOT_REGEX}")
  list(FILTER HEV_CLI_SOURCES EXCLUDE REGEX "${HEV_PLOT_REGEX}")
  if(HEV_WITH_PLPLOT)
    list(FILTER HEV_CLI_SOURCES EXCLUDE REGEX "/plot_none\\.c$")
  else()
    list(FILTER HEV_CLI_SOURCES EXCLUDE REGEX "/plot_load\\.c$")
  endif()
  add_executable(hevsim ${HEV_CLI_SOURCES})
  target_include_directories(hevsim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
                                            ${CMAKE_CURRENT_SOURCE_DIR}/src/cli)
  target_link_libraries(hevsim PRIVATE hevsim_static PkgConfig::CJSON)
  if(HEV_WITH_PLPLOT)
    # the module calls the program's functions: the program exports them
    set_target_properties(hevsim PROPERTIES ENABLE_EXPORTS ON)
    add_library(hevsim_plot MODULE ${HEV_PLOT_SOURCES})
    set_target_properties(hevsim_plot PROPERTIES OUTPUT_NAME hevsim-plot PREFIX ""
                          LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
    target_include_directories(hevsim_plot PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
                               ${CMAKE_CURRENT_SOURCE_DIR}/src/cli
                               ${CMAKE_CURRENT_SOURCE_DIR}/include ${HEV_GEN_INCLUDE})
    # its own entry points bind to its own definitions, not the program's
    # forwarders of the same names (plot_load.c)
    target_link_options(hevsim_plot PRIVATE -Wl,-Bsymbolic)
    target_link_libraries(hevsim_plot PRIVATE PkgConfig::PLPLOT PkgConfig::CJSON)
    add_dependencies(hevsim hevsim_plot)
    install(TARGETS hevsim_plot LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/hevsim)
  endif()
  include(cmake/study.cmake) # sweep --jobs (threads), MPI, NLopt: docs/sweep.md
  # man/hevsim.1 from the command and option tables (tests/cli_manpage.sh checks it)
  add_custom_target(manpage COMMAND sh -c "$<TARGET_FILE:hevsim> help --man > man/hevsim.1"
                    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} DEPENDS hevsim VERBATIM)
endif()

# ---- install (docs/install.md) --------------------------------------------
include(CMakePackageConfigHelpers)
set(HEV_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/hevsim)
install(TARGETS ${HEV_INSTALL_TARGETS} EXPORT hevsimTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(HEV_BUILD_CLI)
  install(TARGETS hevsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(FILES ${HEV_PUBLIC_HEADERS} ${HEV_GEN_INCLUDE}/hevsim/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hevsim)
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/hevsim/data)
# The shared reference cycles (../shared/cycles, EPA and UN/ECE schedules with
# their provenance) go to data/cycles, so that an installed hevsim runs
# `--cycle udds` without the source tree.
set(HEV_SHARED_CYCLES_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../shared/cycles)
if(EXISTS ${HEV_SHARED_CYCLES_DIR})
  option(HEV_INSTALL_CYCLES "Install ../shared/cycles as share/hevsim/data/cycles" ON)
  if(HEV_INSTALL_CYCLES)
    install(DIRECTORY ${HEV_SHARED_CYCLES_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/hevsim/data/cycles)
  endif()
endif()
if(HEV_BUILD_CLI)
  install(FILES man/hevsim.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()
# pkg-config: relocatable (prefix from the .pc file's own place)
file(RELATIVE_PATH HEV_PC_TO_PREFIX "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
string(REGEX REPLACE "/$" "" HEV_PC_TO_PREFIX "${HEV_PC_TO_PREFIX}")
string(REPLACE ";" ", " HEV_PC_REQUIRES_PRIVATE "${HEV_LIB_PKGS}")
configure_file(cmake/hevsim.pc.in ${CMAKE_CURRENT_BINARY_DIR}/hevsim.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hevsim.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
# CMake package: find_package(hevsim) gives hevsim::hevsim
install(EXPORT hevsimTargets NAMESPACE hevsim:: DESTINATION ${HEV_CMAKE_DIR})
configure_package_config_file(cmake/hevsimConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/hevsimConfig.cmake INSTALL_DESTINATION ${HEV_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hevsimConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hevsimConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/hevsimConfigVersion.cmake DESTINATION ${HEV_CMAKE_DIR})

if(NOT HEV_BUILD_TESTS)
  return()
endif()
# The tests read the source tree's files in place (compiled in for the tests
# only; the library and the command never see these).
set(HEV_TEST_DEFS HEV_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    HEV_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    HEV_SHARED_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../shared")

# ---- tests: one cmocka binary per tests/test_*.c ---------------------------
enable_testing()
file(GLOB HEV_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.c)
foreach(src ${HEV_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
                                             ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE hevsim_static PkgConfig::CMOCKA)
  target_compile_definitions(${name} PRIVATE ${HEV_TEST_DEFS})
  # the tests link the archive's machine code (fat objects): checking needs no
  # link-time optimisation, and it would only lengthen the build
  set_target_properties(${name} PROPERTIES INTERPROCEDURAL_OPTIMIZATION OFF)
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
  set(fuzz_cycle_seeds ${D}/cycles ${HEV_SHARED_CYCLES}
      ${CMAKE_CURRENT_SOURCE_DIR}/../shared/reference-vehicles)
  set(fuzz_set_seeds ${F}/set_seeds)
  foreach(h yaml cycle set)
    add_executable(fuzz_${h} tests/fuzz/fuzz_${h}.c)
    target_include_directories(fuzz_${h} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(fuzz_${h} PRIVATE hevsim_static)
    target_compile_definitions(fuzz_${h} PRIVATE ${HEV_TEST_DEFS})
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
  target_compile_definitions(${name} PRIVATE ${HEV_TEST_DEFS})
endforeach()
