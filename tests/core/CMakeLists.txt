# Tests of eunoe_core: the parameter-file reader (Lethe's 2023 and current syntax).
eunoe_add_test(NAME core_parameter_syntax SOURCES parameter_syntax.cc LIBRARIES core
               TIMEOUT 30)
