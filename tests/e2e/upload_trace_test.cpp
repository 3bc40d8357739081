// SPDX-License-Identifier: MIT
// The bus transactions of a 4 x 4 x 4 upload, against the sequence documented in docs/tracing.md.
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/perfetto_writer.h"
#include "support/golden_block.h"
#include "support/vp_device.h"

namespace {

using rv::test::expect_golden;
using rv::test::vp_device;

std::vector<std::string> record_upload_4x4x4(vp_device& d)
{
    std::vector<uint8_t> volume(4 * 4 * 4 * 2);
    for (size_t i = 0; i < volume.size(); ++i) volume[i] = static_cast<uint8_t>(i);
    rv_vp_trace_start(d.vp());
    const rv_volume_desc desc{4, 4, 4, RV_VOXEL_U16};
    EXPECT_EQ(rv_upload_volume(d.dev(), &desc, volume.data(), volume.size()), RV_OK);
    return rv::test::trace_lines(d.recorder().events());
}

TEST(UploadTrace, MatchesTheSequenceInTheDocs)
{
    vp_device d;
    expect_golden(record_upload_4x4x4(d), "upload-4x4x4");
}

TEST(UploadTrace, IsTheSameOnEveryRun)
{
    vp_device a;
    const auto first = record_upload_4x4x4(a);
    vp_device b;
    EXPECT_EQ(record_upload_4x4x4(b), first);
}

TEST(UploadTrace, ExportsPerfettoJsonWithOneTrackPerUnit)
{
    vp_device d;
    record_upload_4x4x4(d);
    std::ostringstream json;
    rv::write_perfetto_json(json, d.recorder().events());
    const std::string s = json.str();
    EXPECT_NE(s.find("\"traceEvents\""), std::string::npos);
    for (const char* unit : {"\"scu\"", "\"vmu0\"", "\"vmu3\""}) {
        EXPECT_NE(s.find(std::string("\"name\":") + unit), std::string::npos) << unit;
    }
    EXPECT_NE(s.find("\"ph\":\"X\""), std::string::npos);
}

} // namespace
