# A C-only project outside the tree (no C++ compiler enabled) that links the installed driver
# with its own HAL, as firmware for a board of its own would.
cmake_minimum_required(VERSION 3.25)
project(revolver_c_consumer C)
find_package(revolver 0.2 CONFIG REQUIRED COMPONENTS driver) # no SystemC needed
add_executable(driver_only driver_only.c)
target_link_libraries(driver_only PRIVATE revolver::driver)
set_target_properties(driver_only PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
# Firmware as its own process: the socket HAL, against `revolver vp --listen`.
add_executable(firmware_over_socket ${REVOLVER_FIRMWARE})
target_link_libraries(firmware_over_socket PRIVATE revolver::driver)
set_target_properties(firmware_over_socket PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
