// SPDX-License-Identifier: MIT
// `paper-table`: the paper's performance table (s.4.4, s.5.3) from frames the model renders, the
// model's frame times beside the paper's and beside the paper's own formula.
#include <cstdio>
#include <iostream>
#include <vector>

#include "commands.h"
#include "mode_names.h"
#include "scene_frames.h"
#include "session.h"

namespace rv::cli {

// A 512^3 volume on all 512 nodes, a 512^2 screen, the default 160 / 80 ns DRAM.
int run_paper_table()
{
    scene_options so;
    loaded_scene l;
    l.s = scene_of(so);
    l.s.name = "paper table (radial ball 512^3)";
    l.s.phantom = "radial-ball";
    l.s.dims = {512, 512, 512};
    const float c = 256.0f;
    const float eye[3] = {c + 1.2f * 512, c - 1.4f * 512, c + 0.6f * 512}; // as the default scene
    for (int i = 0; i < 3; ++i) {
        l.s.view.eye[i] = eye[i];
        l.s.view.center[i] = c;
    }
    l.s.view.width = l.s.view.height = 512;
    std::cout << "Generating the 512^3 volume and uploading it (3 copies: 384 MiB of banks)...\n"
              << std::flush;
    const auto t0 = clock_type::now();
    l.v = rv::host::load_volume(l.s);
    l.lut = l.table = rv::host::build_lut(l.s, l.v);
    session m;
    double upload_ns = 0, lut_ns = 0;
    prepare(m, l, upload_ns, lut_ns);
    struct row {
        rv_model model;
        double paper_ms;   // as printed in the paper
        double formula_ms; // the paper's own formula
    };
    const row rows[] = {{RV_DISCRETE, 42, 512.0 * 512 * 160e-6},
                        {RV_CONTINUOUS, 125, 512.0 * 512 * 480e-6}};
    std::printf(
        "\nReVolver performance, s.4.4 / s.5.3: 512^3 volume, 512 x 512 screen, DRAM 160 ns "
        "random / 80 ns page mode\n\n");
    std::printf("| mode | machine cycle | model frame (simulated) | paper | paper's formula | "
                "model / formula | wall |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    for (const row& r : rows) {
        l.s.mode.model = r.model;
        check(rv_set_mode(m.dev(), &l.s.mode), "mode");
        rv_frame_info info{};
        const auto t = clock_type::now();
        render_frame(m, l, info);
        const double wall = seconds_since(t);
        const double ms = static_cast<double>(info.simulated_ns) / 1e6;
        std::printf("| %s | %.0f ns | %.3f ms (%u rays, %.1f M samples) | %.0f ms | %.2f ms | %.5f "
                    "| %.1f s |\n",
                    rv::host::name_of(rv::host::k_model_names, r.model),
                    info.machine_cycle_ps / 1e3, ms, info.rays, info.samples / 1e6, r.paper_ms,
                    r.formula_ms, ms / r.formula_ms, wall);
    }
    // Ray tracing (s.5.3): the paper's worst case, 3 intersections for every pixel. Nested
    // shells seen from their centre give it: every ray of the first 3 generations meets a shell,
    // so each pixel issues 1 + 2 + 4 + 8 = 15 rays. Fixed shares and one refractive index, so
    // that no total internal reflection cuts a ray tree short.
    std::cerr << "(generating the 512^3 nested shells and uploading them)\n";
    l.s.phantom = "nested-shells";
    l.v = rv::host::load_volume(l.s);
    std::vector<rv_lut_entry> shells(256);
    for (unsigned i = 0; i < 256; ++i) {
        shells[i] =
            i >= 100 ? rv_lut_entry{0.9f, 0.8f, 0.6f, 0.02f, 1.0f} : rv_lut_entry{0, 0, 0, 0, 1.0f};
    }
    const rv_volume_desc desc{512, 512, 512, RV_VOXEL_U8};
    check(rv_upload_volume(m.dev(), &desc, l.v.voxels.data(), l.v.voxels.size()), "upload");
    check(rv_load_lut(m.dev(), shells.data(), shells.size()), "LUT load");
    l.s.view.projection = RV_PERSPECTIVE;
    const float inside[3] = {256, 256, 256}, towards[3] = {256.3f, 512, 270};
    for (int i = 0; i < 3; ++i) {
        l.s.view.eye[i] = inside[i];
        l.s.view.center[i] = towards[i];
    }
    l.s.view.fov_deg = 60;
    check(rv_set_view(m.dev(), &l.s.view), "view");
    l.s.mode.model = RV_DISCRETE;
    l.s.mode.raytrace = 1;
    check(rv_set_mode(m.dev(), &l.s.mode), "mode");
    l.s.raytrace = rv_raytrace{100, 3, 1, RV_WEIGHT_FIXED, 0.3f, 0.7f, RV_NORMALS_PARALLEL_RAYS, 1};
    check(rv_set_raytrace(m.dev(), &l.s.raytrace), "ray tracing");
    {
        rv_frame_info info{};
        const auto t = clock_type::now();
        render_frame(m, l, info);
        const double wall = seconds_since(t);
        const double ms = static_cast<double>(info.simulated_ns) / 1e6;
        const double formula_ms = 512.0 * 512 * 15 * 640e-6;
        std::printf(
            "| ray tracing, 3 bounces (nested shells, eye inside) | %.0f ns | %.3f ms (%u rays = "
            "%.2f per pixel, %.1f M samples) | 2520 ms | %.2f ms | %.5f | %.1f s |\n",
            info.machine_cycle_ps / 1e3, ms, info.rays, info.rays / (512.0 * 512),
            info.samples / 1e6, formula_ms, ms / formula_ms, wall);
    }
    std::printf("\nupload %.1f ms simulated; total wall %.1f s\n", upload_ns / 1e6,
                seconds_since(t0));
    return 0;
}

} // namespace rv::cli
