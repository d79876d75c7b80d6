# DEM tests (issue 2). Each asserts a physical fact; see the comment at the top of each file.
foreach(_t collision_liggghts hertz_elastic_collision sphere_static_overlap
           sphere_sliding_rolling floating_wall insertion restart appendix_b1_first_batch
           gmsh_mesh particle_types)
  eunoe_add_test(NAME dem_${_t} SOURCES ${_t}.cc LIBRARIES core dem)
endforeach()
eunoe_add_test(NAME dem_mpi_packing SOURCES mpi_packing.cc LIBRARIES core dem RANKS 2)

# Bad input to the program: clear message naming file and key, exit status 2, no output.
add_test(NAME dem_bad_input
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad-input/run-bad-input.sh
                 $<TARGET_FILE:eunoe-particles> ${CMAKE_CURRENT_BINARY_DIR}/bad-input)
set_tests_properties(dem_bad_input PROPERTIES TIMEOUT 120 FAIL_REGULAR_EXPRESSION "FAIL")

# list insertion with 'list type' and counts from the list (issue 9).
eunoe_add_test(NAME dem_list_insertion SOURCES list_insertion.cc LIBRARIES core dem
               TIMEOUT 60)
