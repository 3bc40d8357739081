# A C-only project outside the tree (no C++ compiler enabled) that links the installed virtual
# platform: the package must bring the C++ runtime the platform needs (issue 15, defect 5).
cmake_minimum_required(VERSION 3.25)
project(revolver_c_vp_consumer C)
find_package(revolver 0.2 CONFIG REQUIRED)
add_executable(render_minimal_c ${REVOLVER_EXAMPLE})
target_link_libraries(render_minimal_c PRIVATE revolver::vp revolver::driver)
set_target_properties(render_minimal_c PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
# A sanitizer build's consumer: what the C linker needs besides (clang's UBSan C++ runtime).
if(REVOLVER_C_LINK_FLAGS)
    separate_arguments(rv_c_link UNIX_COMMAND "${REVOLVER_C_LINK_FLAGS}")
    target_link_options(render_minimal_c PRIVATE ${rv_c_link})
endif()
