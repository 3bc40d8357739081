# The register map, shared by the model and the driver (plain C, also valid C++17).
add_library(revolver_regs INTERFACE)
target_include_directories(revolver_regs INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)

# The firmware-style driver: C11, reaches the device only through revolver_hal.h.
add_library(revolver_driver STATIC
    src/rv_device.c
    src/rv_handles.c
    src/rv_volume.c
    src/rv_lut.c
    src/rv_preintegrate.c
    src/rv_mode.c
    src/rv_render.c
    src/rv_status.c
    src/rv_socket_address.c
    src/rv_socket_hal.c)
target_link_libraries(revolver_driver PUBLIC revolver_regs PRIVATE revolver_warnings m)
set_target_properties(revolver_driver PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
