// SPDX-License-Identifier: MIT
// Volume files: raw, NRRD (raw and gzip), NIfTI-1 and MetaImage, every way they can be wrong,
// the loaders' options and the loader table.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include <gtest/gtest.h>
#include <zlib.h>

#include "volume_io.h"

namespace {

using namespace rv::host;
namespace fs = std::filesystem;

class VolumeFiles : public testing::Test {
protected:
    void SetUp() override
    {
        m_dir = fs::temp_directory_path() /
                ("rv_volume_io_" + std::to_string(::getpid()) + "_" +
                 testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }

    std::string write(const std::string& name, const std::string& bytes)
    {
        const std::string path = (m_dir / name).string();
        std::ofstream(path, std::ios::binary) << bytes;
        return path;
    }
    static std::string gzip(const std::string& data)
    {
        z_stream z{};
        deflateInit2(&z, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
        std::string out(deflateBound(&z, data.size()) + 32, '\0');
        z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
        z.avail_in = static_cast<uInt>(data.size());
        z.next_out = reinterpret_cast<Bytef*>(out.data());
        z.avail_out = static_cast<uInt>(out.size());
        deflate(&z, Z_FINISH);
        out.resize(z.total_out);
        deflateEnd(&z);
        return out;
    }
    // Expects load to throw a volume_error whose message holds `needle`.
    template <class F>
    static void expect_error(F load, const std::string& needle)
    {
        try {
            load();
            ADD_FAILURE() << "no error; expected one mentioning \"" << needle << "\"";
        } catch (const volume_error& e) {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    }
    std::string path_of(const std::string& name) const { return (m_dir / name).string(); }
    fs::path m_dir;
};

std::string bytes_0_to(size_t n)
{
    std::string s(n, '\0');
    for (size_t i = 0; i < n; ++i) s[i] = static_cast<char>(i * 7 + 3);
    return s;
}

TEST_F(VolumeFiles, RawUint8IsTakenAsIs)
{
    const std::string data = bytes_0_to(3 * 4 * 5);
    const volume v = load_raw(write("a.raw", data), {3, 4, 5}, voxel_type::u8);
    EXPECT_EQ(v.voxel_bytes, 1u);
    EXPECT_EQ(std::string(v.voxels.begin(), v.voxels.end()), data);
}

TEST_F(VolumeFiles, RawInt16IsOffsetTo16BitUnsigned)
{
    // -32768, -1, 0, 32767 little-endian
    const std::string data("\x00\x80\xff\xff\x00\x00\xff\x7f", 8);
    const volume v = load_raw(write("a.raw", data), {4, 1, 1}, voxel_type::i16);
    EXPECT_EQ(v.value_offset, 32768);
    auto word = [&](int i) { return v.voxels[2 * i] | (v.voxels[2 * i + 1] << 8); };
    EXPECT_EQ(word(0), 0);
    EXPECT_EQ(word(1), 32767);
    EXPECT_EQ(word(2), 32768);
    EXPECT_EQ(word(3), 65535);
}

TEST_F(VolumeFiles, RawSizeMismatchesAreErrors)
{
    const std::string data = bytes_0_to(59);
    expect_error(
        [&] {
            load_raw(write("short.raw", data), {3, 4, 5}, voxel_type::u8);
        },
        "truncated");
    expect_error(
        [&] {
            load_raw(write("long.raw", bytes_0_to(61)), {3, 4, 5}, voxel_type::u8);
        },
        "does not match");
    expect_error(
        [&] {
            load_raw(write("odd.raw", bytes_0_to(119)), {3, 4, 5}, voxel_type::u16);
        },
        "truncated");
    expect_error(
        [&] {
            load_raw(write("big.raw", ""), {513, 1, 1}, voxel_type::u8);
        },
        "above the machine's 512 nodes; halve it with `revolver resample");
    expect_error([&] { load_raw(write("zero.raw", ""), {1, 0, 1}, voxel_type::u8); }, "along y");
    expect_error(
        [&] {
            load_raw((m_dir / "missing.raw").string(), {1, 1, 1}, voxel_type::u8);
        },
        "cannot open");
    expect_error([] { parse_voxel_type("float"); }, "float");
}

const char* k_header = "NRRD0004\n# a comment\ntype: %s\ndimension: 3\nsizes: %s\n"
                       "encoding: %s\nendian: %s\nspacings: 1 1 2.5\n%s\n";

std::string header(const char* type, const char* sizes, const char* encoding,
                   const char* endian = "little", const char* extra = "")
{
    char buf[512];
    std::snprintf(buf, sizeof buf, k_header, type, sizes, encoding, endian, extra);
    return buf;
}

TEST_F(VolumeFiles, NrrdRawAndGzipGiveTheSameVoxels)
{
    const std::string data = bytes_0_to(5 * 3 * 2);
    const volume a = load_nrrd(write("a.nrrd", header("uchar", "5 3 2", "raw") + data));
    const volume b = load_nrrd(write("b.nrrd", header("uint8", "5 3 2", "gzip") + gzip(data)));
    EXPECT_EQ((std::array<uint32_t, 3>{5, 3, 2}), a.dims);
    EXPECT_EQ(std::string(a.voxels.begin(), a.voxels.end()), data);
    EXPECT_EQ(a.voxels, b.voxels);
    EXPECT_DOUBLE_EQ(a.spacing[2], 2.5);
}

TEST_F(VolumeFiles, NrrdBigEndianShortsAndDetachedData)
{
    const std::string be("\x01\x02\x80\x00", 4); // 0x0102, 0x8000 big-endian
    const volume v = load_nrrd(write("be.nrrd", header("ushort", "2 1 1", "raw", "big") + be));
    EXPECT_EQ(v.voxels, (std::vector<uint8_t>{0x02, 0x01, 0x00, 0x80}));
    write("data.raw", std::string("\x09\x08", 2));
    const volume d = load_nrrd(
        write("d.nhdr", header("uchar", "1 2 1", "raw", "little", "data file: data.raw\n")));
    EXPECT_EQ(d.voxels, (std::vector<uint8_t>{9, 8}));
}

TEST_F(VolumeFiles, NrrdProblemsAreNamed)
{
    const std::string data = bytes_0_to(30);
    expect_error([&] { load_nrrd(write("m.nrrd", "P5\n" + data)); }, "not a NRRD file");
    // float is read now (volume_wide_test.cpp); 64-bit integers are not.
    expect_error([&] { load_nrrd(write("t.nrrd", header("int64", "5 3 2", "raw") + data)); },
                 "type \"int64\" is not supported");
    expect_error([&] { load_nrrd(write("d.nrrd", header("uchar", "5 6", "raw") + data)); },
                 "are not 3 positive integers");
    expect_error([&] { load_nrrd(write("e.nrrd", header("uchar", "5 3 2", "bzip2") + data)); },
                 "encoding \"bzip2\"");
    expect_error(
        [&] { load_nrrd(write("s.nrrd", header("uchar", "5 3 2", "raw") + data.substr(0, 29))); },
        "truncated");
    expect_error([&] { load_nrrd(write("l.nrrd", header("uchar", "5 3 2", "raw") + data + "x")); },
                 "does not match");
    expect_error([&] { load_nrrd(write("b.nrrd", header("uchar", "600 1 1", "raw") + data)); },
                 "outside 1..512");
    expect_error(
        [&] {
            load_nrrd(write("g.nrrd", header("uchar", "5 3 2", "gzip") + gzip(data).substr(0, 12)));
        },
        "gzip data is truncated");
    std::string bad = gzip(data);
    bad[12] = static_cast<char>(bad[12] ^ 0x55);
    bad[13] = static_cast<char>(bad[13] ^ 0x55);
    expect_error([&] { load_nrrd(write("c.nrrd", header("uchar", "5 3 2", "gzip") + bad)); },
                 "gzip");
    expect_error(
        [&] {
            load_nrrd(
                write("n.nrrd", "NRRD0004\ntype: uchar\nsizes: 5 3 2\nencoding: raw\n\n" + data));
        },
        "no \"dimension\" field");
    expect_error([&] { load_nrrd(write("x.nrrd", "NRRD0004\ntype uchar\n\n")); }, "malformed");
    expect_error(
        [&] { load_nrrd(write("u.nrrd", header("short", "5 3 1", "raw", "middle") + data)); },
        "endian");
}

// A NIfTI-1 single-file image: the 348-byte header, 4 bytes of extension flag, then the voxels.
std::string nifti(int16_t datatype, int16_t bitpix, std::array<int16_t, 3> dims,
                  const std::string& voxels, float slope = 0, float inter = 0,
                  bool big_endian = false, const char* magic = "n+1")
{
    std::string h(352, '\0');
    auto put = [&](size_t o, const void* v, size_t n) {
        std::memcpy(&h[o], v, n);
        if (big_endian)
            std::reverse(h.begin() + static_cast<long>(o), h.begin() + static_cast<long>(o + n));
    };
    const int32_t size = 348;
    put(0, &size, 4);
    const int16_t dim[8] = {3, dims[0], dims[1], dims[2], 1, 1, 1, 1};
    for (int i = 0; i < 8; ++i) put(40 + 2 * i, &dim[i], 2);
    put(70, &datatype, 2);
    put(72, &bitpix, 2);
    const float pixdim[4] = {1, 0.5f, 0.75f, 2.0f};
    for (int i = 0; i < 4; ++i) put(76 + 4 * i, &pixdim[i], 4);
    const float vox_offset = 352;
    put(108, &vox_offset, 4);
    put(112, &slope, 4);
    put(116, &inter, 4);
    std::memcpy(&h[344], magic, 4);
    return h + voxels;
}

TEST_F(VolumeFiles, NiftiPlainAndGzipBothByteOrdersWithSpacingAndScaling)
{
    const std::string le("\x01\x00\xff\xff\x00\x80\x10\x00", 8); // int16 1, -1, -32768, 16
    const volume a = load_nifti(write("a.nii", nifti(4, 16, {4, 1, 1}, le, 2.0f, -1024.0f)));
    EXPECT_EQ(a.format, "nifti");
    EXPECT_EQ(a.dims, (std::array<uint32_t, 3>{4, 1, 1}));
    EXPECT_EQ(a.value_offset, 32768);
    EXPECT_DOUBLE_EQ(a.slope, 2.0);
    EXPECT_DOUBLE_EQ(a.intercept, -1024.0);
    EXPECT_DOUBLE_EQ(a.spacing[0], 0.5);
    EXPECT_DOUBLE_EQ(a.spacing[2], 2.0);
    auto word = [](const volume& v, int i) { return v.voxels[2 * i] | (v.voxels[2 * i + 1] << 8); };
    EXPECT_EQ(word(a, 0), 32769);
    EXPECT_EQ(word(a, 2), 0);
    const std::string be("\x00\x01\xff\xff\x80\x00\x00\x10", 8);
    const volume b =
        load_nifti(write("b.nii.gz", gzip(nifti(4, 16, {4, 1, 1}, be, 2.0f, -1024.0f, true))));
    EXPECT_EQ(a.voxels, b.voxels) << "big-endian, gzip";
    // A header and its image.
    write("c.img", std::string("\x05\x06", 2));
    const volume c =
        load_nifti(write("c.hdr", nifti(2, 8, {1, 2, 1}, "", 0, 0, false, "ni1").substr(0, 348)));
    EXPECT_EQ(c.voxels, (std::vector<uint8_t>{5, 6}));
    EXPECT_EQ(load_volume_file(path_of("a.nii")).voxels, a.voxels);
}

TEST_F(VolumeFiles, NiftiFloatDataIsMappedOntoSixteenBitsInItsOwnUnits)
{
    const float values[4] = {-2.5f, 0.0f, 7.5f, 10.0f};
    std::string raw(reinterpret_cast<const char*>(values), sizeof values);
    const volume v = load_nifti(write("f.nii", nifti(16, 32, {4, 1, 1}, raw)));
    EXPECT_EQ(v.voxel_bytes, 2u);
    EXPECT_EQ(v.stored_from, "float32");
    auto value = [&](int i) {
        return v.slope * ((v.voxels[2 * i] | (v.voxels[2 * i + 1] << 8)) - v.value_offset) +
               v.intercept;
    };
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(value(i), values[i], 12.5 / 65535) << i; // half a step
    std::string nan_raw = raw;
    const float nan = std::nanf("");
    std::memcpy(&nan_raw[4], &nan, 4);
    expect_error(
        [&] {
            load_nifti(write("n.nii", nifti(16, 32, {4, 1, 1}, nan_raw)));
        },
        "not a finite number");
}

TEST_F(VolumeFiles, NiftiProblemsAreNamed)
{
    expect_error([&] { load_nifti(write("s.nii", "short")); }, "348");
    std::string bad = nifti(2, 8, {2, 2, 2}, std::string(8, 'x'));
    bad[0] = 7;
    expect_error([&] { load_nifti(write("m.nii", bad)); }, "sizeof_hdr");
    expect_error(
        [&] {
            load_nifti(write("f.nii", nifti(128, 24, {2, 2, 2}, std::string(24, 'x'))));
        },
        "datatype 128");
    expect_error(
        [&] {
            load_nifti(write("t.nii", nifti(2, 8, {2, 2, 2}, std::string(7, 'x'))));
        },
        "truncated");
    expect_error(
        [&] {
            load_nifti(write("d.nii", nifti(2, 8, {600, 1, 1}, std::string(600, 'x'))));
        },
        "outside 1..512");
    expect_error(
        [&] {
            load_nifti(
                write("z.nii.gz", gzip(nifti(2, 8, {2, 2, 2}, std::string(8, 'x'))).substr(0, 40)));
        },
        "gzip");
    std::string two = nifti(2, 8, {2, 2, 2}, std::string(8, 'x'));
    two[40] = 4; // dim[0] = 4 dimensions,
    two[48] = 3; // dim[4] = 3: a time series of three volumes
    expect_error([&] { load_nifti(write("4d.nii", two)); }, "dim[4]");
}

TEST_F(VolumeFiles, MetaImageLocalDetachedAndCompressed)
{
    const std::string data = bytes_0_to(3 * 2 * 2);
    const std::string header =
        "ObjectType = Image\nNDims = 3\nDimSize = 3 2 2\nElementType = MET_UCHAR\n"
        "ElementSpacing = 0.9 0.9 3\n";
    const volume a = load_metaimage(write("a.mha", header + "ElementDataFile = LOCAL\n" + data));
    EXPECT_EQ(a.format, "metaimage");
    EXPECT_EQ(std::string(a.voxels.begin(), a.voxels.end()), data);
    EXPECT_DOUBLE_EQ(a.spacing[2], 3.0);
    write("a.raw", data);
    EXPECT_EQ(load_metaimage(write("b.mhd", header + "ElementDataFile = a.raw\n")).voxels,
              a.voxels);
    std::string z;
    {
        z.resize(compressBound(data.size()));
        uLongf n = z.size();
        compress(reinterpret_cast<Bytef*>(z.data()), &n,
                 reinterpret_cast<const Bytef*>(data.data()), data.size());
        z.resize(n);
    }
    EXPECT_EQ(load_metaimage(
                  write("c.mha", header + "CompressedData = True\nElementDataFile = LOCAL\n" + z))
                  .voxels,
              a.voxels);
    const std::string shorts("\x00\x01\x80\x00", 4);
    const volume s16 =
        load_metaimage(write("s.mha", "NDims = 3\nDimSize = 2 1 1\nElementType = MET_SHORT\n"
                                      "BinaryDataByteOrderMSB = True\nElementDataFile = LOCAL\n" +
                                          shorts));
    EXPECT_EQ(s16.value_offset, 32768);
    EXPECT_EQ(s16.voxels[0] | (s16.voxels[1] << 8), 1 + 32768);
}

TEST_F(VolumeFiles, AWindowMapsTheDataOntoEightBits)
{
    // int16 Hounsfield values -1000, 0, 1000, 3000 (stored offset by 32768).
    const std::string le("\x18\xfc\x00\x00\xe8\x03\xb8\x0b", 8);
    const volume v = load_raw(write("hu.raw", le), {4, 1, 1}, voxel_type::i16);
    double lo, hi;
    value_range(v, lo, hi);
    EXPECT_DOUBLE_EQ(lo, -1000);
    EXPECT_DOUBLE_EQ(hi, 3000);
    const volume w = apply_window(v, -1000, 1000);
    EXPECT_EQ(w.voxel_bytes, 1u);
    EXPECT_EQ(w.voxels, (std::vector<uint8_t>{0, 128, 255, 255}))
        << "0 HU: 127.5 rounds up; 3000 clamps";
    EXPECT_DOUBLE_EQ(w.intercept, -1000);
    EXPECT_DOUBLE_EQ(w.slope * 255, 2000);
    expect_error([&] { apply_window(v, 5, 5); }, "empty");
}

TEST_F(VolumeFiles, MetaImageProblemsAreNamed)
{
    const std::string data = bytes_0_to(12);
    expect_error(
        [&] {
            load_metaimage(write("a.mha", "NDims = 3\nDimSize = 3 2 2\nElementType = "
                                          "MET_LONG_LONG\nElementDataFile = LOCAL\n" +
                                              data));
        },
        "MET_LONG_LONG");
    expect_error(
        [&] {
            load_metaimage(write(
                "b.mha",
                "NDims = 2\nDimSize = 3 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n"));
        },
        "NDims is 2");
    expect_error(
        [&] {
            load_metaimage(write(
                "c.mha",
                "NDims = 3\nDimSize = 3 2 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n" +
                    data.substr(0, 5)));
        },
        "truncated");
    expect_error(
        [&] {
            load_metaimage(write("d.mha", "NDims = 3\nDimSize = 3 2 2\nElementType = MET_UCHAR\n"));
        },
        "ElementDataFile");
    expect_error(
        [&] {
            load_metaimage(write("e.mhd", "NDims = 3\nDimSize = 3 2 2\nElementType = "
                                          "MET_UCHAR\nElementDataFile = nope.raw\n"));
        },
        "cannot open");
    expect_error([&] { load_volume_file(write("x.vol", "")); }, "unknown volume format");
}

// The side limit is the loader's option: the machine's 512 nodes by default (and the message says
// how to halve a larger volume), larger only when asked for (resample), for every format.
TEST_F(VolumeFiles, TheSideLimitIsALoaderOption)
{
    const std::string raw = write("long.raw", std::string(600, 'x'));
    expect_error([&] { load_raw(raw, {600, 1, 1}, voxel_type::u8); }, "revolver resample");
    volume_load_options wide;
    wide.max_side = 1024;
    EXPECT_EQ(load_raw(raw, {600, 1, 1}, voxel_type::u8, wide).dims[0], 600u);
    const std::string nrrd =
        write("long.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 600 1 1\n"
                           "encoding: raw\n\n" +
                               std::string(600, 'x'));
    expect_error([&] { load_volume_file(nrrd); }, "outside 1..512 (the machine has 512 nodes");
    EXPECT_EQ(load_volume_file(nrrd, wide).dims[0], 600u);
    wide.max_side = 599;
    try {
        load_nrrd(nrrd, wide);
        ADD_FAILURE() << "600 > 599 accepted";
    } catch (const volume_error& e) {
        EXPECT_EQ(std::string(e.what()), nrrd + ": size 600 along x is outside 1..599")
            << "no hint";
    }
    // The default applies again: nothing is left over from the call before.
    expect_error([&] { load_nrrd(nrrd); }, "outside 1..512");
}

TEST_F(VolumeFiles, TheLoaderTableGoesByExtension)
{
    EXPECT_EQ(volume_extension_list(), ".nrrd, .nhdr, .nii, .nii.gz, .hdr, .mha, .mhd");
    for (const auto& [name, format] : {std::pair<const char*, const char*>{"a.nrrd", "nrrd"},
                                       {"a.nhdr", "nrrd"},
                                       {"dir.x/a.nii", "nifti"},
                                       {"a.nii.gz", "nifti"},
                                       {"a.hdr", "nifti"},
                                       {"a.mha", "metaimage"},
                                       {"a.mhd", "metaimage"}}) {
        const volume_loader* loader = loader_for(name);
        ASSERT_NE(loader, nullptr) << name;
        EXPECT_STREQ(loader->format, format) << name;
    }
    for (const char* name : {"a.raw", "a.gz", "a.nrrd.bak", "nrrd"}) {
        EXPECT_EQ(loader_for(name), nullptr) << name;
    }
}

} // namespace
