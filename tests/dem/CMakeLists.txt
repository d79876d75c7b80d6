# DEM tests (issue 2). Each asserts a physical fact; see the comment at the top of each file.
foreach(_t collision_liggghts hertz_elastic_collision sphere_static_overlap
           sphere_sliding_rolling floating_wall)
  eunoe_add_test(NAME dem_${_t} SOURCES ${_t}.cc LIBRARIES core dem)
endforeach()
