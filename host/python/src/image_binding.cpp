// SPDX-License-Identifier: MIT
// Images in and out of Python (docs/python.md, "Scene level"): read_exr, write_png and compare as
// the CLI's EXR reader, --png writer and `revolver compare`; frames as float32 arrays.
#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "binding_support.h"
#include "image_compare.h"
#include "image_writer.h"
#include "session.h"

namespace rv::python {

py::object json_to_python(const nlohmann::json& j)
{
    return py::module_::import("json").attr("loads")(j.dump());
}

namespace {

// A path (str or os.PathLike) as a string.
std::string path_of(const py::object& o)
{
    return py::module_::import("os").attr("fspath")(o).cast<std::string>();
}

// An EXR read, its failure (a missing file, no RGBA) a revolver.Error naming the file.
rv::host::image read_exr_file(const std::string& path)
{
    try {
        return rv::host::read_exr(path);
    } catch (const std::runtime_error& e) {
        throw rv::cli::run_error(e.what());
    }
}

rv::host::image image_of(const py::object& o)
{
    if (py::isinstance<py::str>(o) || py::hasattr(o, "__fspath__"))
        return read_exr_file(path_of(o));
    const auto a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(o);
    if (!a || a.ndim() != 3 || a.shape(2) != 4)
        throw py::value_error("an image is a height x width x 4 array (RGBA) or an EXR path");
    rv::host::image img;
    img.height = static_cast<uint32_t>(a.shape(0));
    img.width = static_cast<uint32_t>(a.shape(1));
    img.rgba.assign(a.data(), a.data() + a.size());
    return img;
}

} // namespace

py::array_t<float> image_array(const std::vector<float>& rgba, uint32_t w, uint32_t h)
{
    py::array_t<float> out(std::vector<py::ssize_t>{h, w, 4});
    std::copy(rgba.begin(), rgba.end(), out.mutable_data());
    return out;
}

void bind_images(py::module_& m)
{
    m.def(
        "compare",
        [](py::object a, py::object b) {
            nlohmann::json r;
            try {
                r = rv::host::compare_images(image_of(a), image_of(b));
            } catch (const std::invalid_argument& e) {
                throw py::value_error(std::string("compare: ") + e.what());
            }
            return json_to_python(r);
        },
        py::arg("a"), py::arg("b"),
        "The error between two images (arrays or EXR paths), as `revolver compare` reports it.");
    m.def(
        "read_exr",
        [](py::object path) {
            const rv::host::image img = read_exr_file(path_of(path));
            return image_array(img.rgba, img.width, img.height);
        },
        py::arg("path"),
        "An EXR's RGBA as height x width x 4 float32 (revolver.Error if it cannot be read).");
    m.def(
        "write_png",
        [](py::object path, py::object image) {
            const rv::host::image img = image_of(image);
            try {
                rv::host::write_png(path_of(path), img.rgba, img.width, img.height);
            } catch (const std::runtime_error& e) {
                throw rv::cli::run_error(e.what());
            }
        },
        py::arg("path"), py::arg("image"),
        "An image as the CLI's --png writes it (revolver.Error if it cannot be written).");
}

} // namespace rv::python
