# The validation campaign's tools (contrib/validation, issue 12): their pytest suite as
# one ctest case (eunoe_add_pytest, cmake/EunoeTesting.cmake).
eunoe_add_pytest(NAME validation_pytest
                 DIRECTORY ${CMAKE_SOURCE_DIR}/contrib/validation/tests)
