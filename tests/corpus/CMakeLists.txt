# compare on files shaped like other tools' output (make_corpus.py writes them): every
# backend at three sizes, one of them not square; the refusals; the batch's text report.
set(GSBUMP_CORPUS ${CMAKE_CURRENT_BINARY_DIR}/corpus)
add_test(NAME corpus.make COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.py ${GSBUMP_CORPUS})
set_tests_properties(corpus.make PROPERTIES FIXTURES_SETUP gsbump_corpus)
set(corpus_tests)
foreach(backend egl osmesa)
  foreach(size 128x128 200x150 512x384)
    add_test(NAME corpus.batch.${backend}.${size}
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/corpus_test.py $<TARGET_FILE:gsbump> ${GSBUMP_CORPUS} batch ${backend} ${size})
    list(APPEND corpus_tests corpus.batch.${backend}.${size})
  endforeach()
endforeach()
foreach(group refused report)
  add_test(NAME corpus.${group} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/corpus_test.py $<TARGET_FILE:gsbump> ${GSBUMP_CORPUS} ${group})
  list(APPEND corpus_tests corpus.${group})
endforeach()
# Every exported file through the Khronos glTF-Validator (tests/export/validate.mjs).
find_program(GSBUMP_NODE node)  # the README test command installs it
if(NOT GSBUMP_NODE)
  set(GSBUMP_NODE node)
endif()
add_test(NAME corpus.export COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/corpus_test.py $<TARGET_FILE:gsbump> ${GSBUMP_CORPUS} export
                                    ${GSBUMP_NODE})
list(APPEND corpus_tests corpus.export)
set_tests_properties(${corpus_tests} PROPERTIES FIXTURES_REQUIRED gsbump_corpus)
