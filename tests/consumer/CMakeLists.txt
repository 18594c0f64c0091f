# A program built against an installed hevsim with its CMake package:
#   cmake -S tests/consumer -B B -DCMAKE_PREFIX_PATH=PREFIX && cmake --build B
# (tests/cli_install.sh). hevsim::hevsim is the shared library when one was built.
cmake_minimum_required(VERSION 3.18)
project(hevsim_consumer LANGUAGES C)
find_package(hevsim 0.9 REQUIRED)
add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE hevsim::hevsim)
