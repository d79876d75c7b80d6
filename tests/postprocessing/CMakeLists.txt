# The Python post-processing toolkit (contrib/postprocessing, issue 5): its pytest suite
# as one ctest case, run by the virtual environment that
# scripts/install-python-dependencies.sh makes at <repo>/.venv. The interpreter is looked
# up when the test runs (the venv may be made after configuring); pytest's exit status
# is the test's, so one failing pytest test fails the case. EUNOE_BINARY_DIR lets the
# test that reads real eunoe-particles output find bin/eunoe-particles.
set(_eunoe_post_python ${CMAKE_SOURCE_DIR}/.venv/bin/python)
set(_eunoe_post_tests ${CMAKE_SOURCE_DIR}/contrib/postprocessing/tests)
add_test(NAME postprocessing_pytest
         COMMAND sh -c "if [ ! -x \"$0\" ]; then echo \"postprocessing_pytest: $0 not found: run scripts/install-python-dependencies.sh\" >&2; exit 1; fi; exec \"$0\" -m pytest -q -p no:cacheprovider -rs \"$1\""
                 ${_eunoe_post_python} ${_eunoe_post_tests}
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(postprocessing_pytest PROPERTIES TIMEOUT 300
  ENVIRONMENT "EUNOE_SOURCE_DIR=${CMAKE_SOURCE_DIR};EUNOE_BINARY_DIR=${CMAKE_BINARY_DIR};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;MPLBACKEND=Agg")
