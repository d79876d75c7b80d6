# Closure library tests (drag, lift, fluid properties). Each prints what it measures.
eunoe_add_test(NAME closures_drag_hand_values SOURCES drag_laws_hand_values.cc
               LIBRARIES core closures TIMEOUT 60)
eunoe_add_test(NAME closures_drag_limits SOURCES drag_limits.cc
               LIBRARIES core closures TIMEOUT 60)
eunoe_add_test(NAME closures_gidaspow_rong_ratio SOURCES gidaspow_rong_ratio.cc
               LIBRARIES core closures TIMEOUT 60)
eunoe_add_test(NAME closures_saffman_mei SOURCES saffman_mei.cc
               LIBRARIES core closures TIMEOUT 60)
eunoe_add_test(NAME closures_water_properties SOURCES water_properties.cc
               LIBRARIES core closures TIMEOUT 60)
