// SPDX-License-Identifier: MIT
// DICOM series (issue 15): a folder of slices the test writes with GDCM loads with the spacing
// from Pixel Spacing and the image positions, the slices in position order whatever the file
// names, the values in the data's units (Rescale Slope and Intercept); a folder with several
// series needs the UID; a missing slice, mixed sizes, two slices at one place and a transfer
// syntax GDCM cannot decode are refused by name.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "support/dicom_writer.h"
#include "support/temp_folder.h"

#include "volume_io.h"

namespace {

using rv::host::volume;
using rv::test::dicom_slice;

// A series' geometry: nx x ny x nz, and the stored value each voxel gets.
struct series_spec {
    uint32_t nx = 5, ny = 3, nz = 6;
    double row_spacing = 0.75, column_spacing = 0.5, step = 2.5, z0 = -40.0;
    double slope = 1.0, intercept = -1024.0;
    std::string uid = "1.2.826.0.1.3680043.2.1125.7";
};

int16_t stored_at(uint32_t x, uint32_t y, uint32_t z)
{
    return static_cast<int16_t>(x + 10 * y + 100 * z - 300);
}

class DicomSeries : public rv::test::temp_folder_test {
protected:
    dicom_slice slice_of(const series_spec& s, uint32_t z) const
    {
        dicom_slice d;
        d.columns = s.nx;
        d.rows = s.ny;
        d.pixel_spacing = {s.row_spacing, s.column_spacing};
        d.position = {-10.0, 20.0, s.z0 + s.step * z};
        d.slope = s.slope;
        d.intercept = s.intercept;
        d.series_uid = s.uid;
        for (uint32_t y = 0; y < s.ny; ++y)
            for (uint32_t x = 0; x < s.nx; ++x) d.pixels.push_back(stored_at(x, y, z));
        return d;
    }
    // Writes the series into `folder` (under the test's folder); slice z goes to a file whose
    // name sorts in another order than the positions, as scanners' numbering often does.
    std::string write_series(const std::string& folder, const series_spec& s,
                             void (*edit)(uint32_t z, dicom_slice&) = nullptr) const
    {
        const std::filesystem::path dir = m_dir / folder;
        std::filesystem::create_directories(dir);
        for (uint32_t z = 0; z < s.nz; ++z) {
            dicom_slice d = slice_of(s, z);
            if (edit != nullptr) edit(z, d);
            const uint32_t name = (z * 7 + 3) % 11; // 3, 10, 6, 2, 9, 5: not in z order
            rv::test::write_dicom_slice(
                (dir / ("IM" + std::to_string(name) + s.uid.substr(s.uid.size() - 1))).string(), d);
        }
        return dir.string();
    }
    static void expect_error(const std::string& folder, const std::string& what,
                             const std::string& series = {})
    {
        rv::host::volume_load_options options;
        options.series = series;
        try {
            rv::host::load_volume_file(folder, options);
            ADD_FAILURE() << "no error, expected one containing \"" << what << "\"";
        } catch (const rv::host::volume_error& e) {
            EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
        }
    }
};

TEST_F(DicomSeries, LoadsWithTheSpacingOrderAndValuesOfItsSlices)
{
    const series_spec s;
    const std::string dir = write_series("ct", s);
    write("ct/README.txt", "not a DICOM file: skipped");
    const volume v = rv::host::load_volume_file(dir);
    EXPECT_EQ(v.format, "dicom");
    EXPECT_EQ(v.series, s.uid);
    EXPECT_EQ(v.dims, (std::array<uint32_t, 3>{s.nx, s.ny, s.nz}));
    // Pixel Spacing is (between rows, between columns): x is the columns' 0.5 mm.
    EXPECT_DOUBLE_EQ(v.spacing[0], 0.5);
    EXPECT_DOUBLE_EQ(v.spacing[1], 0.75);
    EXPECT_NEAR(v.spacing[2], 2.5, 1e-9) << "from the positions";
    EXPECT_TRUE(v.directions_note.empty()) << v.directions_note;
    ASSERT_EQ(v.voxel_bytes, 2u);
    for (uint32_t z = 0; z < s.nz; ++z)
        for (uint32_t y = 0; y < s.ny; ++y)
            for (uint32_t x = 0; x < s.nx; ++x) {
                const size_t i = x + s.nx * (y + s.ny * static_cast<size_t>(z));
                ASSERT_DOUBLE_EQ(rv::host::data_value(v, rv::host::stored_value(v, i)),
                                 stored_at(x, y, z) + s.intercept)
                    << "voxel " << x << "," << y << "," << z << " (order or rescale wrong)";
            }
}

TEST_F(DicomSeries, SlicesAreOrderedAlongTheNormalNotByPositionSign)
{
    // A sagittal stack: rows along y, columns along z, so the normal is x (row x column); the
    // positions step along x. Stepping down the patient's x, in reverse z order of writing.
    series_spec s;
    s.nz = 4;
    const std::string dir = write_series("sagittal", s, [](uint32_t z, dicom_slice& d) {
        d.orientation = {0, 1, 0, 0, 0, -1};
        d.position = {7.0 - 3.0 * z, 0, 0};
    });
    const volume v = rv::host::load_volume_file(dir);
    EXPECT_NEAR(v.spacing[2], 3.0, 1e-9);
    // Normal = (0,1,0) x (0,0,-1) = (-1,0,0): along it slice z is at 3 z - 7, so the slices keep
    // the order they were written in (sorting by the x position, or by name, would not).
    for (uint32_t z = 0; z < s.nz; ++z)
        EXPECT_DOUBLE_EQ(rv::host::data_value(v, rv::host::stored_value(v, s.nx * s.ny * z)),
                         stored_at(0, 0, z) + s.intercept);
    EXPECT_NE(v.directions_note.find("rotated"), std::string::npos) << v.directions_note;
}

TEST_F(DicomSeries, AFolderWithTwoSeriesNeedsTheUid)
{
    series_spec a, b;
    b.uid = "1.2.826.0.1.3680043.2.1125.8";
    b.nx = 2;
    write_series("two", a);
    const std::string dir = write_series("two", b);
    expect_error(dir, "holds 2 series");
    expect_error(dir, a.uid + " (CT, 6 files)");
    expect_error(dir, "no series 1.2.3 in it", "1.2.3");
    rv::host::volume_load_options options;
    options.series = b.uid;
    EXPECT_EQ(rv::host::load_volume_file(dir, options).dims[0], 2u);
}

TEST_F(DicomSeries, AMissingSliceIsNamed)
{
    const std::string dir = write_series("gap", series_spec{});
    std::filesystem::remove(std::filesystem::path(dir) / "IM27"); // z = 3 of 0..5
    expect_error(dir, "a missing slice?");
    expect_error(dir, "5.000000 mm between IM67");
}

TEST_F(DicomSeries, MixedSizesAndTwoSlicesAtOnePlaceAreRefused)
{
    const std::string mixed = write_series("mixed", series_spec{}, [](uint32_t z, dicom_slice& d) {
        if (z != 2) return;
        d.rows = 4;
        d.pixels.resize(static_cast<size_t>(d.columns) * d.rows, 0);
    });
    expect_error(mixed, "differ in size");
    const std::string twice = write_series("twice", series_spec{}, [](uint32_t z, dicom_slice& d) {
        if (z == 4) d.position[2] -= 2.5;
    });
    expect_error(twice, "are at the same position");
}

TEST_F(DicomSeries, CompressedSlicesLoadAsTheSameValuesOrAreNamed)
{
    const std::string plain = write_series("plain", series_spec{});
    const std::string jpeg = write_series("jpeg", series_spec{},
                                          [](uint32_t, dicom_slice& d) { d.jpeg_lossless = true; });
    EXPECT_EQ(rv::host::load_volume_file(jpeg).voxels, rv::host::load_volume_file(plain).voxels);
    const std::string mpeg =
        write_series("mpeg", series_spec{}, [](uint32_t, dicom_slice& d) { d.undecodable = true; });
    expect_error(mpeg, "could not be decoded");
    expect_error(mpeg, "1.2.840.10008.1.2.4.100");
}

TEST_F(DicomSeries, ARescalePerSliceKeepsTheDataValues)
{
    const std::string dir = write_series("pet", series_spec{}, [](uint32_t z, dicom_slice& d) {
        d.slope = 0.5 + z;
        d.intercept = 3.0 * z;
    });
    const volume v = rv::host::load_volume_file(dir);
    EXPECT_NE(v.stored_from.find("per slice"), std::string::npos) << v.stored_from;
    double worst = 0;
    for (uint32_t z = 0; z < 6; ++z)
        for (uint32_t x = 0; x < 5; ++x) {
            const double want = (0.5 + z) * stored_at(x, 1, z) + 3.0 * z;
            const size_t i = x + 5 * (1 + 3 * z);
            worst = std::max(
                worst, std::fabs(rv::host::data_value(v, rv::host::stored_value(v, i)) - want));
        }
    EXPECT_LE(worst, 0.5 * v.slope + 1e-9) << "within half a 16-bit step of the range";
}

TEST_F(DicomSeries, UnsignedSlicesAndATiltedStack)
{
    const std::string dir = write_series("tilt", series_spec{}, [](uint32_t z, dicom_slice& d) {
        d.unsigned_pixels = true;
        for (int16_t& p : d.pixels) p = static_cast<int16_t>(p + 1000);
        d.position[1] += 0.4 * z; // gantry tilt: the stack leans along y
    });
    const volume v = rv::host::load_volume_file(dir);
    EXPECT_EQ(v.file_type, rv::host::voxel_type::u16);
    EXPECT_DOUBLE_EQ(rv::host::data_value(v, rv::host::stored_value(v, 0)),
                     stored_at(0, 0, 0) + 1000 - 1024);
    EXPECT_NE(v.directions_note.find("not orthogonal"), std::string::npos) << v.directions_note;
}

// An MR series with a Rescale Slope/Intercept (as Philips scanners write them) keeps its units.
// (GDCM 3.0.21 reads it for MR Image Storage even unforced; the loader forces it regardless, for
// the SOP classes an ImageHelper version may leave out.)
TEST_F(DicomSeries, AnMrSeriesKeepsItsRescale)
{
    series_spec s;
    s.slope = 2.5;
    s.intercept = 10.0;
    const std::string dir = write_series("mr", s, [](uint32_t, dicom_slice& d) {
        d.modality = "MR";
        d.sop_class = "1.2.840.10008.5.1.4.1.1.4"; // MR Image Storage
    });
    const volume v = rv::host::load_volume_file(dir);
    EXPECT_DOUBLE_EQ(v.slope, 2.5);
    EXPECT_DOUBLE_EQ(v.intercept, 10.0);
    EXPECT_DOUBLE_EQ(rv::host::data_value(v, rv::host::stored_value(v, 0)),
                     2.5 * stored_at(0, 0, 0) + 10.0);
}

TEST_F(DicomSeries, AFolderWithoutDicomFilesIsNamed)
{
    write("x.txt", "hello");
    expect_error(m_dir.string(), "none of its 1 files is a DICOM image");
}

} // namespace
