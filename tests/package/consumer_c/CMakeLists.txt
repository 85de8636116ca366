# A C program that uses an installed gsbump through its C API (<gsbump/gsbump_c.h>):
# tests/package/package_test.cmake configures it with -DCMAKE_PREFIX_PATH=<install prefix>.
# C only on purpose: gsbump's config adds the C++ runtime that the static gsbump_core needs
# and the C driver leaves out (with CXX enabled too, CMake links with the C++ driver).
cmake_minimum_required(VERSION 3.25)
project(gsbump_consumer_c LANGUAGES C)

find_package(gsbump 0.1 CONFIG REQUIRED)
add_executable(gsbump_consumer_c main.c)
set_target_properties(gsbump_consumer_c PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(gsbump_consumer_c PRIVATE gsbump::core)
