// SPDX-License-Identifier: MIT
// The driver's checks that need no device (rv_check_lut, rv_check_mode, rv_status_str) as
// revolver.check_lut, check_mode and status_str (docs/python.md, "Driver level"), and the LUT
// table conversion load_lut shares with them.
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "binding_support.h"
#include "revolver/revolver.h"

namespace rv::python {

std::vector<rv_lut_entry> lut_entries_of(const lut_array& table, const char* call)
{
    if (table.ndim() != 2 || table.shape(1) != 5) {
        throw py::value_error(std::string(call) +
                              ": the table must be N x 5 (r, g, b, opacity, refractive_index)");
    }
    static_assert(sizeof(rv_lut_entry) == 5 * sizeof(float), "rv_lut_entry is 5 floats");
    std::vector<rv_lut_entry> entries(static_cast<size_t>(table.shape(0)));
    std::memcpy(entries.data(), table.data(), entries.size() * sizeof(rv_lut_entry));
    return entries;
}

namespace {

// "field: reason" as the checks say them (either may be absent).
std::string detail_of(const std::string& field, const char* reason)
{
    return field + (reason != nullptr ? std::string(": ") + reason : "");
}

void check_lut(const lut_array& table)
{
    const std::vector<rv_lut_entry> entries = lut_entries_of(table, "check_lut");
    size_t entry = 0;
    const char* field = nullptr;
    const char* reason = nullptr;
    const rv_status st =
        rv_check_lut(lut_pointer(entries), entries.size(), &entry, &field, &reason);
    if (st == RV_OK) return;
    // An entry's member, or what concerns the whole table ("count", "entries").
    const std::string name = field != nullptr ? field : "";
    const bool whole = name.empty() || name == "count" || name == "entries";
    check_status(st, "check_lut",
                 detail_of(whole ? name : "entry " + std::to_string(entry) + "." + name, reason));
}

void check_mode(const rv_mode& mode, const std::optional<rv_section>& section)
{
    const char* field = nullptr;
    const char* reason = nullptr;
    const rv_status st = rv_check_mode(&mode, section ? &*section : nullptr, &field, &reason);
    check_status(st, "check_mode", detail_of(field != nullptr ? field : "", reason));
}

} // namespace

void bind_driver_checks(py::module_& m)
{
    m.def("check_lut", &check_lut, py::arg("entries"), R"doc(
The check load_lut makes, with no device (rv_check_lut): N 256 or 65536, every entry's r, g, b
finite and >= 0, opacity in [0, 1], refractive_index finite and > 0. Raises DriverError
(RV_ERR_LUT_SIZE, RV_ERR_BAD_VALUE) whose text names the first bad entry's field and why.)doc");
    m.def("check_mode", &check_mode, py::arg("mode"), py::arg("section") = py::none(), R"doc(
A mode checked without a device (rv_check_mode): every value in range and a combination the
machine can do (with `section`, the cross-section too). Raises DriverError (RV_ERR_BAD_VALUE,
RV_ERR_UNSUPPORTED) whose text names the Mode member and why.)doc");
    m.def(
        "status_str",
        [](int code) { return std::string(rv_status_str(static_cast<rv_status>(code))); },
        py::arg("code"), "A status's text (rv_status_str), e.g. status_str(6).");
}

} // namespace rv::python
