# Motion fixtures gsbump makes itself (motion_fixtures.h): a skinned tube, a skinned tube
# with mirrored UV islands and a morphed plane with and without tangent deltas, each with
# a normal-map material. make_motion_fixtures writes them as glTF files with gsbump's
# writer.
add_library(gsbump_motion_fixtures STATIC motion_fixtures.cpp)
target_include_directories(gsbump_motion_fixtures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gsbump_motion_fixtures PUBLIC gsbump_io PRIVATE PkgConfig::STB gsbump_warnings)

add_executable(make_motion_fixtures make_motion_fixtures.cpp)
target_link_libraries(make_motion_fixtures PRIVATE gsbump_motion_fixtures gsbump_warnings)
