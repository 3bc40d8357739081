# The stages' per-ray kernels (SystemC-free): the units and the plain renderer both call them.
add_library(revolver_kernels STATIC
    kernels/raygen_kernel.cpp
    kernels/lut_kernel.cpp
    kernels/vcp_kernel.cpp
    kernels/shading_kernel.cpp
    kernels/executor.cpp
    kernels/occupancy.cpp)
target_include_directories(revolver_kernels PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:include/revolver/model>)
# glm and nlohmann_json are header-only and no installed header includes them: build-tree
# requirements only, so that find_package(revolver) needs neither (docs/driver-api.md).
target_link_libraries(revolver_kernels PUBLIC revolver_regs $<BUILD_INTERFACE:glm::glm> TBB::tbb
    PRIVATE revolver_warnings)
# The installed headers are C++17 (std::clamp, and Debian's SystemC is built so): a consumer
# gets the requirement from the package, whatever its compiler's default (clang 14's is C++14).
target_compile_features(revolver_kernels PUBLIC cxx_std_17)

# The SystemC TLM-2.0 model: one file pair per hardware unit, folders by stage (Fig. 2).
add_library(revolver_model STATIC
    common/reg.cpp
    common/mmio_unit.cpp
    common/protocol_checker.cpp
    common/fault_plan.cpp
    common/trace.cpp
    common/perfetto_writer.cpp
    bus/system_bus.cpp
    bus/fault_injector.cpp
    control/scu.cpp
    control/scu_render.cpp
    control/scu_stream.cpp
    raygen/ray_generator.cpp
    voxel/vmu_node.cpp
    voxel/vmu_array.cpp
    voxel/c_alpha_lut.cpp
    pixel/vcp_tree.cpp
    shading/shading_unit.cpp
    frame/frame_buffer.cpp
    host_link/host_bridge.cpp
    platform.cpp)
# Installed: the model's headers under include/revolver/model, for a top level of the user's own
# (docs/systemc-library.md); they include GLM's headers (Debian's libglm-dev), not its target.
target_include_directories(revolver_model PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:include/revolver/model>)
target_link_libraries(revolver_model
    PUBLIC revolver_regs revolver_kernels SystemC::systemc $<BUILD_INTERFACE:glm::glm>
    PRIVATE revolver_warnings $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
# libsystemc.so's main() needs an sc_main. Programs with a main() of their own (every C host
# program through revolver_vp) get ours (sc_main.cpp); a SystemC program of the user's own
# links revolver_model alone and brings its sc_main.
add_library(revolver_sc_main_stub STATIC sc_main.cpp)
target_link_libraries(revolver_sc_main_stub PUBLIC SystemC::systemc PRIVATE revolver_warnings)
target_link_options(revolver_sc_main_stub INTERFACE "LINKER:-u,sc_main")

# The virtual platform's HAL port (C API in host_link/revolver/revolver_vp.h).
add_library(revolver_vp STATIC host_link/vp_hal.cpp host_link/vp_trace.cpp
    host_link/vp_faults.cpp)
target_include_directories(revolver_vp PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/host_link>
    $<INSTALL_INTERFACE:include>)
target_link_libraries(revolver_vp PUBLIC revolver_model revolver_sc_main_stub
    PRIVATE revolver_warnings)
# A C program links it with the C linker, which does not bring the C++ runtime the platform
# (and SystemC) need: the package says so itself.
target_link_libraries(revolver_vp INTERFACE $<$<LINK_LANGUAGE:C>:stdc++>)

# The plain renderer: the same algorithm with no SystemC (functional oracle and speed baseline).
add_library(revolver_plain STATIC plain/plain_renderer.cpp)
target_include_directories(revolver_plain PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(revolver_plain PUBLIC revolver_regs revolver_kernels glm::glm
    PRIVATE revolver_warnings)

# The high-accuracy reference renderer (double, equal small steps, trilinear): the ground truth.
add_library(revolver_reference STATIC reference/reference_renderer.cpp)
target_include_directories(revolver_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(revolver_reference PUBLIC revolver_regs glm::glm PRIVATE revolver_warnings)
