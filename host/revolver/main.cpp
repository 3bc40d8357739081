// SPDX-License-Identifier: MIT
// revolver: the host program of the virtual platform. It reaches the machine only through the
// driver API (revolver.h) and the virtual platform's HAL port (revolver_vp.h). This file wires
// the command line (CLI11) to the subcommands (commands.h), which live one group to a file.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "memory_budget.h"
#include "revolver/revolver.h"
#include "revolver/revolver_regs.h"
#include "session.h"
#include "volume_io.h"

using namespace rv::cli;

namespace {

void add_scene_options(CLI::App* cmd, scene_options& o)
{
    cmd->add_option("scene", o.path,
                    "Scene file (JSON, docs/scene-format.md); default: the built-in scene")
        ->check(CLI::ExistingFile);
    cmd->add_option("--model", o.model, "Override the scene's volume model")
        ->check(CLI::IsMember({"discrete", "continuous"}));
    cmd->add_option("--projection", o.projection, "Override the scene's projection")
        ->check(CLI::IsMember({"parallel", "perspective"}));
    cmd->add_option("--size", o.size, "Override the image size: N x N pixels")
        ->check(CLI::Range(1u, RV_MAX_IMAGE_SIDE));
    cmd->add_option("--view", o.view,
                    "Look from the patient's side (LPS axes) instead of the scene's eye: anterior, "
                    "posterior, left, right, superior, inferior")
        ->check(CLI::IsMember(rv::host::view_names()));
    cmd->add_flag("--fit", o.fit, "Frame the volume (its bounding sphere fills the view)");
    cmd->add_option("--normals", o.normals,
                    "Ray tracing: where a hit's normal comes from, parallel-rays (the paper's) or "
                    "gradient (a what-if, docs/design.md)")
        ->check(CLI::IsMember({"parallel-rays", "gradient"}));
    cmd->add_option("--supersample", o.supersample,
                    "Ray tracing: K x K primary rays a pixel (a what-if; K^2 the rays and cycles)")
        ->check(CLI::Range(1u, RV_RT_MAX_SUPERSAMPLE));
    // Process-wide (memory_budget.h): what the volume and image need is checked against it
    // before anything is allocated for them.
    cmd->add_option_function<std::string>(
           "--max-memory",
           [](const std::string& text) {
               rv::host::set_memory_budget(rv::host::parse_memory_size(text));
           },
           "Memory the run may use, e.g. 512M or 4G (default: 3/4 of the machine's, a "
           "container's or an address-space limit's, whichever is least)")
        ->check(CLI::Validator(
            [](std::string& text) {
                try {
                    rv::host::parse_memory_size(text);
                    return std::string();
                } catch (const std::exception& e) {
                    return std::string(e.what());
                }
            },
            "SIZE"));
}

// The simulator's options (session.h) on a subcommand that renders.
void add_simulator_options(CLI::App* cmd, simulator_options& o)
{
    cmd->add_option("--threads", o.threads,
                    "Simulator threads for the stage kernels (default: every core)")
        ->check(CLI::Range(1u, 1024u));
    cmd->add_flag("--exhaustive", o.exhaustive,
                  "Compute every sample (default: leave out what cannot change the image; the "
                  "same bits)");
    cmd->add_option("--early-termination", o.early_termination,
                    "Stop computing a ray once its transparency is below T, 0 < T < 1 (a "
                    "simulator approximation: no composited channel moves by more than T; "
                    "depth-gradient shading can move more; default off)")
        ->check(CLI::Validator(
            [](std::string& s) {
                try {
                    const double t = std::stod(s);
                    if (t > 0.0 && t < 1.0) return std::string();
                } catch (...) {
                }
                return "must be a number with 0 < T < 1, not " + s;
            },
            "0 < T < 1"));
}

// The subcommand nearest to a mistyped one (edit distance at most 2), or "".
std::string nearest_subcommand(const CLI::App& app, const std::string& typed)
{
    auto distance = [](const std::string& a, const std::string& b) {
        std::vector<size_t> row(b.size() + 1);
        for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
        for (size_t i = 1; i <= a.size(); ++i) {
            size_t diagonal = row[0];
            row[0] = i;
            for (size_t j = 1; j <= b.size(); ++j) {
                const size_t up = row[j];
                row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
                diagonal = up;
            }
        }
        return row[b.size()];
    };
    std::string best;
    size_t best_distance = 3; // 0: the name itself
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
        const size_t d = distance(typed, sub->get_name());
        if (d < best_distance) {
            best_distance = d;
            best = sub->get_name();
        }
    }
    return best;
}

} // namespace

int main(int argc, char** argv)
{
    catch_interrupts();
    CLI::App app{"revolver: the ReVolver virtual platform (SystemC TLM-2.0 model of the 1995 "
                 "Kyoto University volume-rendering machine)"};
    app.require_subcommand(1);
    app.fallthrough(); // --quiet after the subcommand too
    app.set_version_flag("--version", std::string("revolver ") + REVOLVER_VERSION +
                                          " (driver API " + std::to_string(RV_API_VERSION) + ")");
    app.option_defaults()->always_capture_default(); // every option's help shows its default
    bool quiet = false;
    app.add_flag("-q,--quiet", quiet,
                 "Print nothing on standard output (errors still go to "
                 "standard error)");
    std::string help_topic;
    CLI::App* help = app.add_subcommand("help", "Print the help of revolver or of a subcommand");
    help->add_option("subcommand", help_topic, "The subcommand");

    render_options rd;
    CLI::App* render = app.add_subcommand(
        "render", "Render a scene (default: the built-in 256^3 Shepp-Logan phantom, translucent) "
                  "through the virtual platform");
    add_scene_options(render, rd.scene);
    CLI::Option* render_output =
        render->add_option("-o,--output", rd.exr_path, "OpenEXR output (32-bit float RGBA)");
    CLI::Option* render_png = render->add_option(
        "--png", rd.png_path,
        "Also write an 8-bit sRGB PNG preview (default without -o: out/default.png)");
    render->add_option("--report", rd.report_path, "Also write the report JSON here");
    render->add_option("--trace", rd.trace_path,
                       "Write the frame's bus and link trace (Perfetto JSON)");
    render->add_flag("--trace-upload", rd.trace_upload,
                     "The trace also records the volume upload and the LUT load");
    render
        ->add_option("--inject", rd.inject,
                     "Inject a fault at its N-th occurrence (default 1): bus-error, no-answer, "
                     "lost-irq, bank-flip or bad-burst (docs/reliability.md, \"Faults\")")
        ->type_name("FAULT[@N]")
        ->check(CLI::Validator(
            [](std::string& text) {
                uint32_t fault = 0;
                uint64_t n = 0;
                char error[160];
                return rv_vp_fault_parse(text.c_str(), &fault, &n, error, sizeof error) == 0
                           ? std::string()
                           : std::string(error);
            },
            ""));
    render->add_flag("--verify-upload", rd.verify_upload,
                     "Check the upload: the SCU's sum of the volume it received and the VMU "
                     "banks' sums read back against the driver's own");
    simulator_options sim;
    add_simulator_options(render, sim);

    bench_options bn;
    CLI::App* bench = app.add_subcommand("bench", "Benchmarks");
    bench->require_subcommand(1);
    CLI::App* bench_frame = bench->add_subcommand(
        "frame", "Render a frame through the virtual platform and the plain renderer; print the "
                 "median wall times, their ratio and samples per second");
    add_scene_options(bench_frame, bn.scene);
    bench_frame->add_option("--runs", bn.runs, "Frames per renderer")->check(CLI::Range(1u, 100u));
    bench_frame->add_flag("--json", bn.json, "Print one JSON object on one line");
    add_simulator_options(bench_frame, sim);

    conflict_options cf;
    CLI::App* bench_conflicts = bench->add_subcommand(
        "conflicts", "Frame time against view angle for each memory organisation (triple, skewed, "
                     "slices) x sampling (principal-axis, equal-step), with bank accounting (CSV)");
    bench_conflicts->add_option("--sizes", cf.sizes, "Volume sides (each 1..512)")
        ->check(CLI::Range(1u, 512u));
    bench_conflicts->add_option("--step", cf.step_deg, "Angle step in degrees")
        ->check(CLI::Range(0.5, 90.0));
    bench_conflicts->add_option("--image", cf.image, "Image side in pixels")
        ->check(CLI::Range(1u, RV_MAX_IMAGE_SIDE));
    bench_conflicts->add_option("--model", cf.model, "Volume model")
        ->check(CLI::IsMember({"discrete", "continuous"}));
    bench_conflicts->add_option("--csv", cf.csv_path, "Write the CSV here (default: stdout)");

    speed_error_options se;
    CLI::App* bench_error = bench->add_subcommand(
        "speed-vs-error",
        "For each scene (the phantoms, or scene files) and datapath configuration "
        "(classification, model, opacity correction, precision): simulated frame time, wall time "
        "and error against the reference (CSV)");
    bench_error->add_option("--side", se.side, "Volume side (1..512)")->check(CLI::Range(1u, 512u));
    bench_error->add_option("--image", se.image, "Image side")->check(CLI::Range(1u, 2048u));
    bench_error->add_option("--step", se.step, "Reference step in voxels")
        ->check(CLI::Range(1e-3, 1.0));
    bench_error->add_option("--csv", se.csv_path, "Write the CSV here (default: stdout)");
    bench_error->add_flag("--append", se.append, "Add the lines to the CSV file (no header)");
    bench_error
        ->add_option("--scene", se.scenes,
                     "Also measure this scene file (its own volume, camera and transfer function; "
                     "its shading left out); repeatable")
        ->check(CLI::ExistingFile);
    bench_error->add_flag("--only-scenes", se.only_scenes,
                          "Leave the phantoms (Shepp-Logan, radial ball, thin band) out");
    add_simulator_options(bench_error, sim);
    add_simulator_options(bench_conflicts, sim);

    upload_options up;
    CLI::App* upload = app.add_subcommand(
        "upload", "Upload the default volume (Shepp-Logan phantom) and LUT through the SCU and "
                  "print the report");
    upload->add_option("--side", up.side, "Phantom side in voxels (1..512)")
        ->check(CLI::Range(1u, 512u));
    upload->add_option("--report", up.report_path, "Also write the report JSON here");
    upload->add_option("--trace", up.trace_path, "Write the bus trace (Perfetto JSON) here");
    add_simulator_options(upload, sim);

    reference_options rf;
    CLI::App* reference = app.add_subcommand(
        "reference", "Render a scene with the high-accuracy reference (double, equal steps, "
                     "trilinear, opacity corrected for the step): the ground truth for errors");
    add_scene_options(reference, rf.scene);
    reference->add_option("-o,--output", rf.exr_path, "OpenEXR output (32-bit float RGBA)");
    reference->add_option("--png", rf.png_path, "Also write an 8-bit sRGB PNG preview");
    reference->add_option("--report", rf.report_path, "Also write the report JSON here");
    reference->add_option("--step", rf.step, "Largest step along the ray, in voxels")
        ->check(CLI::Range(1e-3, 1.0));

    compare_options cp;
    CLI::App* compare = app.add_subcommand(
        "compare", "Error between two EXR images: RMSE, PSNR, max absolute error per channel and "
                   "overall (JSON); optionally a false-colour difference image");
    compare->add_option("a", cp.a, "First image (EXR)")->required()->check(CLI::ExistingFile);
    compare->add_option("b", cp.b, "Second image (EXR)")->required()->check(CLI::ExistingFile);
    compare->add_option("--diff", cp.diff_path, "Write the difference as a false-colour PNG");
    compare
        ->add_option("--full-scale", cp.full_scale,
                     "Difference at the top of the colour ramp (default: the largest)")
        ->check(CLI::PositiveNumber);

    CLI::App* paper = app.add_subcommand(
        "paper-table", "Render the paper's configurations (512^3, 512^2, 160/80 ns) and print the "
                       "model's frame times beside the paper's (s.4.4, s.5.3)");
    add_simulator_options(paper, sim);

    info_options io;
    CLI::App* info = app.add_subcommand(
        "info", "Print what a volume file holds: dims, type, spacing, value range, histogram");
    info->add_option("volume", io.path,
                     "Volume file (" + rv::host::volume_extension_list() +
                         ", a folder of DICOM files, or raw with --dims and --type)")
        ->required()
        ->check(CLI::ExistingPath);
    info->add_option("--dims", io.dims, "Raw files: NX NY NZ")->expected(3);
    info->add_option("--type", io.type, "Raw files: voxel type")
        ->check(CLI::IsMember({"uint8", "uint16", "int16"}));
    info->add_option(
        "--series", io.series,
        "DICOM folders: the series' Series Instance UID (needed when it holds several)");

    resample_options rs;
    CLI::App* resample = app.add_subcommand(
        "resample", "Halve a volume (2 x 2 x 2 means) until every side fits 512; writes NRRD");
    resample->add_option("volume", rs.path, "Volume file or DICOM folder (as for info)")
        ->required()
        ->check(CLI::ExistingPath);
    resample->add_option("-o,--output", rs.output, "Output NRRD file")->required();
    resample->add_option("--dims", rs.dims, "Raw files: NX NY NZ")->expected(3);
    resample->add_option("--type", rs.type, "Raw files: voxel type")
        ->check(CLI::IsMember({"uint8", "uint16", "int16"}));
    resample->add_option("--series", rs.series, "DICOM folders: the series (as for info)");

    orbit_options ob;
    CLI::App* orbit = app.add_subcommand(
        "orbit", "Render an orbit around the scene's centre: numbered PNGs, an animated GIF and a "
                 "report per frame");
    add_scene_options(orbit, ob.scene);
    add_simulator_options(orbit, sim);
    orbit->add_option("--frames", ob.frames, "Frames in the orbit")->check(CLI::Range(1u, 3600u));
    orbit->add_option("-o,--output", ob.dir, "Output folder");
    orbit->add_option("--delay-ms", ob.delay_ms, "GIF delay between frames (steps of 10 ms)")
        ->check(CLI::Range(10u, 10000u));

    export_options ex;
    CLI::App* exporter = app.add_subcommand(
        "export", "Write a scene's volume (NRRD, as the machine receives it) and what the driver "
                  "is given for it (view, mode, sampled LUT: JSON), for other renderers");
    add_scene_options(exporter, ex.scene);
    exporter->add_option("--volume", ex.volume_path, "Write the volume here (NRRD)");
    exporter->add_option("--setup", ex.setup_path, "Write the driver's settings here (JSON)");

    vp_options vo;
    CLI::App* vp = app.add_subcommand(
        "vp", "Run the platform as its own process: serve the driver's HAL (registers, blocks, "
              "interrupt) to one client at a time over a socket (docs/vp-protocol.md) until "
              "SIGINT or SIGTERM; print the report on exit");
    vp->add_option("--listen", vo.listen, "unix:PATH, or 127.0.0.1:PORT (PORT 0: any free one)")
        ->required();
    vp->add_option("--nodes", vo.nodes, "VMU nodes (1..512)")->check(CLI::Range(1u, RV_MAX_NODES));
    vp->add_option("--clients", vo.clients, "Stop after serving this many clients");
    vp->add_option("--trace", vo.trace_path,
                   "Record every transaction; write them as Perfetto JSON here on exit");
    vp->add_option("--report", vo.report_path, "Also write the report as JSON here");
    vp->add_option("--message-timeout-ms", vo.message_timeout_ms,
                   "Drop a client whose message does not come whole within this time")
        ->check(CLI::Range(1u, 3600000u));
    add_simulator_options(vp, sim);

    serve_options sv;
    CLI::App* serve = app.add_subcommand(
        "serve", "Serve the interactive viewer: a local web page that drives the virtual platform "
                 "as the view moves (docs/viewer.md); Ctrl-C stops");
    add_scene_options(serve, sv.scene);
    serve->add_option("--listen", sv.listen, "127.0.0.1:PORT (PORT 0: any free one)")
        ->capture_default_str();
    add_simulator_options(serve, sim);

    CLI::App* default_scene = app.add_subcommand(
        "default-scene", "Print the built-in default scene as a scene file to start from");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // A mistyped subcommand: name the nearest one.
        if (argc > 1 && argv[1][0] != '-' && nearest_subcommand(app, argv[1]) != argv[1]) {
            const std::string near = nearest_subcommand(app, argv[1]);
            std::cerr << "revolver: unknown subcommand '" << argv[1] << "'"
                      << (near.empty() ? "" : "; did you mean '" + near + "'?")
                      << " (revolver --help lists them)\n";
            return 2;
        }
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    }
    if (help->parsed()) {
        if (help_topic.empty()) { // app.help() would give the help subcommand's own
            std::cout << app.get_formatter()->make_help(&app, "revolver",
                                                        CLI::AppFormatMode::Normal);
            return 0;
        }
        const CLI::App* topic = nullptr;
        try {
            topic = app.get_subcommand(help_topic);
        } catch (const CLI::OptionNotFound&) {
        }
        if (topic == nullptr || topic == help) {
            std::cerr << "revolver help: no subcommand '" << help_topic << "'\n";
            return 2;
        }
        std::cout << topic->help();
        return 0;
    }
    // --quiet silences reports; where standard output is the command's output, it is refused.
    if (quiet) {
        const bool csv_to_stdout = (bench_conflicts->parsed() && cf.csv_path.empty()) ||
                                   (bench_error->parsed() && se.csv_path.empty());
        for (const CLI::App* c : {default_scene, info, compare, vp, bench_frame, paper}) {
            if (c->parsed() || csv_to_stdout) {
                std::cerr << "revolver: --quiet: the output of "
                          << (csv_to_stdout ? "bench" : c->get_name())
                          << " is standard output; redirect it instead\n";
                return 2;
            }
        }
        if (std::freopen("/dev/null", "w", stdout) == nullptr) return 1;
    }
    // A GIF stores delays in hundredths of a second: anything else would be rounded.
    if (orbit->parsed() && ob.delay_ms % 10 != 0) {
        std::cerr << "revolver orbit: --delay-ms: GIF delays are in steps of 10 ms, not "
                  << ob.delay_ms << "\n";
        return 2;
    }
    set_simulator_options(sim);
    try {
        if (render->parsed()) {
            // The default output is a pair: an earlier run's preview beside a new EXR would
            // show another picture than the EXR holds.
            if (render_output->count() == 0 && render_png->count() == 0)
                rd.png_path = "out/default.png";
            return run_render(rd);
        }
        if (bench_frame->parsed()) return run_bench(bn);
        if (bench_conflicts->parsed()) return run_conflicts(cf);
        if (bench_error->parsed()) return run_speed_vs_error(se);
        if (upload->parsed()) return run_upload(up);
        if (paper->parsed()) return run_paper_table();
        if (reference->parsed()) return run_reference(rf);
        if (compare->parsed()) return run_compare(cp);
        if (info->parsed()) return run_info(io);
        if (orbit->parsed()) return run_orbit(ob);
        if (resample->parsed()) return run_resample(rs);
        if (default_scene->parsed()) return run_default_scene();
        if (exporter->parsed()) return run_export(ex);
        if (vp->parsed()) return run_vp(vo);
        if (serve->parsed()) return run_serve(sv);
    } catch (const std::exception& e) {
        std::cerr << "revolver: " << e.what() << '\n';
        return 1;
    }
    return 2;
}
