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
