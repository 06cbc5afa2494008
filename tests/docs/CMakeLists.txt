# Every shell command of README.md and docs/*.md, run as written in a scratch
# copy of the source tree whose build/ is this build (doc_commands_test.py
# says which commands are skipped and why). SPRINGBOK_DOC_COMMANDS=all in the
# environment adds the slow ones (evolutions of minutes, benchmarks, the
# aarch64 cross test): each command has its own timeout, and the test's
# timeout leaves room for that set. Its commands start MPI jobs, render with
# Chromium and run this tree's viewer tests themselves: never beside the MPI
# cases or the viewer tests. The longest test here: started first (COST), it
# runs beside the unit tests, not after them.
add_test(NAME doc_commands
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/doc_commands_test.py
    ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scratch)
set_tests_properties(doc_commands PROPERTIES
  LABELS docs SKIP_RETURN_CODE 77 TIMEOUT 5400 RESOURCE_LOCK "mpi;chromium" COST 1000)

# docs/RELIABILITY.md's catalogue of bad input: each row's command exits as
# the row says and prints what it says a user reads.
add_test(NAME reliability_catalogue
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reliability_test.py
    ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/reliability)
set_tests_properties(reliability_catalogue PROPERTIES LABELS docs TIMEOUT 900)

# run/gallery_page.py, which writes docs/GALLERY.md, on hand-made champions
add_test(NAME gallery_page
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/gallery_page_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(gallery_page PROPERTIES LABELS docs TIMEOUT 60)
