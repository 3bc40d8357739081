// SPDX-License-Identifier: MIT
// The driver's structs and enums as Python classes (docs/python.md, "Driver level"): rv_view as
// revolver.View, rv_mode as revolver.Mode, ..., each made with the C header's *_INIT values and
// its members named as they are; the enums without their RV_ prefix (revolver.Model.CONTINUOUS).
#include <algorithm>
#include <array>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "binding_support.h"
#include "revolver/revolver.h"

namespace rv::python {

namespace {

using vec3f = std::array<float, 3>;

// A float[3] member as a Python sequence of 3 numbers.
template <class S, size_t N>
void vec_property(py::class_<S>& c, const char* name, float (S::*member)[N], const char* doc)
{
    c.def_property(
        name,
        [member](const S& s) {
            std::array<float, N> a;
            std::copy(s.*member, s.*member + N, a.begin());
            return a;
        },
        [member](S& s, const std::array<float, N>& a) { std::copy(a.begin(), a.end(), s.*member); },
        doc);
}

} // namespace

void bind_driver_types(py::module_& m)
{
    py::enum_<rv_projection>(m, "Projection")
        .value("PARALLEL", RV_PARALLEL)
        .value("PERSPECTIVE", RV_PERSPECTIVE);
    py::enum_<rv_model>(m, "Model")
        .value("DISCRETE", RV_DISCRETE)
        .value("CONTINUOUS", RV_CONTINUOUS);
    py::enum_<rv_lut_index>(m, "LutIndex")
        .value("VALUE", RV_INDEX_VALUE)
        .value("DIFFERENCE", RV_INDEX_DIFFERENCE);
    py::enum_<rv_sampling>(m, "Sampling")
        .value("PRINCIPAL", RV_SAMPLING_PRINCIPAL)
        .value("EQUAL_STEP", RV_SAMPLING_EQUAL_STEP);
    py::enum_<rv_memory>(m, "Memory")
        .value("TRIPLE", RV_MEMORY_TRIPLE)
        .value("SKEWED", RV_MEMORY_SKEWED)
        .value("SLICES", RV_MEMORY_SLICES);
    py::enum_<rv_precision>(m, "Precision")
        .value("FLOAT", RV_PRECISION_FLOAT)
        .value("FIXED8", RV_PRECISION_FIXED8)
        .value("FIXED12", RV_PRECISION_FIXED12)
        .value("FIXED16", RV_PRECISION_FIXED16);
    py::enum_<rv_weighting>(m, "Weighting")
        .value("FRESNEL", RV_WEIGHT_FRESNEL)
        .value("FIXED", RV_WEIGHT_FIXED);
    py::enum_<rv_normals>(m, "Normals")
        .value("PARALLEL_RAYS", RV_NORMALS_PARALLEL_RAYS)
        .value("GRADIENT", RV_NORMALS_GRADIENT);
    py::enum_<rv_dram_layout>(m, "DramLayout")
        .value("PAGE_PAIRS", RV_LAYOUT_PAGE_PAIRS)
        .value("RANDOM", RV_LAYOUT_RANDOM)
        .value("PAGE_ROW", RV_LAYOUT_PAGE_ROW);

    py::class_<rv_view> view(m, "View", "Camera and image size (rv_view); RV_VIEW_INIT's values.");
    view.def(py::init([] { return rv_view RV_VIEW_INIT; }))
        .def_readwrite("projection", &rv_view::projection)
        .def_readwrite("fov_deg", &rv_view::fov_deg)
        .def_readwrite("view_height", &rv_view::view_height)
        .def_readwrite("width", &rv_view::width)
        .def_readwrite("height", &rv_view::height);
    vec_property(view, "eye", &rv_view::eye, "eye point (world)");
    vec_property(view, "center", &rv_view::center, "point looked at (world)");
    vec_property(view, "up", &rv_view::up, "up direction");
    vec_property(view, "background", &rv_view::background, "background RGB");

    py::class_<rv_mode> mode(m, "Mode", "Rendering mode (rv_mode); RV_MODE_INIT's values.");
    mode.def(py::init([] { return rv_mode RV_MODE_INIT; }))
        .def_readwrite("model", &rv_mode::model)
        .def_readwrite("lut_index", &rv_mode::lut_index)
        .def_readwrite("depth_gradient_shading", &rv_mode::depth_gradient_shading)
        .def_readwrite("shading_ambient", &rv_mode::shading_ambient)
        .def_readwrite("shading_diffuse", &rv_mode::shading_diffuse)
        .def_readwrite("sampling", &rv_mode::sampling)
        .def_readwrite("memory", &rv_mode::memory)
        .def_readwrite("count_bank_loads", &rv_mode::count_bank_loads)
        .def_readwrite("opacity_correction", &rv_mode::opacity_correction)
        .def_readwrite("precision", &rv_mode::precision)
        .def_readwrite("raytrace", &rv_mode::raytrace)
        .def_readwrite("gradient_shading", &rv_mode::gradient_shading)
        .def_readwrite("shading_specular", &rv_mode::shading_specular)
        .def_readwrite("shading_shininess", &rv_mode::shading_shininess);
    vec_property(mode, "light", &rv_mode::light, "gradient shading: towards the light");

    py::class_<rv_timing>(m, "Timing", "DRAM timing (rv_timing); the paper's 160 / 80 ns.")
        .def(py::init([] {
            return rv_timing{160000, 80000, RV_LAYOUT_PAGE_PAIRS};
        }))
        .def_readwrite("dram_access_ps", &rv_timing::dram_access_ps)
        .def_readwrite("dram_page_ps", &rv_timing::dram_page_ps)
        .def_readwrite("layout", &rv_timing::layout);

    py::class_<rv_raytrace>(m, "Raytrace", "Volume ray tracing parameters (rv_raytrace).")
        .def(py::init([] {
            return rv_raytrace{0.0f, 3, 1, RV_WEIGHT_FRESNEL, 0.0f, 0.0f, RV_NORMALS_PARALLEL_RAYS,
                               1};
        }))
        .def_readwrite("delta", &rv_raytrace::delta)
        .def_readwrite("max_bounces", &rv_raytrace::max_bounces)
        .def_readwrite("skip", &rv_raytrace::skip)
        .def_readwrite("weighting", &rv_raytrace::weighting)
        .def_readwrite("reflect", &rv_raytrace::reflect)
        .def_readwrite("transmit", &rv_raytrace::transmit)
        .def_readwrite("normals", &rv_raytrace::normals)
        .def_readwrite("supersample", &rv_raytrace::supersample);

    py::class_<rv_plane> plane(m, "Plane", "A plane in world coordinates (rv_plane).");
    plane.def(py::init([](const vec3f& point, const vec3f& normal) {
                  rv_plane p{};
                  std::copy(point.begin(), point.end(), p.point);
                  std::copy(normal.begin(), normal.end(), p.normal);
                  return p;
              }),
              py::arg("point") = vec3f{0, 0, 0}, py::arg("normal") = vec3f{0, 0, 1});
    vec_property(plane, "point", &rv_plane::point, "a point of the plane");
    vec_property(plane, "normal", &rv_plane::normal, "the side removed (cut) or faced");

    py::class_<rv_section>(m, "Section", "A cross-section (rv_section).")
        .def(py::init([] { return rv_section{}; }))
        .def_readwrite("enabled", &rv_section::enabled)
        .def_readwrite("over_volume", &rv_section::over_volume)
        .def_readwrite("plane", &rv_section::plane);

    py::class_<rv_frame_info>(m, "FrameInfo", "What the device reports about the last frame.")
        .def_readonly("simulated_ns", &rv_frame_info::simulated_ns)
        .def_readonly("rays", &rv_frame_info::rays)
        .def_readonly("samples", &rv_frame_info::samples)
        .def_readonly("machine_cycle_ps", &rv_frame_info::machine_cycle_ps)
        .def_readonly("parameter_load_ns", &rv_frame_info::parameter_load_ns)
        .def_readonly("pipeline_fill_ns", &rv_frame_info::pipeline_fill_ns)
        .def_readonly("bank_conflicts", &rv_frame_info::bank_conflicts)
        .def_readonly("stall_cycles", &rv_frame_info::stall_cycles)
        .def_readonly("width", &rv_frame_info::width)
        .def_readonly("height", &rv_frame_info::height);
}

} // namespace rv::python
