# The validation campaign's tools (contrib/validation, issue 12): their pytest suite as
# one ctest case, run by <repo>/.venv (scripts/install-python-dependencies.sh), like
# tests/postprocessing.
set(_eunoe_validation_python ${CMAKE_SOURCE_DIR}/.venv/bin/python)
set(_eunoe_validation_tests ${CMAKE_SOURCE_DIR}/contrib/validation/tests)
add_test(NAME validation_pytest
         COMMAND sh -c "if [ ! -x \"$0\" ]; then echo \"validation_pytest: $0 not found: run scripts/install-python-dependencies.sh\" >&2; exit 1; fi; exec \"$0\" -m pytest -q -p no:cacheprovider -rs \"$1\""
                 ${_eunoe_validation_python} ${_eunoe_validation_tests}
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(validation_pytest PROPERTIES TIMEOUT 300
  ENVIRONMENT "EUNOE_SOURCE_DIR=${CMAKE_SOURCE_DIR};EUNOE_BINARY_DIR=${CMAKE_BINARY_DIR};MPLBACKEND=Agg")
