# A project that uses an installed gsbump: tests/package/package_test.cmake configures it
# with -DCMAKE_PREFIX_PATH=<install prefix>.
cmake_minimum_required(VERSION 3.25)
project(gsbump_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(gsbump 0.1 CONFIG REQUIRED)
add_executable(gsbump_consumer main.cpp)
target_link_libraries(gsbump_consumer PRIVATE gsbump::core gsbump::io)
