cmake_minimum_required(VERSION 3.25)
project(revolver VERSION 0.2.0 LANGUAGES C CXX)

# Debian's libsystemc was built as C++17: its link-time symbol sc_api_version_2_3_4_cxx201703L
# only resolves when the model is compiled as C++17 (docs/design.md).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The same bits on every processor: no a * b + c fused into one rounding unless the source asks
# (GCC contracts by default where the instruction set has fused multiply-adds: -march=haswell,
# AVX-512, arm64). A no-op for x86-64's baseline, which has none.
add_compile_options(-ffp-contract=off)

option(REVOLVER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(REVOLVER_BUILD_TESTS "Build the tests" ON)
# The libFuzzer harnesses (tests/fuzz, docs/reliability.md): clang only, with the sanitizers.
option(REVOLVER_FUZZ "Build the libFuzzer harnesses (clang, implies REVOLVER_SANITIZE)" OFF)
if(REVOLVER_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "REVOLVER_FUZZ needs clang (libFuzzer): CC=clang CXX=clang++ cmake ...")
    endif()
    set(REVOLVER_SANITIZE ON)
endif()
# The Python package (host/python): on where pybind11 and Python's headers are found, never in
# the sanitizer build (an extension with ASan needs its runtime preloaded into Python).
option(REVOLVER_PYTHON "Build the Python package's extension module" ON)

find_package(PkgConfig REQUIRED)
pkg_check_modules(SystemC REQUIRED IMPORTED_TARGET GLOBAL systemc>=2.3.4)
add_library(SystemC::systemc ALIAS PkgConfig::SystemC)
find_package(glm CONFIG REQUIRED)
find_package(OpenEXR 3.1 CONFIG REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(GIF REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED) # the simulator's threads (model/kernels/executor.h)
find_package(GDCM 3 CONFIG REQUIRED) # DICOM series (host/revolver/volume_dicom.cpp)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib) # revolver serve
pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg) # the viewer's previews
if(REVOLVER_PYTHON AND NOT REVOLVER_SANITIZE)
    # The package's virtual environment (scripts/ensure-python-venv.sh): Debian's Python, whose
    # headers python3-dev installs, and pybind11 from PyPI (2.12 and later know numpy 2).
    set(revolver_venv ${PROJECT_SOURCE_DIR}/build/venv-python)
    if(NOT DEFINED Python_EXECUTABLE AND EXISTS ${revolver_venv}/bin/python)
        set(Python_EXECUTABLE ${revolver_venv}/bin/python)
    endif()
    find_package(Python 3.11 COMPONENTS Interpreter Development.Module)
    if(Python_FOUND AND NOT DEFINED pybind11_DIR)
        execute_process(COMMAND ${Python_EXECUTABLE} -m pybind11 --cmakedir
            OUTPUT_VARIABLE revolver_pybind11_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
        if(revolver_pybind11_dir)
            set(pybind11_DIR ${revolver_pybind11_dir} CACHE PATH "pybind11's CMake package")
        endif()
    endif()
    find_package(pybind11 2.12 CONFIG)
    if(NOT Python_FOUND OR NOT pybind11_FOUND)
        message(STATUS "Python package: off (no Python 3.11 with pybind11 >= 2.12: run "
                       "scripts/ensure-python-venv.sh)")
        set(REVOLVER_PYTHON OFF)
    else()
        # The static libraries go into the extension module: position-independent code, without
        # the interposition that would keep GCC from inlining across the model's functions.
        set(CMAKE_POSITION_INDEPENDENT_CODE ON)
        add_compile_options(-fno-semantic-interposition)
    endif()
else()
    set(REVOLVER_PYTHON OFF)
endif()

# Project code builds warning-free; dependencies come in as system headers.
add_library(revolver_warnings INTERFACE)
target_compile_options(revolver_warnings INTERFACE -Wall -Wextra)
if(REVOLVER_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                        -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs) # before the units' install rules
add_subdirectory(driver)
add_subdirectory(model)
add_subdirectory(host)

# cmake --install: the driver and the virtual platform (static libraries, headers), the
# revolver program, a CMake package (find_package(revolver): revolver::driver, revolver::vp)
# and a pkg-config file (revolver.pc).
include(CMakePackageConfigHelpers)
# Two export sets: the driver alone (C11, no SystemC: find_package(revolver COMPONENTS driver))
# and the platform on top of it.
install(TARGETS revolver_regs revolver_driver revolver_warnings
    EXPORT revolverDriverTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS revolver_kernels revolver_model revolver_sc_main_stub revolver_vp
    EXPORT revolverTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES driver/include/revolver/revolver.h driver/include/revolver/revolver_regs.h
    driver/include/revolver/revolver_hal.h driver/include/revolver/revolver_socket_hal.h
    driver/include/revolver/revolver_vp_protocol.h model/host_link/revolver/revolver_vp.h
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/revolver)
install(TARGETS revolver RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The model's C++ headers, for a SystemC top level of the user's own (docs/systemc-library.md).
install(DIRECTORY model/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/revolver/model
    FILES_MATCHING PATTERN "*.h")
# The docs the headers name (docs/*.md), with their pictures: share/doc/revolver.
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}
    FILES_MATCHING PATTERN "*.md" PATTERN "*.png" PATTERN "*.csv")
set_target_properties(revolver_driver PROPERTIES EXPORT_NAME driver)
set_target_properties(revolver_vp PROPERTIES EXPORT_NAME vp)
set_target_properties(revolver_model PROPERTIES EXPORT_NAME model)
set_target_properties(revolver_sc_main_stub PROPERTIES EXPORT_NAME sc_main_stub)
set_target_properties(revolver_regs PROPERTIES EXPORT_NAME regs)
set_target_properties(revolver_kernels PROPERTIES EXPORT_NAME kernels)
set_target_properties(revolver_warnings PROPERTIES EXPORT_NAME warnings)
install(EXPORT revolverDriverTargets NAMESPACE revolver::
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/revolver)
install(EXPORT revolverTargets NAMESPACE revolver::
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/revolver)
configure_package_config_file(cmake/revolverConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/revolverConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/revolver)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/revolverConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/revolverConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/revolverConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/revolver)
file(RELATIVE_PATH RV_PC_TO_PREFIX "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
configure_file(cmake/revolver.pc.in ${CMAKE_CURRENT_BINARY_DIR}/revolver.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/revolver.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
if(REVOLVER_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
