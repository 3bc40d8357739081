// SPDX-License-Identifier: MIT
// float32 and float64 (and int8, 32-bit integers) in NRRD and MetaImage, as NIfTI has them
// (issue 15): mapped linearly from their range onto 16 bits, the slope and intercept giving back
// the data's values; a NaN is refused; a size that does not match is named.
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "support/temp_folder.h"

#include "volume_io.h"

namespace {

using rv::host::volume;

class WideVolumes : public rv::test::temp_folder_test {
protected:
};

template <class T>
std::string bytes_of(std::initializer_list<T> values)
{
    std::string out;
    for (T v : values) {
        char b[sizeof(T)];
        std::memcpy(b, &v, sizeof(T));
        out.append(b, sizeof(T));
    }
    return out;
}

// The data's value of voxel i.
double value(const volume& v, size_t i)
{
    const unsigned stored = v.voxels[2 * i] | (v.voxels[2 * i + 1] << 8);
    return v.slope * (stored - v.value_offset) + v.intercept;
}

TEST_F(WideVolumes, NrrdFloatAndDoubleKeepTheirValues)
{
    const std::string header =
        "NRRD0004\ntype: %s\ndimension: 3\nsizes: 2 2 1\nencoding: raw\nendian: little\n\n";
    auto nrrd = [&](const char* type, const std::string& data) {
        char h[256];
        std::snprintf(h, sizeof h, header.c_str(), type);
        return rv::host::load_nrrd(write(std::string(type) + ".nrrd", h + data));
    };
    const volume f = nrrd("float", bytes_of<float>({-1.5f, 0.0f, 2.25f, 100.0f}));
    EXPECT_EQ(f.stored_from, "float32");
    EXPECT_EQ(f.voxel_bytes, 2u);
    // One step of the 16-bit mapping is (100 + 1.5) / 65535 of the data's units.
    const double step = 101.5 / 65535;
    EXPECT_NEAR(value(f, 0), -1.5, step / 2);
    EXPECT_NEAR(value(f, 2), 2.25, step / 2);
    EXPECT_NEAR(value(f, 3), 100.0, step / 2);
    const volume d = nrrd("double", bytes_of<double>({1e6, -1e6, 0.5, 0.25}));
    EXPECT_EQ(d.stored_from, "float64");
    EXPECT_NEAR(value(d, 1), -1e6, 2e6 / 65535 / 2);
    const volume i = nrrd("int", bytes_of<int32_t>({-70000, 0, 5, 70000}));
    EXPECT_EQ(i.stored_from, "int32");
    EXPECT_NEAR(value(i, 0), -70000, 140000.0 / 65535 / 2);
    EXPECT_THROW(nrrd("float", bytes_of<float>({1, NAN, 2, 3})), std::exception);
    try {
        nrrd("double", bytes_of<double>({1e308, -1e308, 0, 0}));
        ADD_FAILURE() << "a range wider than a double accepted";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("span more than a double"), std::string::npos)
            << e.what();
    }
    try {
        nrrd("float", bytes_of<float>({1, 2, 3, 4, 5}));
        ADD_FAILURE() << "a fifth float accepted";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("does not match"), std::string::npos) << e.what();
    }
}

TEST_F(WideVolumes, MetaImageFloatIsReadTheSameWay)
{
    const std::string data = bytes_of<float>({0.0f, 0.5f, 1.0f, 4.0f});
    const std::string mha = "ObjectType = Image\nNDims = 3\nDimSize = 2 2 1\n"
                            "ElementType = MET_FLOAT\nElementSpacing = 1 1 3\n"
                            "ElementDataFile = LOCAL\n" +
                            data;
    const volume v = rv::host::load_metaimage(write("v.mha", mha));
    EXPECT_EQ(v.stored_from, "float32");
    EXPECT_NEAR(value(v, 1), 0.5, 4.0 / 65535 / 2);
    EXPECT_NEAR(value(v, 3), 4.0, 4.0 / 65535 / 2);
    EXPECT_DOUBLE_EQ(v.spacing[2], 3.0);
}

} // namespace
