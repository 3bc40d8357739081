# ctest's Install.OutOfTreeExample: cmake --install into a scratch prefix, build host/examples/
# render_minimal.c against it twice (find_package and pkg-config) and run both.
# -D BUILD_DIR, SOURCE_DIR, WORK_DIR, C_COMPILER, CXX_COMPILER, SANITIZE_FLAGS and C_LINK_FLAGS
# (may be empty).
# The consumer is built with the build's own compilers: a sanitizer runtime is the compiler's.
file(REMOVE_RECURSE ${WORK_DIR})
function(run)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
    endif()
    set(last_output "${out}" PARENT_SCOPE)
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix)
# The docs the headers name are installed beside them.
foreach(doc driver-api.md design.md coordinates.md tracing.md vp-protocol.md)
    if(NOT EXISTS ${WORK_DIR}/prefix/share/doc/revolver/${doc})
        message(FATAL_ERROR "not installed: share/doc/revolver/${doc}")
    endif()
endforeach()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install -B ${WORK_DIR}/consumer -G Ninja
    -DCMAKE_C_COMPILER=${C_COMPILER} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
    -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DREVOLVER_EXAMPLE=${SOURCE_DIR}/host/examples/render_minimal.c
    -DREVOLVER_OWN_SC_MAIN=${SOURCE_DIR}/host/examples/own_sc_main.cpp
    # The package must not need the build's header-only dependencies.
    -DCMAKE_DISABLE_FIND_PACKAGE_glm=ON -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON
    "-DCMAKE_C_FLAGS=${SANITIZE_FLAGS}" "-DCMAKE_CXX_FLAGS=${SANITIZE_FLAGS}"
    "-DCMAKE_EXE_LINKER_FLAGS=${SANITIZE_FLAGS}")
run(${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
run(${WORK_DIR}/consumer/render_minimal)
if(NOT last_output MATCHES "render_minimal: ok")
    message(FATAL_ERROR "the example did not say ok: ${last_output}")
endif()
set(ENV{SC_COPYRIGHT_MESSAGE} DISABLE)
run(${WORK_DIR}/consumer/own_sc_main)
if(NOT last_output MATCHES "own_sc_main: ok")
    message(FATAL_ERROR "the user's own sc_main on the installed model failed: ${last_output}")
endif()
run(${WORK_DIR}/consumer/trace_consumer)
if(NOT last_output MATCHES "trace_consumer: ok")
    message(FATAL_ERROR "the tracing test on the installed headers failed: ${last_output}")
endif()
# pkg-config: the plain C compiler line a Makefile would use.
set(ENV{PKG_CONFIG_PATH} ${WORK_DIR}/prefix/lib/pkgconfig)
run(pkg-config --cflags --libs revolver)
string(STRIP "${last_output}" flags)
separate_arguments(flags UNIX_COMMAND "${flags}")
separate_arguments(san UNIX_COMMAND "${SANITIZE_FLAGS}")
separate_arguments(c_link UNIX_COMMAND "${C_LINK_FLAGS}")
run(${C_COMPILER} ${san} ${c_link} ${SOURCE_DIR}/host/examples/render_minimal.c ${flags}
    -o ${WORK_DIR}/pc_example)
run(${WORK_DIR}/pc_example)
if(NOT last_output MATCHES "render_minimal: ok")
    message(FATAL_ERROR "the pkg-config build did not say ok: ${last_output}")
endif()
# A C-only project: the driver with a HAL of its own, no C++ compiler enabled.
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install/c_only -B ${WORK_DIR}/c_only -G Ninja
    -DCMAKE_C_COMPILER=${C_COMPILER} -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix
    -DREVOLVER_FIRMWARE=${SOURCE_DIR}/host/examples/firmware_over_socket.c
    -DCMAKE_DISABLE_FIND_PACKAGE_glm=ON -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON
    # The driver component needs neither SystemC (found through pkg-config) nor oneTBB.
    -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON -DCMAKE_DISABLE_FIND_PACKAGE_TBB=ON
    "-DCMAKE_C_FLAGS=${SANITIZE_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${SANITIZE_FLAGS}")
run(${CMAKE_COMMAND} --build ${WORK_DIR}/c_only)
run(${WORK_DIR}/c_only/driver_only)
if(NOT last_output MATCHES "driver_only: ok")
    message(FATAL_ERROR "the C-only consumer did not say ok: ${last_output}")
endif()
# A C-only project (no C++ enabled) that links the platform itself: the package brings the C++
# runtime.
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install/c_vp -B ${WORK_DIR}/c_vp -G Ninja
    -DCMAKE_C_COMPILER=${C_COMPILER} -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DREVOLVER_EXAMPLE=${SOURCE_DIR}/host/examples/render_minimal.c
    -DCMAKE_DISABLE_FIND_PACKAGE_glm=ON -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON
    # The C linker links the C++ libraries: clang's needs UBSan's C++ part asked for (on the
    # example only: CMake's check of the C compiler links no C++ runtime).
    "-DREVOLVER_C_LINK_FLAGS=${C_LINK_FLAGS}"
    "-DCMAKE_C_FLAGS=${SANITIZE_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${SANITIZE_FLAGS}")
run(${CMAKE_COMMAND} --build ${WORK_DIR}/c_vp)
run(${WORK_DIR}/c_vp/render_minimal_c)
if(NOT last_output MATCHES "render_minimal: ok")
    message(FATAL_ERROR "the C-only platform consumer did not say ok: ${last_output}")
endif()
# Firmware as its own process against the installed runner: the runner's first line says it
# listens, then the firmware (the driver library only) renders through it, and the runner stops
# after that one client and prints its report.
set(vp_socket unix:${WORK_DIR}/vp.sock)
execute_process(
    COMMAND ${WORK_DIR}/prefix/bin/revolver vp --listen ${vp_socket} --clients 1 --nodes 64
    COMMAND sh -c "head -n 1 > /dev/null && exec ${WORK_DIR}/c_only/firmware_over_socket ${vp_socket}"
    RESULTS_VARIABLE vp_results OUTPUT_VARIABLE vp_out ERROR_VARIABLE vp_err TIMEOUT 120)
if(NOT vp_results STREQUAL "0;0" OR NOT vp_out MATCHES "firmware_over_socket: ok")
    message(FATAL_ERROR "firmware over the installed runner failed (${vp_results}):\n${vp_out}\n${vp_err}")
endif()
message(STATUS "over the installed runner: ${vp_out}")
message(STATUS "installed package: find_package (C++ and C-only) and pkg-config builds ran ok")
