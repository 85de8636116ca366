# The study's index.html in a real browser: `gsbump study` into a temporary folder, then
# Debian's chromium, headless, checks that every <img> loaded and takes a screenshot
# (study_page_test.py says what is asserted). chromium is needed at run time only
# (`bash scripts/bootstrap.sh test` installs it); without it the test fails saying so.
find_program(GSBUMP_CHROMIUM chromium)
if(NOT GSBUMP_CHROMIUM)
  set(GSBUMP_CHROMIUM chromium)
endif()
add_test(NAME browser.study_page
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/study_page_test.py $<TARGET_FILE:gsbump> ${GSBUMP_CHROMIUM})
