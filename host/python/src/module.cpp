// SPDX-License-Identifier: MIT
// The Python package's extension module, revolver._revolver (docs/python.md): the driver's C
// API one to one (device_binding.cpp) and scenes as the CLI reads them (scene_binding.cpp).
// Every error reaches Python as an exception of revolver._errors made here, at the binding's
// edge: driver statuses as DriverError naming the status, scene and volume problems as
// SceneError with the CLI's message.
#include <stdexcept>

#include <pybind11/pybind11.h>

#include "binding_support.h"
#include "scene.h"
#include "session.h"
#include "volume_io.h"

namespace rv::python {

namespace {

exceptions g_errors;

struct status_entry {
    rv_status status;
    const char* name;
};
#define RV_STATUS(name)                                                                            \
    {                                                                                              \
        name, #name                                                                                \
    }
constexpr status_entry k_statuses[] = {
    RV_STATUS(RV_OK),
    RV_STATUS(RV_ERR_NULL),
    RV_STATUS(RV_ERR_BAD_HAL),
    RV_STATUS(RV_ERR_NO_DEVICE),
    RV_STATUS(RV_ERR_BUS),
    RV_STATUS(RV_ERR_TIMEOUT),
    RV_STATUS(RV_ERR_BAD_DIMS),
    RV_STATUS(RV_ERR_BAD_FORMAT),
    RV_STATUS(RV_ERR_BAD_SIZE),
    RV_STATUS(RV_ERR_LUT_SIZE),
    RV_STATUS(RV_ERR_LUT_MISMATCH),
    RV_STATUS(RV_ERR_BAD_VALUE),
    RV_STATUS(RV_ERR_BAD_VIEW),
    RV_STATUS(RV_ERR_NO_VOLUME),
    RV_STATUS(RV_ERR_NO_LUT),
    RV_STATUS(RV_ERR_NO_VIEW),
    RV_STATUS(RV_ERR_BUSY),
    RV_STATUS(RV_ERR_NOT_STARTED),
    RV_STATUS(RV_ERR_NO_FRAME),
    RV_STATUS(RV_ERR_DEVICE),
    RV_STATUS(RV_ERR_UNSUPPORTED),
    RV_STATUS(RV_ERR_NO_MEMORY),
    RV_STATUS(RV_ERR_NO_RAYTRACE),
    RV_STATUS(RV_ERR_BAD_HANDLE),
    RV_STATUS(RV_ERR_LOST_IRQ),
    RV_STATUS(RV_ERR_UPLOAD_CORRUPT),
    RV_STATUS(RV_ERR_BANK_CORRUPT),
};
#undef RV_STATUS

// Sets the Python error to cls(*args).
void raise_python(const py::object& cls, const py::tuple& args)
{
    const py::object instance = cls(*args);
    PyErr_SetObject(cls.ptr(), instance.ptr());
}

void raise_driver_error(rv_status st, const std::string& call, const std::string& detail = "")
{
    const std::string text = std::string(rv_status_str(st)) + (detail.empty() ? "" : ": " + detail);
    raise_python(g_errors.driver_error,
                 py::make_tuple(call, status_name(st), static_cast<int>(st), text));
}

} // namespace

std::string status_name(rv_status st)
{
    for (const status_entry& e : k_statuses)
        if (e.status == st) return e.name;
    return "RV_STATUS_" + std::to_string(static_cast<int>(st));
}

const exceptions& errors()
{
    return g_errors;
}

void check_status(rv_status st, const char* call)
{
    if (st == RV_OK) return;
    raise_driver_error(st, call);
    throw py::error_already_set();
}

void check_status(rv_status st, const char* call, const std::string& detail)
{
    if (st == RV_OK) return;
    raise_driver_error(st, call, detail);
    throw py::error_already_set();
}

void check_python_signals()
{
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

} // namespace rv::python

PYBIND11_MODULE(_revolver, m)
{
    namespace py = pybind11;
    using namespace rv::python;
    m.doc() = "ReVolver virtual platform: the C driver's API and scenes (docs/python.md)";
    const py::module_ errs = py::module_::import("revolver._errors");
    g_errors = exceptions{errs.attr("Error"), errs.attr("DriverError"), errs.attr("SceneError")};
    py::list names;
    for (const status_entry& e : k_statuses) names.append(e.name);
    m.attr("STATUS_NAMES") = names;
    m.attr("API_VERSION") = RV_API_VERSION;
    // The CLI's errors, translated where they leave C++ (never across SystemC's stacks: the
    // platform has returned to the caller when any of these is thrown).
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const rv::cli::driver_error& e) {
            // "call: text" as the CLI prints it; the call is what precedes the first colon.
            const std::string what = e.what();
            raise_driver_error(e.status, what.substr(0, what.find(':')));
        } catch (const rv::host::scene_error& e) {
            raise_python(g_errors.scene_error, py::make_tuple(e.what()));
        } catch (const rv::host::volume_error& e) {
            raise_python(g_errors.scene_error, py::make_tuple(e.what()));
        } catch (const rv::cli::run_error& e) {
            raise_python(g_errors.error, py::make_tuple(e.what()));
        }
    });
    bind_device(m);
    bind_scene(m);
    bind_images(m);
}
