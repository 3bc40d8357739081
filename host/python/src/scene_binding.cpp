// SPDX-License-Identifier: MIT
// revolver.Scene, revolver.Volume, reference() (docs/python.md, "Scene level"): a
// scene read as the CLI reads it (the same keys, the same messages), loaded with its volume
// (or with a numpy array as its volume), put into a fresh virtual platform and rendered as
// `revolver render` renders it: the same driver calls, so the same bits.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "binding_support.h"
#include "report.h"
#include "scene_frames.h"
#include "session.h"
#include "volume_file_support.h"

namespace rv::python {

namespace {

using rv::cli::clock_type;
using rv::cli::seconds_since;
using volume_ptr = std::shared_ptr<const rv::host::volume>;

// A dict of scene keys as JSON: numpy scalars and arrays as the numbers and lists they hold; NaN
// and infinities (which JSON has not) refused, as a scene file could not hold them.
nlohmann::json json_of(const py::object& o)
{
    py::object plain = py::module_::import("revolver._json").attr("plain_json");
    std::string text;
    try {
        text = py::str(py::module_::import("json").attr("dumps")(o, py::arg("default") = plain,
                                                                 py::arg("allow_nan") = false));
    } catch (py::error_already_set& e) {
        if (!e.matches(PyExc_ValueError) && !e.matches(PyExc_TypeError)) throw;
        throw rv::host::scene_error("scene: not a JSON document: " + std::string(e.what()));
    }
    return nlohmann::json::parse(text);
}

std::array<double, 3> spacing_of(const py::object& o)
{
    const auto s = o.cast<std::array<double, 3>>();
    for (double d : s) {
        if (!(d > 0) || !std::isfinite(d))
            throw py::value_error("volume: spacing must be 3 finite numbers > 0");
    }
    return s;
}

// A numpy array indexed [x, y, z] as the machine's volume (x fastest; int16 stored + 32768, as
// the CLI stores signed files): one copy.
rv::host::volume volume_of_array(const py::array& array, py::object spacing)
{
    if (array.ndim() != 3)
        throw py::value_error("volume: a 3-D array indexed [x, y, z] is needed, not " +
                              std::to_string(array.ndim()) + "-D");
    std::array<uint32_t, 3> dims{};
    for (int a = 0; a < 3; ++a) {
        if (array.shape(a) < 1 || array.shape(a) > 0xFFFF)
            throw py::value_error("volume: side " + std::to_string(array.shape(a)) +
                                  " is out of range (1..512)");
        dims[a] = static_cast<uint32_t>(array.shape(a));
    }
    rv::host::detail::voxel_count("numpy array", dims, {}); // the CLI's refusal, before any copy
    const py::dtype dt = array.dtype();
    rv::host::voxel_type type;
    py::array data;
    if (is_type(dt, 'u', 1)) {
        type = rv::host::voxel_type::u8;
        data = py::array_t<uint8_t, py::array::f_style | py::array::forcecast>::ensure(array);
    } else if (is_type(dt, 'u', 2)) {
        type = rv::host::voxel_type::u16;
        data = py::array_t<uint16_t, py::array::f_style | py::array::forcecast>::ensure(array);
    } else if (is_type(dt, 'i', 2)) {
        type = rv::host::voxel_type::i16;
        data = py::array_t<int16_t, py::array::f_style | py::array::forcecast>::ensure(array);
    } else {
        throw py::value_error("volume: voxels must be uint8, uint16 or int16, not " +
                              dt.attr("name").cast<std::string>());
    }
    // Straight into the volume's memory, as from_file_bytes stores a little-endian file (this
    // host's order): int16 + 32768, i.e. the sign bit flipped.
    const auto* p = static_cast<const uint8_t*>(data.data());
    rv::host::volume v;
    v.dims = dims;
    v.file_type = type;
    v.voxel_bytes = type == rv::host::voxel_type::u8 ? 1 : 2;
    v.value_offset = type == rv::host::voxel_type::i16 ? 32768 : 0;
    v.voxels.assign(p, p + data.nbytes());
    if (type == rv::host::voxel_type::i16) {
        for (size_t i = 1; i < v.voxels.size(); i += 2) v.voxels[i] ^= 0x80u;
    }
    v.format = "numpy";
    if (!spacing.is_none()) v.spacing = spacing_of(spacing);
    return v;
}

// The stored voxels as a read-only array [x, y, z] over the volume's memory.
py::array voxels_of(const volume_ptr& v, py::handle owner)
{
    const std::vector<py::ssize_t> shape{v->dims[0], v->dims[1], v->dims[2]};
    const py::ssize_t b = v->voxel_bytes;
    const std::vector<py::ssize_t> strides{b, b * v->dims[0], b * v->dims[0] * v->dims[1]};
    py::array out =
        v->voxel_bytes == 2
            ? py::array(py::dtype::of<uint16_t>(), shape, strides, v->voxels.data(), owner)
            : py::array(py::dtype::of<uint8_t>(), shape, strides, v->voxels.data(), owner);
    py::detail::array_proxy(out.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return out;
}

struct volume_handle {
    volume_ptr v;
};

// A scene chosen and loaded (its volume, LUT and placed camera), ready to render.
// Its volume is held once, in `l`: a Volume taken from it shares the scene (not a copy).
struct scene_handle {
    rv::cli::loaded_scene l;
    double load_seconds = 0;
};

rv::cli::scene_options options_of(py::object model, py::object projection, py::object size,
                                  py::object view, bool fit)
{
    rv::cli::scene_options o;
    if (!model.is_none()) o.model = model.cast<std::string>();
    if (!projection.is_none()) o.projection = projection.cast<std::string>();
    // size and view as the CLI's --size and --view check them (CLI::Range, CLI::IsMember).
    if (!size.is_none()) {
        const long long n = size.cast<long long>();
        if (n < 1 || n > RV_MAX_IMAGE_SIDE)
            throw rv::host::scene_error("size: " + std::to_string(n) + " is not in 1.." +
                                        std::to_string(RV_MAX_IMAGE_SIDE));
        o.size = static_cast<uint32_t>(n);
    }
    if (!view.is_none()) {
        o.view = view.cast<std::string>();
        const auto& names = rv::host::view_names();
        if (std::find(names.begin(), names.end(), o.view) == names.end()) {
            std::string list;
            for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
            throw rv::host::scene_error("view: \"" + o.view + "\" is not one of " + list);
        }
    }
    o.fit = fit;
    return o;
}

std::shared_ptr<scene_handle> make_scene(py::object source, py::object volume, py::object spacing,
                                         py::object base_dir, const rv::cli::scene_options& o)
{
    const auto t0 = clock_type::now();
    rv::host::scene s;
    const std::string base = base_dir.is_none() ? "." : py::str(base_dir).cast<std::string>();
    if (source.is_none()) {
        s = rv::host::parse_scene(rv::host::default_scene_json(), ".", "default scene");
    } else if (py::isinstance<py::dict>(source)) {
        nlohmann::json doc = json_of(source);
        // A scene whose volume is given needs no volume section of its own.
        if (!volume.is_none() && !doc.contains("volume"))
            doc["volume"] = {{"phantom", "shepp-logan"}, {"dims", {1, 1, 1}}};
        s = rv::host::parse_scene(doc, base, "scene");
    } else {
        s = rv::host::load_scene(py::str(source).cast<std::string>());
    }
    rv::cli::apply_overrides(s, o);
    auto h = std::make_shared<scene_handle>();
    if (volume.is_none()) {
        py::gil_scoped_release release; // phantoms and files take a while
        h->l = rv::cli::load_with_volume(s, rv::host::load_volume(s));
    } else if (py::isinstance<volume_handle>(volume)) {
        rv::host::volume v = *volume.cast<const volume_handle&>().v;
        if (!spacing.is_none()) v.spacing = spacing_of(spacing);
        h->l = rv::cli::load_with_volume(s, std::move(v));
    } else {
        h->l = rv::cli::load_with_volume(s, volume_of_array(volume.cast<py::array>(), spacing));
    }
    h->load_seconds = seconds_since(t0);
    return h;
}

// The frame through a fresh platform, as `revolver render` makes it, and its report.
py::tuple render_scene(const scene_handle& h, unsigned threads, bool exhaustive,
                       float early_termination)
{
    rv::cli::render_figures figures;
    figures.wall_start = clock_type::now();
    figures.load_wall_seconds = h.load_seconds;
    rv_frame_info info{};
    std::vector<float> frame;
    rv::cli::simulator_options sim;
    sim.threads = threads;
    sim.exhaustive = exhaustive;
    sim.early_termination = early_termination;
    figures.options = sim;
    rv::cli::frame_wait wait;
    wait.progress = false;
    wait.between = [] {
        py::gil_scoped_acquire acquire;
        if (PyErr_CheckSignals() != 0) throw python_signal{};
    };
    nlohmann::json report;
    try {
        py::gil_scoped_release release;
        auto phase = clock_type::now();
        rv::cli::session m(sim);
        figures.platform_wall_seconds = seconds_since(phase);
        phase = clock_type::now();
        rv::cli::prepare(m, h.l, figures.upload_ns, figures.lut_ns);
        figures.upload_wall_seconds = seconds_since(phase);
        figures.counts_before = rv::cli::unit_counts(m.vp());
        phase = clock_type::now();
        frame = rv::cli::render_frame(m, h.l, info, wait);
        figures.render_wall_seconds = seconds_since(phase);
        figures.counts_after = rv::cli::unit_counts(m.vp());
        rv_vp_stats_get(m.vp(), &figures.simulator);
        report = rv::cli::render_report(h.l, info, figures);
    } catch (const python_signal&) {
        throw py::error_already_set(); // KeyboardInterrupt, the platform released
    }
    const uint32_t w = h.l.s.view.width, hh = h.l.s.view.height;
    return py::make_tuple(image_array(frame, w, hh), json_to_python(report));
}

} // namespace

void bind_scene(py::module_& m)
{
    py::class_<volume_handle>(m, "Volume", R"doc(
A volume as the machine takes it: the stored 8- or 16-bit voxels (int16 data stored + 32768,
value_offset saying so), the spacing, and the data's units (slope, intercept). Picklable, so a
sweep sends it to each Dask worker once.)doc")
        .def_property_readonly("dims", [](const volume_handle& v) { return v.v->dims; })
        .def_property_readonly(
            "voxels",
            [](py::object self) { return voxels_of(self.cast<volume_handle&>().v, self); },
            "The stored voxels, a read-only array indexed [x, y, z] (no copy).")
        .def_property_readonly("spacing", [](const volume_handle& v) { return v.v->spacing; })
        .def_property_readonly("value_offset",
                               [](const volume_handle& v) { return v.v->value_offset; })
        .def_property_readonly("slope", [](const volume_handle& v) { return v.v->slope; })
        .def_property_readonly("intercept", [](const volume_handle& v) { return v.v->intercept; })
        .def_property_readonly("format", [](const volume_handle& v) { return v.v->format; })
        .def_property_readonly("file_type",
                               [](const volume_handle& v) {
                                   return std::string(rv::host::voxel_type_name(v.v->file_type));
                               })
        .def(py::pickle(
            [](const volume_handle& h) {
                const rv::host::volume& v = *h.v;
                return py::make_tuple(
                    v.dims, static_cast<int>(v.file_type), v.voxel_bytes, v.value_offset,
                    py::bytes(reinterpret_cast<const char*>(v.voxels.data()), v.voxels.size()),
                    v.spacing, v.slope, v.intercept, v.format, v.stored_from);
            },
            [](const py::tuple& t) {
                if (t.size() != 10) throw py::value_error("Volume: not a pickled Volume");
                auto v = std::make_shared<rv::host::volume>();
                v->dims = t[0].cast<std::array<uint32_t, 3>>();
                v->file_type = static_cast<rv::host::voxel_type>(t[1].cast<int>());
                v->voxel_bytes = t[2].cast<unsigned>();
                v->value_offset = t[3].cast<int32_t>();
                const std::string bytes = t[4].cast<std::string>();
                v->voxels.assign(bytes.begin(), bytes.end());
                v->spacing = t[5].cast<std::array<double, 3>>();
                v->slope = t[6].cast<double>();
                v->intercept = t[7].cast<double>();
                v->format = t[8].cast<std::string>();
                v->stored_from = t[9].cast<std::string>();
                const int type = t[1].cast<int>();
                if (type < 0 || type > static_cast<int>(rv::host::voxel_type::i16) ||
                    (v->voxel_bytes != 1 && v->voxel_bytes != 2))
                    throw py::value_error("Volume: not a pickled Volume (voxel type)");
                const size_t expected =
                    rv::host::detail::voxel_count("Volume", v->dims, {}) * v->voxel_bytes;
                if (v->voxels.size() != expected) throw py::value_error("Volume: truncated voxels");
                return volume_handle{v};
            }));

    py::class_<scene_handle, std::shared_ptr<scene_handle>>(m, "Scene", R"doc(
A scene as `revolver render` reads it (docs/scene-format.md), loaded and ready to render.

source: a scene file's path, a dict of the same keys, or None for the built-in default
scene. volume: a numpy array indexed [x, y, z] (uint8, uint16, int16; copied once into the
scene) or a
revolver.Volume, instead of the scene's own volume (whose section may then be left out);
spacing: its (sx, sy, sz). model, projection, size, view, fit: the CLI's overrides
(--model, --projection, --size, --view, --fit). Bad keys raise revolver.SceneError with the
CLI's message.)doc")
        .def(py::init([](py::object source, py::object volume, py::object spacing,
                         py::object base_dir, py::object model, py::object projection,
                         py::object size, py::object view, bool fit) {
                 return make_scene(source, volume, spacing, base_dir,
                                   options_of(model, projection, size, view, fit));
             }),
             py::arg("source") = py::none(), py::kw_only(), py::arg("volume") = py::none(),
             py::arg("spacing") = py::none(), py::arg("base_dir") = py::none(),
             py::arg("model") = py::none(), py::arg("projection") = py::none(),
             py::arg("size") = py::none(), py::arg("view") = py::none(), py::arg("fit") = false)
        .def("render", &render_scene, py::arg("threads") = 0, py::arg("exhaustive") = false,
             py::arg("early_termination") = 0.0f, R"doc(
Render the scene through a fresh virtual platform, as `revolver render` does.

Returns (image, report): image a float32 array height x width x 4 (RGBA, row 0 at the top),
bit for bit the EXR `revolver render` writes; report the dict of its --report JSON. The GIL
is released while the platform runs; Ctrl-C raises KeyboardInterrupt.)doc")
        .def_property_readonly("name", [](const scene_handle& h) { return h.l.s.name; })
        .def_property_readonly("model", [](const scene_handle& h) { return h.l.s.model_name; })
        .def_property_readonly(
            "spacing",
            [](const scene_handle& h) {
                return std::array<float, 3>{h.l.s.spacing[0], h.l.s.spacing[1], h.l.s.spacing[2]};
            },
            "World units per voxel as the machine gets them (the scene's, else the volume's).")
        .def_property_readonly(
            "view", [](const scene_handle& h) { return h.l.s.view; },
            "The driver's settings the scene makes (copies), as Device.set_view etc. take them.")
        .def_property_readonly("mode", [](const scene_handle& h) { return h.l.s.mode; })
        .def_property_readonly("timing", [](const scene_handle& h) { return h.l.s.timing; })
        .def_property_readonly("section", [](const scene_handle& h) { return h.l.s.section; })
        .def_property_readonly("raytrace", [](const scene_handle& h) { return h.l.s.raytrace; })
        .def_property_readonly("cut_planes", [](const scene_handle& h) { return h.l.s.cut_planes; })
        .def_property_readonly("width", [](const scene_handle& h) { return h.l.s.view.width; })
        .def_property_readonly("height", [](const scene_handle& h) { return h.l.s.view.height; })
        .def_property_readonly(
            "volume",
            [](const std::shared_ptr<scene_handle>& h) {
                return volume_handle{volume_ptr(h, &h->l.v)}; // keeps the scene alive
            },
            "The scene's volume as loaded (a revolver.Volume sharing the scene's; not copied).")
        .def_property_readonly(
            "lut",
            [](const scene_handle& h) {
                py::array_t<float> t(
                    std::vector<py::ssize_t>{static_cast<py::ssize_t>(h.l.lut.size()), 5});
                std::memcpy(t.mutable_data(), h.l.lut.data(),
                            h.l.lut.size() * sizeof(rv_lut_entry));
                return t;
            },
            "The scene's transfer function as a table: N x 5 (r, g, b, opacity, refractive_index), "
            "what the driver loads (with \"datapath\": {\"classification\": \"pre-integrated\"} "
            "it loads the 65536-entry table made of it).");

    m.def(
        "reference",
        [](const scene_handle& h, double step) {
            rv::reference::frame f;
            {
                py::gil_scoped_release release;
                f = rv::cli::render_reference(h.l, step);
            }
            return image_array(f.rgba, f.width, f.height);
        },
        py::arg("scene"), py::arg("step") = 0.125,
        "The scene through the high-accuracy reference renderer (`revolver reference`): "
        "height x width x 4 float32.");
    m.def(
        "default_scene", [] { return json_to_python(rv::host::default_scene_json()); },
        "The built-in default scene, as a dict of scene keys.");
}

} // namespace rv::python
