// SPDX-License-Identifier: MIT
// revolver.Device and the driver's structs and enums (docs/python.md, "Driver level"): one
// method per C call, named as it is without the rv_ prefix; every status other than RV_OK
// raises DriverError naming it. The platform runs with the GIL released (the platform library
// serialises its SystemC kernels, so two devices may run from two Python threads); waits come
// back to Python between slices of device time so that Ctrl-C interrupts them.
#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "binding_support.h"
#include "revolver/revolver.h"
#include "revolver/revolver_vp.h"

namespace rv::python {

namespace {

using vec3f = std::array<float, 3>;

// The platform and the driver's handle on it.
class device {
public:
    explicit device(const rv_vp_config& config)
    {
        char error[256] = "";
        m_vp = rv_vp_create(&config, error, sizeof error);
        if (m_vp == nullptr) {
            throw py::value_error(std::string("cannot build the virtual platform: ") + error);
        }
        const rv_status st = rv_open(&m_dev, rv_vp_hal(m_vp));
        if (st != RV_OK) {
            rv_vp_destroy(m_vp);
            m_vp = nullptr;
            check_status(st, "open");
        }
    }
    ~device() { close(); }
    void close()
    {
        py::gil_scoped_release release;
        rv_close(m_dev);
        m_dev = nullptr;
        rv_vp_destroy(m_vp);
        m_vp = nullptr;
    }
    rv_device* dev() const
    {
        if (m_vp == nullptr) throw py::value_error("the device is closed");
        return m_dev;
    }
    rv_vp* vp() const
    {
        if (m_vp == nullptr) throw py::value_error("the device is closed");
        return m_vp;
    }
    // rv_reset: the device and the handle's view of it as after open.
    void reset()
    {
        rv_device* handle = dev();
        rv_status st;
        {
            py::gil_scoped_release release;
            st = rv_reset(handle);
        }
        check_status(st, "reset");
    }
    void set_upload_verify(bool on)
    {
        rv_device* handle = dev();
        check_status(rv_set_upload_verify(handle, on ? 1 : 0), "upload verification");
    }
    // rv_vp_inject_fault, from the --inject form "NAME[@N]".
    void inject_fault(const std::string& spec)
    {
        uint32_t fault = 0;
        uint64_t n = 0;
        char error[160] = "the platform refused it";
        if (rv_vp_fault_parse(spec.c_str(), &fault, &n, error, sizeof error) != 0 ||
            rv_vp_inject_fault(vp(), fault, n) != 0) {
            throw py::value_error("inject_fault: " + std::string(error));
        }
    }
    bool fault_fired() const { return rv_vp_fault_fired(vp()) == 1; }
    // Waits in slices of device time, Ctrl-C checked between them.
    void wait(uint32_t timeout_us)
    {
        constexpr uint32_t k_slice_us = 2000;
        rv_device* handle = dev();
        uint64_t waited = 0;
        for (;;) {
            const uint32_t slice =
                static_cast<uint32_t>(std::min<uint64_t>(k_slice_us, timeout_us - waited));
            rv_status st;
            {
                py::gil_scoped_release release;
                st = rv_wait(handle, slice);
            }
            waited += slice;
            if (st == RV_ERR_TIMEOUT && waited < timeout_us) {
                check_python_signals();
                continue;
            }
            check_status(st, "wait");
            return;
        }
    }

private:
    rv_vp* m_vp = nullptr;
    rv_device* m_dev = nullptr;
};

// The array's voxels as the driver takes them (x fastest): a[x, y, z], shape (nx, ny, nz).
// uint8 and uint16 in Fortran order go as they are; other orders are copied; int16 is stored
// offset by +32768 (as the CLI stores signed data: -32768 -> 0), a copy.
void upload_volume(device& d, const py::array& array, py::object spacing)
{
    if (array.ndim() != 3) {
        throw py::value_error("upload_volume: the volume must be a 3-D array indexed [x, y, z], "
                              "not " +
                              std::to_string(array.ndim()) + "-D");
    }
    // The spacing checked before anything is uploaded: a bad one leaves the device as it was.
    vec3f s{};
    if (!spacing.is_none()) {
        try {
            s = spacing.cast<vec3f>();
        } catch (const py::cast_error&) {
            throw py::value_error("upload_volume: spacing must be 3 numbers (sx, sy, sz)");
        }
    }
    const py::dtype dt = array.dtype();
    rv_voxel_format format;
    py::array data;
    if (is_type(dt, 'u', 1)) {
        format = RV_VOXEL_U8;
        data = py::array_t<uint8_t, py::array::f_style | py::array::forcecast>::ensure(array);
    } else if (is_type(dt, 'u', 2)) {
        format = RV_VOXEL_U16;
        data = py::array_t<uint16_t, py::array::f_style | py::array::forcecast>::ensure(array);
    } else if (is_type(dt, 'i', 2)) {
        format = RV_VOXEL_U16;
        const auto in =
            py::array_t<int16_t, py::array::f_style | py::array::forcecast>::ensure(array);
        py::array_t<uint16_t, py::array::f_style> out(
            std::vector<py::ssize_t>{in.shape(0), in.shape(1), in.shape(2)});
        const int16_t* src = in.data();
        uint16_t* dst = out.mutable_data();
        for (py::ssize_t i = 0; i < in.size(); ++i)
            dst[i] = static_cast<uint16_t>(static_cast<int32_t>(src[i]) + 32768);
        data = out;
    } else {
        throw py::value_error("upload_volume: voxels must be uint8, uint16 or int16, not " +
                              dt.attr("name").cast<std::string>());
    }
    for (int a = 0; a < 3; ++a) {
        if (array.shape(a) > 0xFFFFFFFFll)
            throw py::value_error("upload_volume: a side is too long");
    }
    const rv_volume_desc desc{static_cast<uint32_t>(array.shape(0)),
                              static_cast<uint32_t>(array.shape(1)),
                              static_cast<uint32_t>(array.shape(2)), format};
    const void* voxels = data.data();
    const size_t bytes = static_cast<size_t>(data.nbytes());
    rv_device* handle = d.dev();
    rv_status st;
    {
        py::gil_scoped_release release;
        st = rv_upload_volume(handle, &desc, voxels, bytes);
    }
    check_status(st, "upload_volume");
    if (!spacing.is_none()) check_status(rv_set_spacing(d.dev(), s.data()), "set_spacing");
}

// entries: N x 5 (r, g, b, opacity, refractive_index), N 256 or 65536.
void load_lut(device& d, const lut_array& t)
{
    const std::vector<rv_lut_entry> entries = lut_entries_of(t, "load_lut");
    rv_device* handle = d.dev();
    rv_status st;
    {
        py::gil_scoped_release release;
        st = rv_load_lut(handle, lut_pointer(entries), entries.size());
    }
    check_status(st, "load_lut");
}

py::array_t<float> read_frame(device& d)
{
    rv_frame_info info{};
    check_status(rv_frame_info_get(d.dev(), &info), "frame_info_get");
    py::array_t<float> out(std::vector<py::ssize_t>{info.height, info.width, 4});
    rv_status st;
    {
        float* data = out.mutable_data();
        const size_t count = static_cast<size_t>(out.size());
        rv_device* handle = d.dev();
        py::gil_scoped_release release;
        st = rv_read_frame(handle, data, count);
    }
    check_status(st, "read_frame");
    return out;
}

py::list trace_events(device& d)
{
    rv_vp* vp = d.vp();
    py::list out;
    const size_t n = rv_vp_trace_count(vp);
    for (size_t i = 0; i < n; ++i) {
        rv_vp_trace_event e{};
        if (rv_vp_trace_get(vp, i, &e) != 0) break;
        py::dict ev;
        ev["target"] = e.target;
        ev["initiator"] = e.initiator;
        ev["is_write"] = e.is_write != 0;
        ev["address"] = e.address;
        ev["length"] = e.length;
        ev["ok"] = e.ok != 0;
        ev["start_ps"] = e.start_ps;
        ev["duration_ps"] = e.duration_ps;
        out.append(ev);
    }
    return out;
}

py::dict transaction_counts(device& d)
{
    char* text = rv_vp_transaction_counts(d.vp());
    if (text == nullptr) throw py::value_error("transaction_counts: the platform gave none");
    const std::string lines(text);
    std::free(text);
    py::dict out;
    size_t at = 0;
    while (at < lines.size()) {
        const size_t end = std::min(lines.find('\n', at), lines.size());
        const std::string line = lines.substr(at, end - at);
        const size_t eq = line.find('=');
        if (eq != std::string::npos)
            out[py::str(line.substr(0, eq))] = std::stoull(line.substr(eq + 1));
        at = end + 1;
    }
    return out;
}

} // namespace

void bind_device(py::module_& m)
{
    bind_driver_types(m);
    bind_driver_checks(m);
    py::class_<device>(m, "Device", R"doc(
A virtual platform with the driver opened on it (rv_vp_create + rv_open).

Each method is the C call of the same name without its rv_ prefix; a status other than
RV_OK raises revolver.DriverError naming it. Use as a context manager or call close().
The simulator's options (threads, exhaustive, early_termination) change no bit of an image
but early termination, which is an approximation (docs/design.md, "Simulation speed").)doc")
        .def(py::init(
                 [](uint32_t nodes, uint32_t threads, bool exhaustive, float early_termination) {
                     rv_vp_config c;
                     rv_vp_config_default(&c);
                     c.nodes = nodes;
                     c.threads = threads;
                     c.exhaustive = exhaustive ? 1 : 0;
                     c.early_termination = early_termination;
                     return std::make_unique<device>(c);
                 }),
             py::arg("nodes") = 512, py::arg("threads") = 0, py::arg("exhaustive") = false,
             py::arg("early_termination") = 0.0f)
        .def("close", &device::close, "Close the driver handle and release the platform.")
        .def("__enter__", [](device& d) -> device& { return d; })
        .def("__exit__", [](device& d, py::args) { d.close(); })
        .def("reset", &device::reset,
             "Reset the device and the driver's view of it, as after opening (rv_reset): no "
             "volume, LUT or view; the way back after a device error.")
        .def("set_upload_verify", &device::set_upload_verify, py::arg("on"),
             "Check every upload against the SCU's and the VMU banks' sums "
             "(rv_set_upload_verify): RevolverError RV_ERR_UPLOAD_CORRUPT or "
             "RV_ERR_BANK_CORRUPT when they differ.")
        .def("inject_fault", &device::inject_fault, py::arg("spec"),
             "Arm a fault of the virtual platform (rv_vp_inject_fault), as the CLI's --inject "
             "takes it: 'bus-error', 'no-answer', 'lost-irq', 'bank-flip' or 'bad-burst', with "
             "'@N' for its N-th occurrence (docs/reliability.md, \"Faults\").")
        .def("fault_fired", &device::fault_fired, "Whether the armed fault has struck.")
        .def("upload_volume", &upload_volume, py::arg("voxels"), py::arg("spacing") = py::none(),
             R"doc(Upload a volume through the SCU (rv_upload_volume).

voxels: a 3-D numpy array indexed [x, y, z] (shape (nx, ny, nz), each side 1..512) of
uint8, uint16 or int16. A Fortran-ordered (x fastest) uint8 or uint16 array is handed over
without a copy (for a C-ordered [z, y, x] array, pass array.T); int16 is stored + 32768, so
the LUT of 65536 entries is indexed by value + 32768. spacing: optional (sx, sy, sz) world
units per voxel, then set with set_spacing.)doc")
        .def("load_lut", &load_lut, py::arg("entries"),
             "Load the c/alpha-LUT (rv_load_lut): an N x 5 array (r, g, b, opacity, "
             "refractive_index), N = 256 for uint8 volumes, 65536 for 16-bit ones.")
        .def(
            "set_view",
            [](device& d, const rv_view& v) { check_status(rv_set_view(d.dev(), &v), "set_view"); },
            py::arg("view"), "Set the camera and image size (rv_set_view; a revolver.View).")
        .def(
            "set_mode",
            [](device& d, const rv_mode& v) { check_status(rv_set_mode(d.dev(), &v), "set_mode"); },
            py::arg("mode"), "Set the rendering mode (rv_set_mode; a revolver.Mode).")
        .def(
            "set_spacing",
            [](device& d, const vec3f& s) {
                check_status(rv_set_spacing(d.dev(), s.data()), "set_spacing");
            },
            py::arg("spacing"), "World units per voxel along x, y, z (rv_set_spacing).")
        .def(
            "set_cut_planes",
            [](device& d, const std::vector<rv_plane>& planes) {
                check_status(
                    rv_set_cut_planes(d.dev(), planes.data(), static_cast<uint32_t>(planes.size())),
                    "set_cut_planes");
            },
            py::arg("planes"), "Up to 6 revolver.Plane; [] removes them (rv_set_cut_planes).")
        .def(
            "set_section",
            [](device& d, const rv_section& s) {
                check_status(rv_set_section(d.dev(), &s), "set_section");
            },
            py::arg("section"), "Set or clear the cross-section (rv_set_section).")
        .def(
            "set_timing",
            [](device& d, const rv_timing& t) {
                check_status(rv_set_timing(d.dev(), &t), "set_timing");
            },
            py::arg("timing"), "The VMU DRAM timing (rv_set_timing; a revolver.Timing).")
        .def(
            "set_raytrace",
            [](device& d, const rv_raytrace& r) {
                check_status(rv_set_raytrace(d.dev(), &r), "set_raytrace");
            },
            py::arg("raytrace"), "Ray-tracing parameters (rv_set_raytrace).")
        .def(
            "render_start",
            [](device& d) {
                rv_device* handle = d.dev();
                rv_status st;
                {
                    py::gil_scoped_release release;
                    st = rv_render_start(handle);
                }
                check_status(st, "render_start");
            },
            "Start one frame; returns at once (the platform runs while wait() waits).")
        .def("wait", &device::wait, py::arg("timeout_us") = 60000000u,
             "Wait for the frame (rv_wait; the timeout in device microseconds). Ctrl-C raises "
             "KeyboardInterrupt and leaves the frame started: wait() again, or reset().")
        .def("read_frame", &read_frame,
             "The last frame as a float32 array of height x width x 4 (RGBA, row 0 at the top).")
        .def(
            "frame_info_get",
            [](device& d) {
                rv_frame_info info{};
                check_status(rv_frame_info_get(d.dev(), &info), "frame_info_get");
                return info;
            },
            "Figures of the last frame (rv_frame_info_get).")
        .def(
            "render",
            [](device& d, uint32_t timeout_us) {
                {
                    rv_device* handle = d.dev();
                    rv_status st;
                    {
                        py::gil_scoped_release release;
                        st = rv_render_start(handle);
                    }
                    check_status(st, "render_start");
                }
                d.wait(timeout_us);
                return read_frame(d);
            },
            py::arg("timeout_us") = 60000000u,
            "render_start(), wait(), read_frame(): the frame as height x width x 4 float32.")
        .def(
            "device_error", [](const device& d) { return rv_device_error(d.dev()); },
            "The device's own error code (RV_SCU_ERR_*) after RV_ERR_DEVICE.")
        .def_property_readonly(
            "time_ps", [](const device& d) { return rv_vp_time_ps(d.vp()); },
            "Simulated time now, in picoseconds (rv_vp_time_ps).")
        .def(
            "stats_get",
            [](const device& d) {
                rv_vp_stats s{};
                rv_vp_stats_get(d.vp(), &s);
                py::dict out;
                out["threads"] = s.threads;
                out["computed_samples"] = s.computed_samples;
                return out;
            },
            "What the simulator did (rv_vp_stats_get): threads, computed_samples.")
        .def(
            "trace_start", [](device& d) { rv_vp_trace_start(d.vp()); },
            "Record the transactions the filter admits (an earlier recording cleared).")
        .def(
            "trace_stop", [](device& d) { rv_vp_trace_stop(d.vp()); },
            "Stop recording; the recording stays readable.")
        .def(
            "trace_set_filter",
            [](device& d, py::object target, py::object initiator, uint64_t lo, uint64_t hi) {
                const std::string t = target.is_none() ? "" : target.cast<std::string>();
                const std::string i = initiator.is_none() ? "" : initiator.cast<std::string>();
                const rv_vp_trace_filter f{target.is_none() ? nullptr : t.c_str(),
                                           initiator.is_none() ? nullptr : i.c_str(), lo, hi};
                if (rv_vp_trace_set_filter(d.vp(), &f) != 0)
                    throw py::value_error("trace_set_filter: the platform refused the filter");
            },
            py::arg("target") = py::none(), py::arg("initiator") = py::none(),
            py::arg("address_lo") = 0, py::arg("address_hi") = 0,
            "Keep only the transactions of a unit (or a prefix ending in '*'), an initiator, an "
            "address range [lo, hi).")
        .def(
            "trace_count", [](const device& d) { return rv_vp_trace_count(d.vp()); },
            "Transactions recorded.")
        .def("trace_events", &trace_events,
             "The recorded transactions, as dicts (docs/tracing.md).")
        .def(
            "trace_write",
            [](device& d, const std::string& path) {
                if (rv_vp_trace_write(d.vp(), path.c_str()) != 0)
                    throw py::value_error("trace_write: cannot write " + path);
            },
            py::arg("path"), "Write the recording as Perfetto / Chrome trace-event JSON.")
        .def("transaction_counts", &transaction_counts,
             "Transactions served per unit since the platform was built.");
}

} // namespace rv::python
