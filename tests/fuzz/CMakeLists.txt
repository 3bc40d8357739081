# The libFuzzer harnesses (docs/reliability.md): built with clang when REVOLVER_FUZZ is on, with
# AddressSanitizer and UBSan; the host library they read through is instrumented for coverage
# (fuzzer-no-link), so the fuzzer sees its branches. CTest runs each harness over its seed
# corpus (every input once: the regression tests) and for a few seconds of new inputs.
set(rv_fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
# The readers' code, instrumented for the fuzzer's coverage (the rest of the build is not: its
# tests run at the sanitizers' speed only).
target_compile_options(revolver_host PRIVATE -fsanitize=fuzzer-no-link)
target_compile_options(revolver_driver PRIVATE -fsanitize=fuzzer-no-link)
add_custom_target(fuzz_harnesses)

function(rv_add_fuzzer name)
    cmake_parse_arguments(F "SYSTEMC" "FORMAT" "SOURCES" ${ARGN})
    # A harness that runs the platform: LeakSanitizer and stack-use-after-return do not work
    # on SystemC's coroutine stacks (docs/design.md, "Build facts").
    set(asan "ASAN_OPTIONS=detect_leaks=1")
    set(leaks "")
    if(F_SYSTEMC)
        set(asan "ASAN_OPTIONS=detect_leaks=0:detect_stack_use_after_return=0")
        set(leaks -detect_leaks=0)
    endif()
    add_executable(${name} ${F_SOURCES})
    target_link_libraries(${name} PRIVATE revolver_host revolver_driver revolver_warnings)
    target_include_directories(${name} PRIVATE ${rv_fuzz_dir})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    if(F_FORMAT)
        target_compile_definitions(${name} PRIVATE RV_FUZZ_FORMAT="${F_FORMAT}")
    endif()
    add_dependencies(fuzz_harnesses ${name})
    set(corpus ${rv_fuzz_dir}/corpus/${name})
    set(dict ${rv_fuzz_dir}/dict/${name}.dict)
    set(dict_arg "")
    if(EXISTS ${dict})
        set(dict_arg -dict=${dict})
    endif()
    # Every seed and every input that once crashed, once each.
    add_test(NAME Fuzz.${name}.Corpus COMMAND ${CMAKE_COMMAND} -DHARNESS=$<TARGET_FILE:${name}>
        -DCORPUS=${corpus} -P ${rv_fuzz_dir}/run_corpus.cmake)
    set_tests_properties(Fuzz.${name}.Corpus PROPERTIES LABELS fuzz TIMEOUT 300
        ENVIRONMENT "${asan}")
    file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/new-${name})
    # New inputs for a bounded time, into a scratch corpus (the repo's is read, not written),
    # from a fixed seed: the same inputs on every run of one build.
    add_test(NAME Fuzz.${name}.Short COMMAND $<TARGET_FILE:${name}> ${dict_arg}
        -max_total_time=${REVOLVER_FUZZ_SECONDS} -seed=1 -rss_limit_mb=2048 -timeout=10 ${leaks}
        -print_final_stats=1 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts-${name}-
        ${CMAKE_CURRENT_BINARY_DIR}/new-${name} ${corpus})
    set_tests_properties(Fuzz.${name}.Short PROPERTIES LABELS fuzz TIMEOUT 300
        ENVIRONMENT "${asan}")
endfunction()

set(REVOLVER_FUZZ_SECONDS 7 CACHE STRING "Seconds of new inputs per harness in CTest")
rv_add_fuzzer(fuzz_nrrd FORMAT nrrd SOURCES fuzz_volume.cpp)
rv_add_fuzzer(fuzz_nifti FORMAT nifti SOURCES fuzz_volume.cpp)
rv_add_fuzzer(fuzz_metaimage FORMAT metaimage SOURCES fuzz_volume.cpp)
rv_add_fuzzer(fuzz_raw FORMAT raw SOURCES fuzz_volume.cpp)
rv_add_fuzzer(fuzz_scene SOURCES fuzz_scene.cpp)
rv_add_fuzzer(fuzz_exr SOURCES fuzz_exr.cpp)
rv_add_fuzzer(fuzz_lut_import SOURCES fuzz_lut_import.cpp)
# The driver against the virtual platform (16 nodes, built once per process).
rv_add_fuzzer(fuzz_driver SYSTEMC SOURCES fuzz_driver.cpp)
target_link_libraries(fuzz_driver PRIVATE revolver_vp)
# The standalone runner's protocol: its connection code (host/revolver/vp_connection.cpp) on a
# socket pair against the platform.
rv_add_fuzzer(fuzz_runner SYSTEMC SOURCES fuzz_runner.cpp
    ${PROJECT_SOURCE_DIR}/host/revolver/vp_connection.cpp)
target_link_libraries(fuzz_runner PRIVATE revolver_vp)
target_include_directories(fuzz_runner PRIVATE ${PROJECT_SOURCE_DIR}/host/revolver
    ${PROJECT_SOURCE_DIR}/driver/src)
target_compile_options(fuzz_runner PRIVATE -fsanitize=fuzzer-no-link)
# The viewer's JSON API: its own code (viewer_api.cpp, viewer_platform.cpp) without HTTP.
rv_add_fuzzer(fuzz_viewer_api SYSTEMC SOURCES fuzz_viewer_api.cpp
    ${PROJECT_SOURCE_DIR}/host/revolver/viewer_api.cpp
    ${PROJECT_SOURCE_DIR}/host/revolver/viewer_platform.cpp)
target_link_libraries(fuzz_viewer_api PRIVATE revolver_frontend)
target_include_directories(fuzz_viewer_api PRIVATE ${PROJECT_SOURCE_DIR}/host/revolver)
target_compile_options(fuzz_viewer_api PRIVATE -fsanitize=fuzzer-no-link)
# The DICOM series reader, which reads in a child process (GDCM aborting there is a refused file;
# the child's coverage is shared back: fuzz_dicom.cpp).
rv_add_fuzzer(fuzz_dicom SOURCES fuzz_dicom.cpp)
