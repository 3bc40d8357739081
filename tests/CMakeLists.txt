find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# Shared harness: our own main() (SystemC's libsystemc.so also defines one; an object file wins).
add_library(rv_test_support STATIC support/test_main.cpp support/fake_hal.cpp)
target_include_directories(rv_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rv_test_support PUBLIC GTest::gtest revolver_driver revolver_vp
    revolver_plain
    PRIVATE revolver_warnings)

set(RV_SOURCE_DIR ${PROJECT_SOURCE_DIR})
# Every test runs the platform with a TLM-2.0 base-protocol checker in each socket binding
# (model/common/protocol_checker.h): a broken rule aborts the test that broke it. This is the
# environment of the tests that are not GoogleTest programs.
set(RV_TEST_ENVIRONMENT "SC_COPYRIGHT_MESSAGE=DISABLE;REVOLVER_PROTOCOL_CHECK=1")

# rv_add_test(<name> LABEL <label> SOURCES <files...>)
function(rv_add_test name)
    cmake_parse_arguments(T "" "LABEL" "SOURCES" ${ARGN})
    add_executable(${name} ${T_SOURCES})
    target_link_libraries(${name} PRIVATE rv_test_support revolver_warnings)
    target_compile_definitions(${name} PRIVATE RV_SOURCE_DIR="${RV_SOURCE_DIR}")
    gtest_discover_tests(${name}
        DISCOVERY_TIMEOUT 60
        PROPERTIES LABELS ${T_LABEL} TIMEOUT 300 ENVIRONMENT "SC_COPYRIGHT_MESSAGE=DISABLE")
    # (gtest_discover_tests splits a list value: support/test_main.cpp sets the checker's
    # REVOLVER_PROTOCOL_CHECK=1 for these programs and what they run.)
endfunction()

# The register header compiles as C11 and as C++17, and the docs are generated from it.
add_executable(regmap_doc regs/regmap_doc.cpp)
target_link_libraries(regmap_doc PRIVATE revolver_model revolver_sc_main_stub revolver_warnings)
add_custom_target(update-docs
    COMMAND regmap_doc > ${PROJECT_SOURCE_DIR}/docs/register-map.md
    COMMENT "Regenerating docs/register-map.md from revolver_regs.h")
rv_add_test(regs_test LABEL unit SOURCES regs/regs_c11.c regs/regs_cxx17_test.cpp
    regs/docs_match_header_test.cpp)
target_link_libraries(regs_test PRIVATE revolver_model revolver_sc_main_stub)
target_compile_definitions(regs_test PRIVATE RV_REGMAP_DOC_EXE="$<TARGET_FILE:regmap_doc>")
add_dependencies(regs_test regmap_doc)

rv_add_test(model_scu_test LABEL model SOURCES model/scu_test.cpp)
rv_add_test(model_bus_test LABEL model SOURCES model/system_bus_test.cpp)
rv_add_test(driver_test LABEL driver SOURCES driver/open_test.cpp driver/misuse_test.cpp
    driver/mode_check_test.cpp driver/upload_sequence_test.cpp driver/lut_sequence_test.cpp
    driver/render_sequence_test.cpp driver/preintegrate_test.cpp)
rv_add_test(e2e_upload_test LABEL e2e SOURCES e2e/upload_trace_test.cpp)
rv_add_test(e2e_upload_banks_test LABEL e2e SOURCES e2e/upload_banks_test.cpp)
rv_add_test(e2e_render_test LABEL e2e SOURCES e2e/render_test.cpp)
rv_add_test(e2e_vp_vs_plain_test LABEL e2e SOURCES e2e/vp_vs_plain_test.cpp)
# DICOM slices written with GDCM, as the loader reads them (tests/support/dicom_writer.h).
add_library(rv_dicom_writer STATIC support/dicom_writer.cpp)
target_include_directories(rv_dicom_writer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(rv_dicom_writer SYSTEM PRIVATE ${GDCM_INCLUDE_DIRS})
target_link_libraries(rv_dicom_writer PRIVATE gdcmMSFF revolver_warnings)
rv_add_test(host_files_test LABEL host SOURCES host/volume_io_test.cpp
    host/volume_nrrd_space_test.cpp host/volume_wide_test.cpp host/volume_dicom_test.cpp host/scene_shading_test.cpp host/scene_placement_test.cpp host/lut_import_test.cpp
    host/scene_test.cpp
    host/compare_test.cpp host/phantom_test.cpp host/fuzz_findings_test.cpp)
target_link_libraries(host_files_test PRIVATE revolver_host rv_dicom_writer ZLIB::ZLIB glm::glm)
rv_add_test(host_cli_test LABEL host SOURCES host/cli_test.cpp host/cli_export_test.cpp
    host/cli_outputs_test.cpp host/cli_overrides_test.cpp host/cli_help_test.cpp
    host/cli_volume_hints_test.cpp host/cli_presets_test.cpp host/cli_dicom_test.cpp
    host/cli_memory_test.cpp host/cli_determinism_test.cpp host/cli_faults_test.cpp
    host/cli_classification_test.cpp host/cli_speed_error_test.cpp)
target_link_libraries(host_cli_test PRIVATE rv_dicom_writer nlohmann_json::nlohmann_json OpenEXR::OpenEXR)
target_compile_definitions(host_cli_test PRIVATE RV_REVOLVER_EXE="$<TARGET_FILE:revolver>")
add_dependencies(host_cli_test revolver)
rv_add_test(e2e_analytic_test LABEL e2e SOURCES e2e/analytic_test.cpp)
rv_add_test(model_compositing_test LABEL model SOURCES model/compositing_test.cpp)
rv_add_test(e2e_shading_test LABEL e2e SOURCES e2e/shading_test.cpp)
rv_add_test(e2e_gradient_shading_test LABEL e2e SOURCES e2e/gradient_shading_test.cpp)
target_link_libraries(e2e_gradient_shading_test PRIVATE revolver_reference)
# The viewer (revolver serve) in Debian's chromium through Playwright, and its JSON API; skipped
# (77) without build/venv-browser (scripts/ensure-browser-venv.sh, run by scripts/test.sh).
add_test(NAME Browser.Viewer COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/run.sh $<TARGET_FILE:revolver>)
set_tests_properties(Browser.Viewer PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 600
    ENVIRONMENT "${RV_TEST_ENVIRONMENT}")
# The Python package's tests (tests/python, pytest in build/venv-python against build/python and
# the built revolver), in the release pass only (REVOLVER_PYTHON: the environment was found).
if(REVOLVER_PYTHON)
    add_test(NAME Python.Package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/run.sh
        ${PROJECT_BINARY_DIR}/python $<TARGET_FILE:revolver>)
    set_tests_properties(Python.Package PROPERTIES LABELS python TIMEOUT 600
        ENVIRONMENT "${RV_TEST_ENVIRONMENT}")
endif()
# The C example runs end to end through the driver (it exits non-zero on any driver error).
add_test(NAME Example.OwnScMain COMMAND own_sc_main)
set_tests_properties(Example.OwnScMain PROPERTIES LABELS host TIMEOUT 120
    ENVIRONMENT "${RV_TEST_ENVIRONMENT}" PASS_REGULAR_EXPRESSION "own_sc_main: ok")
add_test(NAME Example.RenderMinimal COMMAND render_minimal)
set_tests_properties(Example.RenderMinimal PROPERTIES LABELS host TIMEOUT 120
    ENVIRONMENT "${RV_TEST_ENVIRONMENT}" PASS_REGULAR_EXPRESSION "render_minimal: ok")
rv_add_test(e2e_timing_test LABEL e2e SOURCES e2e/timing_test.cpp)
rv_add_test(e2e_bank_conflict_test LABEL e2e SOURCES e2e/bank_conflict_test.cpp)
rv_add_test(model_reference_test LABEL model SOURCES model/reference_test.cpp)
target_link_libraries(model_reference_test PRIVATE revolver_reference)
rv_add_test(e2e_accuracy_test LABEL e2e SOURCES e2e/accuracy_test.cpp)
target_link_libraries(e2e_accuracy_test PRIVATE revolver_reference)
rv_add_test(e2e_hard_cases_test LABEL e2e SOURCES e2e/hard_cases_test.cpp)
target_link_libraries(e2e_hard_cases_test PRIVATE revolver_reference)
rv_add_test(e2e_spacing_test LABEL e2e SOURCES e2e/spacing_test.cpp)
rv_add_test(e2e_real_data_test LABEL e2e SOURCES e2e/real_data_test.cpp)
target_link_libraries(e2e_real_data_test PRIVATE revolver_host)
rv_add_test(e2e_cut_plane_test LABEL e2e SOURCES e2e/cut_plane_test.cpp)
rv_add_test(e2e_cross_section_test LABEL e2e SOURCES e2e/cross_section_test.cpp)
# cmake --install, then the C example built out of tree against the installed package.
if(REVOLVER_SANITIZE)
    set(rv_sanitize_flags "-fsanitize=address,undefined")
    set(rv_c_link_flags "")
    # The pkg-config line links the C++ libraries with the C compiler: clang's then needs the
    # C++ part of UBSan's runtime asked for (GCC's libubsan holds it).
    if(CMAKE_C_COMPILER_ID STREQUAL "Clang")
        set(rv_c_link_flags "-fsanitize-link-c++-runtime")
    endif()
else()
    set(rv_sanitize_flags "")
endif()
add_test(NAME Install.OutOfTreeExample COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test -DC_COMPILER=${CMAKE_C_COMPILER}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    "-DSANITIZE_FLAGS=${rv_sanitize_flags}" "-DC_LINK_FLAGS=${rv_c_link_flags}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run.cmake)
set_tests_properties(Install.OutOfTreeExample PROPERTIES LABELS host TIMEOUT 300
    ENVIRONMENT "${RV_TEST_ENVIRONMENT}")
# Ray tracing: the pure functions and the normals (plain renderer) without the platform; the
# platform against the plain renderer, its hard cases, and the driver's refusals.
rv_add_test(model_raytrace_equations_test LABEL model SOURCES model/raytrace_equations_test.cpp)
rv_add_test(model_raytrace_normals_test LABEL model SOURCES model/raytrace_normals_test.cpp)
rv_add_test(e2e_raytrace_test LABEL e2e SOURCES e2e/raytrace_test.cpp)
target_link_libraries(e2e_raytrace_test PRIVATE revolver_host)
rv_add_test(e2e_raytrace_hard_cases_test LABEL e2e SOURCES e2e/raytrace_hard_cases_test.cpp)
target_link_libraries(e2e_raytrace_hard_cases_test PRIVATE revolver_host)
rv_add_test(e2e_raytrace_driver_test LABEL e2e SOURCES e2e/raytrace_driver_test.cpp)
# Unit test benches: each builds its unit alone with the test initiators and recording targets
# of support/unit_bench.h.
rv_add_test(model_reg_test LABEL model SOURCES model/reg_test.cpp)
rv_add_test(model_link_monitor_test LABEL model SOURCES model/link_monitor_test.cpp)
rv_add_test(model_protocol_checker_test LABEL model SOURCES model/protocol_checker_test.cpp)
rv_add_test(e2e_protocol_check_test LABEL e2e SOURCES e2e/protocol_check_test.cpp)
rv_add_test(e2e_determinism_test LABEL e2e SOURCES e2e/determinism_test.cpp)
rv_add_test(e2e_frame_abort_test LABEL e2e SOURCES e2e/frame_abort_test.cpp)
rv_add_test(e2e_fault_injection_test LABEL e2e SOURCES e2e/fault_injection_test.cpp)
rv_add_test(model_frame_buffer_test LABEL model SOURCES model/frame_buffer_test.cpp)
rv_add_test(model_ray_generator_test LABEL model SOURCES model/ray_generator_test.cpp)
rv_add_test(model_vmu_array_test LABEL model SOURCES model/vmu_array_test.cpp)
rv_add_test(model_c_alpha_lut_test LABEL model SOURCES model/c_alpha_lut_test.cpp)
rv_add_test(model_vcp_tree_test LABEL model SOURCES model/vcp_tree_test.cpp)
rv_add_test(model_shading_unit_test LABEL model SOURCES model/shading_unit_test.cpp)
rv_add_test(e2e_platform_test LABEL e2e SOURCES e2e/platform_test.cpp)
rv_add_test(e2e_render_trace_test LABEL e2e SOURCES e2e/render_trace_test.cpp)
rv_add_test(model_kernels_test LABEL model SOURCES model/kernels_test.cpp)
# The simulator's acceleration: kernels (sparse tree, clear ranges, visible slabs) and renders
# (every mode the same bits fast and exhaustive, on 1 and 2 threads; early termination's bound).
rv_add_test(model_acceleration_test LABEL model SOURCES model/acceleration_test.cpp)
rv_add_test(model_brick_grid_test LABEL model SOURCES model/brick_grid_test.cpp)
rv_add_test(model_executor_test LABEL model SOURCES model/executor_test.cpp)
rv_add_test(model_clip_samples_test LABEL model SOURCES model/clip_samples_test.cpp)
rv_add_test(model_raygen_geometry_test LABEL model SOURCES model/raygen_geometry_test.cpp)
rv_add_test(model_slice_walk_test LABEL model SOURCES model/slice_walk_test.cpp)
rv_add_test(e2e_two_platforms_test LABEL e2e SOURCES e2e/two_platforms_test.cpp)
rv_add_test(e2e_handles_test LABEL e2e SOURCES e2e/handles_test.cpp)
rv_add_test(e2e_trace_api_test LABEL e2e SOURCES e2e/trace_api_test.cpp)
rv_add_test(e2e_acceleration_test LABEL e2e SOURCES e2e/acceleration_test.cpp)
rv_add_test(e2e_preintegrated_test LABEL e2e SOURCES e2e/preintegrated_test.cpp)
target_link_libraries(e2e_preintegrated_test PRIVATE revolver_reference)
# The standalone runner (revolver vp --listen): the driver's device-level tests through both
# HAL ports, and clients that break the protocol.
rv_add_test(e2e_driver_device_test LABEL e2e SOURCES e2e/driver_device_test.cpp)
target_link_libraries(e2e_driver_device_test PRIVATE nlohmann_json::nlohmann_json)
rv_add_test(host_vp_runner_test LABEL host SOURCES host/vp_runner_test.cpp)
target_link_libraries(host_vp_runner_test PRIVATE nlohmann_json::nlohmann_json)
# Its raw clients parse addresses and encode headers as the driver does.
target_include_directories(host_vp_runner_test PRIVATE ${PROJECT_SOURCE_DIR}/driver/src)
target_compile_definitions(host_vp_runner_test PRIVATE
    RV_FIRMWARE_EXE="$<TARGET_FILE:firmware_over_socket>"
    RV_RENDER_MINIMAL_EXE="$<TARGET_FILE:render_minimal>")
add_dependencies(host_vp_runner_test firmware_over_socket render_minimal)
foreach(t e2e_driver_device_test host_vp_runner_test)
    target_compile_definitions(${t} PRIVATE RV_REVOLVER_EXE="$<TARGET_FILE:revolver>")
    add_dependencies(${t} revolver)
endforeach()

# The libFuzzer harnesses and their corpora (clang builds with REVOLVER_FUZZ).
if(REVOLVER_FUZZ)
    add_subdirectory(fuzz)
endif()
