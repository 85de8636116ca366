# An engine's view of gsbump: the installed package, found like any other CMake package.
#   cmake -S examples/integrate -B build-example -DCMAKE_PREFIX_PATH=<gsbump's install prefix>
#   cmake --build build-example && build-example/gsbump_integrate MESH OUT.png
cmake_minimum_required(VERSION 3.25)
project(gsbump_integrate LANGUAGES CXX)

find_package(gsbump CONFIG REQUIRED)                       # gsbump::core (frames, the shader kit), gsbump::io (loaders)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)        # GLVND's libOpenGL and libEGL (libopengl-dev, libegl-dev)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)        # stb_image_write, for the PNG

add_executable(gsbump_integrate main.cpp)
target_link_libraries(gsbump_integrate PRIVATE gsbump::core gsbump::io OpenGL::OpenGL OpenGL::EGL PkgConfig::STB)
