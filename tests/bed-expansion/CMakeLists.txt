# eunoe-bed-expansion's methods against the thesis (Chapter 5, Tables 5.1-5.2, 6.2, 6.4).
eunoe_add_test(NAME bed_expansion_pressure_drop SOURCES pressure_drop.cc
               LIBRARIES core closures TIMEOUT 60)
eunoe_add_test(NAME bed_expansion_terminal_velocity SOURCES terminal_velocity.cc
               LIBRARIES core closures TIMEOUT 60)
eunoe_add_test(NAME bed_expansion_richardson_zaki SOURCES richardson_zaki.cc
               LIBRARIES core closures TIMEOUT 60)
eunoe_add_test(NAME bed_expansion_drag_balance SOURCES drag_balance.cc
               LIBRARIES core closures TIMEOUT 60)
eunoe_add_test(NAME bed_expansion_bad_input SOURCES bad_input.cc
               LIBRARIES core closures TIMEOUT 60)

# The program itself: bad input exits with status 2 and a message naming the option,
# and the thesis example (7 particles, 60 flow rates) writes a header and 60 CSV rows.
if(TARGET eunoe-bed-expansion)
  add_test(NAME bed_expansion_program_bad_input
           COMMAND sh -c "\"$0\" --diameter -0.003 --density 2500 --mass 1 --flow-rates 10 2>err.txt; s=$?; cat err.txt; grep -q -- '--diameter' err.txt && test $s -eq 2"
                   $<TARGET_FILE:eunoe-bed-expansion>
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME bed_expansion_program_example
           COMMAND sh -c "\"$0\" \"$1\" >table.txt && n=$(grep -c . bed-expansion.csv) && echo \"$n CSV lines\" && test $n -eq 61"
                   $<TARGET_FILE:eunoe-bed-expansion> ${CMAKE_SOURCE_DIR}/examples/bed-expansion/bed-expansion.prm
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(bed_expansion_program_bad_input bed_expansion_program_example
                       PROPERTIES TIMEOUT 60)
endif()
