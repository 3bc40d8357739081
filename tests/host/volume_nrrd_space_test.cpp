// SPDX-License-Identifier: MIT
// NRRD's space directions (issue 15, defect 3): the spacing is each axis's direction's length,
// as 3D Slicer and ITK write it; info shows the directions and a note for a rotated or sheared
// grid; a malformed field is named.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "support/temp_folder.h"

#include "volume_io.h"

namespace {

using rv::host::volume;

class NrrdSpace : public rv::test::temp_folder_test {
protected:
    // A 2 x 2 x 2 uchar NRRD with these header lines.
    volume load(const std::string& lines)
    {
        const std::string p = (m_dir / "v.nrrd").string();
        std::ofstream(p, std::ios::binary)
            << "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\nspace: "
               "left-posterior-superior\n"
            << lines << "\n"
            << std::string(8, '\x07');
        return rv::host::load_nrrd(p);
    }
};

TEST_F(NrrdSpace, TheSpacingIsEachDirectionsLength)
{
    const volume v = load("space directions: (0.5,0,0) (0,0.5,0) (0,0,2)\n");
    EXPECT_EQ(v.spacing, (std::array<double, 3>{0.5, 0.5, 2.0})) << "was [1, 1, 1] before";
    EXPECT_TRUE(v.has_directions);
    EXPECT_TRUE(v.directions_note.empty()) << "the space's own axes: nothing to say";
    // Negative directions (RAS against LPS) have the same lengths.
    const volume r = load("space directions: (-0.8,0,0) (0,-0.8,0) (0,0,1.5)\n");
    EXPECT_EQ(r.spacing, (std::array<double, 3>{0.8, 0.8, 1.5}));
}

TEST_F(NrrdSpace, ARotatedOrShearedGridGetsANote)
{
    const double c = std::cos(0.3), s = std::sin(0.3);
    const std::string rotated = "space directions: (" + std::to_string(c) + "," +
                                std::to_string(s) + ",0) (" + std::to_string(-s) + "," +
                                std::to_string(c) + ",0) (0,0,3)\n";
    const volume v = load(rotated);
    EXPECT_NEAR(v.spacing[0], 1.0, 1e-6);
    EXPECT_DOUBLE_EQ(v.spacing[2], 3.0);
    EXPECT_NE(v.directions_note.find("rotated or oblique"), std::string::npos) << v.directions_note;
    const volume sheared = load("space directions: (1,0,0) (0.5,1,0) (0,0,1)\n");
    EXPECT_NE(sheared.directions_note.find("not orthogonal"), std::string::npos)
        << sheared.directions_note;
}

TEST_F(NrrdSpace, AMalformedFieldIsNamed)
{
    for (const char* bad :
         {"space directions: (1,0,0) (0,1,0)\n", "space directions: (1,0,0) (0,1,0) (0,0,0)\n",
          "space directions: (1 0 0) (0 1 0) (0 0 1)\n",
          "space directions: (1,0,0) (0,1,0) (0,0,1) (1,1,1)\n"}) {
        try {
            load(bad);
            ADD_FAILURE() << "accepted: " << bad;
        } catch (const std::exception& e) {
            EXPECT_NE(std::string(e.what()).find("space directions"), std::string::npos)
                << e.what();
        }
    }
}

} // namespace
