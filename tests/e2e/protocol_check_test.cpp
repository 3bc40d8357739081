// SPDX-License-Identifier: MIT
// The base-protocol checker in the whole platform (model/common/protocol_checker.h): with
// REVOLVER_PROTOCOL_CHECK=1 (as CTest runs every test) one checker sits in every socket binding
// of the host bus, the internal bus and the pipeline's links, and a frame through the driver
// sends traffic through each of them; a broken rule would have aborted the test. Off, the
// bindings are direct and the picture and the simulated time are the same.
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/vp_device.h"

namespace {

using rv::test::vp_device;

constexpr uint32_t k_side = 16;

struct frame_result {
    std::vector<float> pixels;
    uint64_t time_ps = 0;
};

// A 16^3 ramp, half of it transparent, rendered at 24 x 24 through the driver.
frame_result render(vp_device& d)
{
    std::vector<uint8_t> v(k_side * k_side * k_side);
    for (size_t i = 0; i < v.size(); ++i) v[i] = static_cast<uint8_t>(i * 7);
    const rv_volume_desc desc{k_side, k_side, k_side, RV_VOXEL_U8};
    EXPECT_EQ(rv_upload_volume(d.dev(), &desc, v.data(), v.size()), RV_OK);
    std::vector<rv_lut_entry> lut(256);
    for (unsigned i = 0; i < 256; ++i) {
        const float opacity = i < 128 ? 0.0f : 0.1f;
        lut[i] = rv_lut_entry{i / 255.0f, 0.5f, 1.0f - i / 255.0f, opacity, 1.0f};
    }
    EXPECT_EQ(rv_load_lut(d.dev(), lut.data(), lut.size()), RV_OK);
    rv_view view = RV_VIEW_INIT;
    const float eye[3] = {-20, 30, -25}, centre[3] = {8, 8, 8}, up[3] = {0, 1, 0};
    for (int i = 0; i < 3; ++i) {
        view.eye[i] = eye[i];
        view.center[i] = centre[i];
        view.up[i] = up[i];
    }
    view.width = view.height = 24;
    EXPECT_EQ(rv_set_view(d.dev(), &view), RV_OK);
    EXPECT_EQ(rv_render_start(d.dev()), RV_OK);
    EXPECT_EQ(rv_wait(d.dev(), 0xFFFFFFFFu), RV_OK);
    frame_result r;
    r.pixels.resize(4 * 24 * 24);
    EXPECT_EQ(rv_read_frame(d.dev(), r.pixels.data(), r.pixels.size()), RV_OK);
    r.time_ps = rv_vp_time_ps(d.vp());
    return r;
}

rv_vp_config small_machine()
{
    rv_vp_config c;
    rv_vp_config_default(&c);
    c.nodes = k_side;
    return c;
}

// Sets REVOLVER_PROTOCOL_CHECK for the scope, and puts back what was there.
class checking {
public:
    explicit checking(const char* value)
    {
        const char* was = std::getenv("REVOLVER_PROTOCOL_CHECK");
        m_had = was != nullptr;
        if (m_had) m_was = was;
        setenv("REVOLVER_PROTOCOL_CHECK", value, 1);
    }
    ~checking()
    {
        if (m_had) {
            setenv("REVOLVER_PROTOCOL_CHECK", m_was.c_str(), 1);
        } else {
            unsetenv("REVOLVER_PROTOCOL_CHECK");
        }
    }

private:
    bool m_had = false;
    std::string m_was;
};

TEST(ProtocolCheck, ACheckerSitsInEveryBindingAndEachCarriesTraffic)
{
    checking on("1");
    const rv_vp_config c = small_machine();
    vp_device d(&c);
    const auto& checkers = d.machine().protocol_checkers();
    // Host bus: host -> bus, bus -> fault injector, fault injector -> SCU. Internal bus: SCU
    // and debug port -> bus, bus -> the ray generator, every node, the beam, LUT, VCP tree,
    // shading unit, frame buffer. Links: both sides of each of the five.
    EXPECT_EQ(checkers.size(), 3u + 2u + (k_side + 6u) + 10u);
    std::set<std::string> names;
    for (const auto& ch : checkers) names.insert(ch->basename());
    EXPECT_EQ(names.size(), checkers.size()) << "one binding each";
    for (const char* n : {"check_host_out", "check_scu", "check_scu_host_in", "check_scu_bus_out",
                          "check_debug_port", "check_vmu0", "check_vmu15", "check_raygen_out",
                          "check_frame_pixels_in"}) {
        EXPECT_EQ(names.count(n), 1u) << n;
    }
    render(d);
    uint32_t id = 0;
    EXPECT_EQ(d.machine().debug_access(tlm::TLM_READ_COMMAND, RV_LUT_BASE + RV_LUT_ID, &id, 4), 4u);
    for (const auto& ch : checkers) {
        EXPECT_GT(ch->transactions(), 0u) << ch->name() << " carried nothing";
    }
}

TEST(ProtocolCheck, OffTheBindingsAreDirectAndTheFrameAndItsTimeAreTheSame)
{
    frame_result checked, direct;
    {
        checking on("1");
        const rv_vp_config c = small_machine();
        vp_device d(&c);
        ASSERT_FALSE(d.machine().protocol_checkers().empty());
        checked = render(d);
    }
    {
        checking off("0");
        const rv_vp_config c = small_machine();
        vp_device d(&c);
        EXPECT_TRUE(d.machine().protocol_checkers().empty());
        direct = render(d);
    }
    EXPECT_EQ(checked.pixels, direct.pixels) << "the checker changes no bit";
    EXPECT_EQ(checked.time_ps, direct.time_ps) << "nor the simulated time";
    float sum = 0;
    for (float p : direct.pixels) sum += p;
    EXPECT_GT(sum, 1.0f) << "the frame is not empty";
}

} // namespace
