# The rooms' rules (tests/rooms/rooms.py): worker/ and proto/ reach no GA,
# only mpi/ sees MPI, core/ includes no other room, no two rooms include each
# other; then the same check on copies of the sources with one rule broken
# each, which it must catch.
add_test(NAME room_rules COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/rooms_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(room_rules PROPERTIES LABELS rooms TIMEOUT 120)
