# A project that uses an installed gsbump: tests/package/package_test.cmake configures it
# with -DCMAKE_PREFIX_PATH=<install prefix>. It sets no C++ standard: gsbump::core carries
# C++20 as an INTERFACE compile feature (g++ 12 defaults to C++17, where std::bit_cast is missing).
cmake_minimum_required(VERSION 3.25)
project(gsbump_consumer LANGUAGES C CXX)

find_package(gsbump 0.1 CONFIG REQUIRED)
add_executable(gsbump_consumer main.cpp)
target_link_libraries(gsbump_consumer PRIVATE gsbump::core gsbump::io)
