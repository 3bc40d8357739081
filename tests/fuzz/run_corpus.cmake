# Runs a harness once over every file of its corpus folder (libFuzzer's reproduce mode: files
# given, not a folder, so nothing is mutated or written). Fails on the first input that crashes.
file(GLOB inputs ${CORPUS}/*)
list(LENGTH inputs n)
if(n EQUAL 0)
    message(FATAL_ERROR "no corpus in ${CORPUS}")
endif()
execute_process(COMMAND ${HARNESS} ${inputs} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${HARNESS}: an input of ${CORPUS} fails (exit ${rc})")
endif()
message(STATUS "${n} inputs of ${CORPUS} ran clean")
