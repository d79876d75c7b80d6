# eunoe_add_test(NAME <name> SOURCES <files...> [LIBRARIES <areas...>] [RANKS <n>]
#                [LABELS <labels...>] [TIMEOUT <s>] [ARGS <args...>])
# LIBRARIES: the areas it links (core, closures, dem, fluid, coupling; default core).
# Builds one test executable from its sources, links libeunoe and registers it with ctest.
# The executable must exit non-zero when the physical fact it checks does not hold.
function(eunoe_add_test)
  cmake_parse_arguments(T "" "NAME;RANKS;TIMEOUT" "SOURCES;LABELS;ARGS;LIBRARIES" ${ARGN})
  add_executable(test_${T_NAME} ${T_SOURCES})
  if(NOT T_LIBRARIES)
    set(T_LIBRARIES core)
  endif()
  foreach(_a ${T_LIBRARIES})
    target_link_libraries(test_${T_NAME} eunoe_${_a})
  endforeach()
  deal_ii_setup_target(test_${T_NAME})
  target_compile_options(test_${T_NAME} PRIVATE ${EUNOE_OPT_FLAGS})
  if(T_RANKS AND T_RANKS GREATER 1)
    add_test(NAME ${T_NAME}
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${T_RANKS}
                     --oversubscribe $<TARGET_FILE:test_${T_NAME}> ${T_ARGS}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  else()
    add_test(NAME ${T_NAME} COMMAND test_${T_NAME} ${T_ARGS}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  set_tests_properties(${T_NAME} PROPERTIES TIMEOUT ${T_TIMEOUT}
    ENVIRONMENT "EUNOE_SOURCE_DIR=${CMAKE_SOURCE_DIR};EUNOE_BINARY_DIR=${CMAKE_BINARY_DIR};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  if(T_LABELS)
    set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()

find_package(MPI QUIET)
if(NOT MPIEXEC_EXECUTABLE)
  find_program(MPIEXEC_EXECUTABLE NAMES mpiexec mpirun)
  set(MPIEXEC_NUMPROC_FLAG "-np")
endif()

# eunoe_add_pytest(NAME <name> DIRECTORY <pytest folder> [TIMEOUT <s>])
# One ctest case that runs a pytest suite of contrib/ with the project's virtual
# environment <repo>/.venv (scripts/install-python-dependencies.sh). The interpreter is
# looked up when the test runs (the venv may be made after configuring); pytest's exit
# status is the case's, so one failing pytest test fails it. EUNOE_BINARY_DIR lets a test
# find the programs in bin/.
function(eunoe_add_pytest)
  cmake_parse_arguments(T "" "NAME;DIRECTORY;TIMEOUT" "" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  add_test(NAME ${T_NAME}
           COMMAND sh -c "if [ ! -x \"$0\" ]; then echo \"${T_NAME}: $0 not found: run scripts/install-python-dependencies.sh\" >&2; exit 1; fi; exec \"$0\" -m pytest -q -p no:cacheprovider -rs \"$1\""
                   ${CMAKE_SOURCE_DIR}/.venv/bin/python ${T_DIRECTORY}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${T_NAME} PROPERTIES TIMEOUT ${T_TIMEOUT}
    ENVIRONMENT "EUNOE_SOURCE_DIR=${CMAKE_SOURCE_DIR};EUNOE_BINARY_DIR=${CMAKE_BINARY_DIR};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;MPLBACKEND=Agg")
endfunction()
