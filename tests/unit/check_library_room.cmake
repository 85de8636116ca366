# Fails if the library (include/gsbump, src/core) includes a header of another room
# (src/scene, src/verify, src/check, src/render, src/platform, src/app) or reaches a
# library header as "core/..." or "io/..." instead of <gsbump/...>.
file(GLOB_RECURSE files ${DIR}/include/gsbump/*.h ${DIR}/src/core/*.h ${DIR}/src/core/*.cpp)
set(bad "")
foreach(f IN LISTS files)
  file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"(scene|verify|check|render|platform|app)/")
  file(STRINGS ${f} public REGEX "^[ \t]*#[ \t]*include[ \t]*\"(core|io)/")
  foreach(l IN LISTS public)
    # An internal header (src/core/x.h, src/io/x.h: never installed) is reached by its room's
    # path; a public one only as <gsbump/...>.
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"]+)\".*" "\\1" path "${l}")
    if(NOT EXISTS ${DIR}/src/${path} OR EXISTS ${DIR}/include/gsbump/${path})
      list(APPEND lines "${l}")
    endif()
  endforeach()
  if(lines)
    list(APPEND bad "${f}: ${lines}")
  endif()
endforeach()
list(LENGTH files n)
if(n LESS 20)
  message(FATAL_ERROR "expected the library's files under ${DIR}, found ${n}")
endif()
if(bad)
  message(FATAL_ERROR "the library includes another room, or itself by a non-public path:\n${bad}")
endif()
message(STATUS "${n} library files, each including only the library (as <gsbump/...>)")
