# The host library: scenes (the top level; the volume and LUT; the camera and mode), volume
# files (one source per format; DICOM series through GDCM), phantoms, images.
add_library(revolver_host STATIC revolver/phantom.cpp revolver/phantom_shepp_logan.cpp
    revolver/image_writer.cpp
    revolver/volume_io.cpp revolver/volume_file_support.cpp revolver/volume_raw.cpp
    revolver/volume_nrrd.cpp revolver/volume_nifti.cpp revolver/volume_metaimage.cpp revolver/volume_wide.cpp
    revolver/volume_dicom.cpp revolver/volume_dicom_child.cpp revolver/dicom_child_wire.cpp revolver/dicom_checks.cpp revolver/memory_budget.cpp
    revolver/volume_transforms.cpp revolver/scene.cpp revolver/scene_volume.cpp
    revolver/scene_camera.cpp revolver/scene_placement.cpp revolver/lut_presets.cpp revolver/lut_import.cpp
    revolver/image_compare.cpp)
target_include_directories(revolver_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/revolver)
target_link_libraries(revolver_host
    PUBLIC revolver_regs revolver_driver nlohmann_json::nlohmann_json
    PRIVATE revolver_warnings OpenEXR::OpenEXR OpenEXR::OpenEXRCore PNG::PNG ZLIB::ZLIB GIF::GIF glm::glm gdcmMSFF
    PkgConfig::TURBOJPEG)
# GDCM's imported targets carry no include folder.
target_include_directories(revolver_host SYSTEM PRIVATE ${GDCM_INCLUDE_DIRS})

# What the revolver program and the Python package share: the session with the machine, atomic
# outputs, reports, and a scene loaded, put into the machine and rendered (also by the reference).
add_library(revolver_frontend STATIC revolver/session.cpp revolver/atomic_outputs.cpp
    revolver/report.cpp revolver/scene_frames.cpp)
target_include_directories(revolver_frontend PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/revolver)
target_link_libraries(revolver_frontend PUBLIC revolver_host revolver_driver revolver_vp
    revolver_plain revolver_reference nlohmann_json::nlohmann_json PRIVATE revolver_warnings)

# The revolver program: main.cpp wires the command line; one source per subcommand group.
add_executable(revolver revolver/main.cpp revolver/render_commands.cpp
    revolver/bench_commands.cpp revolver/paper_table_command.cpp revolver/reference_commands.cpp
    revolver/data_commands.cpp revolver/export_command.cpp revolver/vp_runner.cpp
    revolver/vp_connection.cpp revolver/viewer_platform.cpp revolver/viewer_api.cpp
    revolver/serve_command.cpp)
target_link_libraries(revolver PRIVATE revolver_frontend revolver_host revolver_driver revolver_vp
    revolver_plain revolver_reference revolver_warnings CLI11::CLI11 nlohmann_json::nlohmann_json
    glm::glm)
target_compile_definitions(revolver PRIVATE REVOLVER_VERSION="${PROJECT_VERSION}"
    REVOLVER_WEB_DIR="${CMAKE_CURRENT_SOURCE_DIR}/web")
# The viewer's server (revolver serve): Debian's cpp-httplib, a compiled library.
target_link_libraries(revolver PRIVATE PkgConfig::HTTPLIB)
install(FILES web/index.html web/viewer.js web/viewer.css
    DESTINATION ${CMAKE_INSTALL_DATADIR}/revolver/web)
# The runner parses its --listen address as the driver's socket HAL does (one address form).
target_include_directories(revolver PRIVATE ${PROJECT_SOURCE_DIR}/driver/src)

# The smallest host program: C, driver API only.
add_executable(render_minimal examples/render_minimal.c)
target_link_libraries(render_minimal PRIVATE revolver_driver revolver_vp revolver_warnings)

# A SystemC top level of the user's own: the platform, a test bench on the host bus, the C
# driver inside the simulation (docs/systemc-library.md). Its own sc_main: no stub.
add_executable(own_sc_main examples/own_sc_main.cpp)
target_link_libraries(own_sc_main PRIVATE revolver_model revolver_driver revolver_warnings)

# Firmware as its own process, against `revolver vp --listen` (docs/vp-protocol.md): C, the
# driver library only, no SystemC.
add_executable(firmware_over_socket examples/firmware_over_socket.c)
target_link_libraries(firmware_over_socket PRIVATE revolver_driver revolver_warnings)

# The Python package (docs/python.md).
if(REVOLVER_PYTHON)
    add_subdirectory(python)
endif()
