# The Python post-processing toolkit (contrib/postprocessing, issue 5): its pytest suite
# as one ctest case (eunoe_add_pytest, cmake/EunoeTesting.cmake). The test that reads
# real eunoe-particles output finds bin/eunoe-particles through EUNOE_BINARY_DIR.
eunoe_add_pytest(NAME postprocessing_pytest
                 DIRECTORY ${CMAKE_SOURCE_DIR}/contrib/postprocessing/tests)
