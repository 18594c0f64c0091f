# A program built against an installed hevsim with its CMake package:
#   cmake -S tests/consumer -B B -DCMAKE_PREFIX_PATH=PREFIX && cmake --build B
# (tests/cli_install.sh). hevsim::hevsim is the shared library when one was
# built; -DHEVSIM_TARGET=hevsim::hevsim_static links the static one (with
# libfyaml and libm, which the package looks up).
cmake_minimum_required(VERSION 3.18)
project(hevsim_consumer LANGUAGES C)
find_package(hevsim 0.9 REQUIRED)
set(HEVSIM_TARGET hevsim::hevsim CACHE STRING "the hevsim target to link")
add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE ${HEVSIM_TARGET})
