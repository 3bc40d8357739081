# A project outside the tree that uses the installed package, as a user's would.
cmake_minimum_required(VERSION 3.25)
project(revolver_consumer C CXX)
find_package(revolver CONFIG REQUIRED)
add_executable(render_minimal ${REVOLVER_EXAMPLE})
target_link_libraries(render_minimal PRIVATE revolver::vp revolver::driver)
set_target_properties(render_minimal PROPERTIES LINKER_LANGUAGE CXX)
# A user's test on the installed headers: traces in memory (rv_vp_trace_*).
add_executable(trace_consumer ${CMAKE_CURRENT_LIST_DIR}/trace_consumer.c)
target_link_libraries(trace_consumer PRIVATE revolver::vp revolver::driver)
set_target_properties(trace_consumer PROPERTIES LINKER_LANGUAGE CXX)
# A SystemC top level of the user's own on the installed model (its own sc_main).
add_executable(own_sc_main ${REVOLVER_OWN_SC_MAIN})
target_link_libraries(own_sc_main PRIVATE revolver::model revolver::driver)
