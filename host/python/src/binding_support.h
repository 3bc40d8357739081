// SPDX-License-Identifier: MIT
// What the Python binding's parts share (host/python/src): the exceptions every driver status
// and scene problem becomes at the binding's edge, the status names, and the wait loop that
// keeps Ctrl-C working while the platform runs without the GIL.
#ifndef RV_PYTHON_BINDING_SUPPORT_H
#define RV_PYTHON_BINDING_SUPPORT_H

#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "revolver/revolver.h"

namespace rv::python {

namespace py = pybind11;

// "RV_ERR_BAD_VIEW" for RV_ERR_BAD_VIEW; "RV_STATUS_<n>" for a number the header does not name.
std::string status_name(rv_status st);

// Raises revolver.DriverError ("call: RV_ERR_...: text", with .status and .call) unless RV_OK.
void check_status(rv_status st, const char* call);
// The same with what the call said of the error (rv_check_mode's field and reason) after the
// status's text.
void check_status(rv_status st, const char* call, const std::string& detail);

// The exception classes (revolver.Error and its subclasses), made by the module's init.
struct exceptions {
    py::object error, driver_error, scene_error;
};
const exceptions& errors();

// Raised from C++ when Python has a pending exception (Ctrl-C's KeyboardInterrupt): the
// binding's edge turns it back into that exception.
struct python_signal {};

// Whether a numpy dtype is an integer of this kind ('u', 'i') and size, in either byte order (the
// arrays are then converted to this host's order: a file's big-endian data as nibabel gives it).
inline bool is_type(const py::dtype& dt, char kind, py::ssize_t bytes)
{
    return dt.kind() == kind && dt.itemsize() == bytes;
}

// PyErr_CheckSignals with the GIL held; throws py::error_already_set when a handler raised.
void check_python_signals();

// An N x 5 float array (r, g, b, opacity, refractive_index) as the driver's LUT entries; a
// ValueError naming `call` for another shape. N is left to the driver to check.
using lut_array = py::array_t<float, py::array::c_style | py::array::forcecast>;
std::vector<rv_lut_entry> lut_entries_of(const lut_array& table, const char* call);
// The table's pointer for the driver: an empty table is then RV_ERR_LUT_SIZE, as its count
// says, not RV_ERR_NULL.
inline const rv_lut_entry* lut_pointer(const std::vector<rv_lut_entry>& entries)
{
    static const rv_lut_entry none{};
    return entries.empty() ? &none : entries.data();
}

// A JSON value as the Python object json.loads makes of it (a report as a dict).
py::object json_to_python(const nlohmann::json& j);
// An RGBA frame (row 0 at the top) as a height x width x 4 float32 array.
py::array_t<float> image_array(const std::vector<float>& rgba, uint32_t w, uint32_t h);

void bind_driver_types(py::module_& m);
void bind_driver_checks(py::module_& m);
void bind_device(py::module_& m);
void bind_scene(py::module_& m);
void bind_images(py::module_& m);

} // namespace rv::python

#endif
