// SPDX-License-Identifier: MIT
// What the fuzz harnesses found (docs/reliability.md), as tests of the release build too: each
// input that once crashed a reader or made it allocate gigabytes is refused with an error that
// names the file, and the DICOM length check passes every file GDCM writes (plain and JPEG
// lossless) and refuses one whose element claims more bytes than the file holds. The files on
// which GDCM itself aborts or allocates gigabytes are refused too: the series is read in a child
// process (volume_dicom_child.cpp), and this test process goes on.
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <sys/wait.h>

#include <gtest/gtest.h>

#include "support/dicom_writer.h"
#include "support/temp_folder.h"

#include "dicom_checks.h"
#include "image_writer.h"
#include "lut_import.h"
#include "memory_budget.h"
#include "scene.h"
#include "volume_dicom_reader.h"
#include "volume_io.h"

namespace {

namespace fs = std::filesystem;
using rv::host::volume_error;

std::string corpus(const std::string& harness, const std::string& name)
{
    return std::string(RV_SOURCE_DIR) + "/tests/fuzz/corpus/" + harness + "/" + name;
}

std::string bytes_of(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

class FuzzFindings : public rv::test::temp_folder_test {
protected:
    // The corpus input without its form byte, as the file `name` (fuzz_volume.cpp's layout).
    std::string as_file(const std::string& harness, const std::string& input,
                        const std::string& name) const
    {
        return write(name, bytes_of(corpus(harness, input)).substr(1));
    }
};

template <class F>
std::string error_of(F&& f)
{
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "no error";
}

TEST_F(FuzzFindings, ADataFileNamedWithANulIsRefusedNotReadAsTheFolder)
{
    write("data.raw", std::string(4096, '\x01'));
    const std::string path = as_file("fuzz_nrrd", "crash-data-file-name-with-nul", "v.nhdr");
    const std::string e = error_of([&] { rv::host::load_nrrd(path); });
    EXPECT_NE(e.find("not a file name (it holds control characters)"), std::string::npos) << e;
}

TEST_F(FuzzFindings, DataFileNamesThatAreNotUtf8AreRefusedWithTheirBytesReplaced)
{
    const std::string nrrd = as_file("fuzz_nrrd", "crash-data-file-name-not-utf8", "v.nhdr");
    const std::string e1 = error_of([&] { rv::host::load_nrrd(nrrd); });
    EXPECT_NE(e1.find("not a file name"), std::string::npos) << e1;
    const std::string mha = as_file("fuzz_metaimage", "crash-data-file-name-not-utf8", "v.mhd");
    const std::string e2 = error_of([&] { rv::host::load_metaimage(mha); });
    EXPECT_NE(e2.find("not a file name"), std::string::npos) << e2;
}

TEST_F(FuzzFindings, AFolderIsNotReadAsAVolumeOrASceneOrATransferFunction)
{
    const std::string dir = m_dir.string();
    EXPECT_NE(error_of([&] { rv::host::load_nrrd(dir); }).find("not a regular file"),
              std::string::npos);
    EXPECT_NE(error_of([&] { rv::host::load_scene(dir); }).find("not a file"), std::string::npos);
    EXPECT_NE(error_of([&] { rv::host::import_slicer_vp(dir); }).find("cannot open"),
              std::string::npos);
}

TEST_F(FuzzFindings, AnExrWhoseHeaderClaimsGigabytesIsRefusedBeforeOpenExrAllocates)
{
    // Refused by OpenEXRCore's reading of the header (its message), not by the C++ reader after
    // it allocated (which ends "Early end of file").
    for (const char* name : {"oom-string-attribute", "oom-string-attribute-after-duplicates"}) {
        const std::string path = write("big.exr", bytes_of(corpus("fuzz_exr", name)));
        const std::string e = error_of([&] { rv::host::read_exr(path); });
        EXPECT_EQ(e.rfind("cannot read " + path + ": ", 0), 0u) << e;
        EXPECT_NE(e.find("ttribute"), std::string::npos) << name << ": " << e;
        EXPECT_EQ(e.find("Early end of file"), std::string::npos) << name << ": " << e;
    }
}

TEST_F(FuzzFindings, ANumberBeyondADoubleInAParaViewFileIsAnErrorNamingTheFile)
{
    const std::string path =
        write("tf.json", bytes_of(corpus("fuzz_lut_import", "crash-number-overflow")).substr(1));
    const std::string e = error_of([&] { rv::host::import_paraview(path, ""); });
    EXPECT_NE(e.find(path + ": not valid JSON"), std::string::npos) << e;
    const std::string scene = write("s.json", R"({"camera": {"fov_deg": 1e3000}})");
    const std::string s = error_of([&] { rv::host::load_scene(scene); });
    EXPECT_NE(s.find(scene + ": not valid JSON"), std::string::npos) << s;
}

TEST_F(FuzzFindings, DicomLengthsFitInEveryFileGdcmWritesAndNotInACorruptOne)
{
    for (bool jpeg : {false, true}) {
        rv::test::dicom_slice d;
        d.pixels.assign(12, 100);
        d.jpeg_lossless = jpeg;
        const std::string path = (m_dir / (jpeg ? "j.dcm" : "p.dcm")).string();
        rv::test::write_dicom_slice(path, d);
        const std::string file = bytes_of(path);
        std::vector<uint8_t> b(file.begin(), file.end());
        EXPECT_TRUE(rv::host::detail::dicom_lengths_fit(b)) << (jpeg ? "JPEG lossless" : "plain");
        // Cut short: the last element runs past the end.
        std::vector<uint8_t> cut(b.begin(), b.end() - 5);
        EXPECT_FALSE(rv::host::detail::dicom_lengths_fit(cut));
    }
    // Synthetic data sets (no preamble, no meta group): implicit VR little endian, and explicit
    // VR with a sequence of undefined length holding an item of undefined length.
    auto le16 = [](std::vector<uint8_t>& b, uint32_t v) {
        b.push_back(static_cast<uint8_t>(v));
        b.push_back(static_cast<uint8_t>(v >> 8));
    };
    auto le32 = [&](std::vector<uint8_t>& b, uint32_t v) {
        le16(b, v & 0xFFFF);
        le16(b, v >> 16);
    };
    std::vector<uint8_t> implicit;
    le16(implicit, 0x0008), le16(implicit, 0x0060), le32(implicit, 2);
    implicit.push_back('C'), implicit.push_back('T');
    le16(implicit, 0x0028), le16(implicit, 0x0010), le32(implicit, 2), le16(implicit, 4);
    EXPECT_TRUE(rv::host::detail::dicom_lengths_fit(implicit));
    implicit[4] = 200; // the first element's length now past the end
    EXPECT_FALSE(rv::host::detail::dicom_lengths_fit(implicit));
    auto nested = [&](uint16_t inner_length) {
        std::vector<uint8_t> b;
        le16(b, 0x0008), le16(b, 0x0060), b.push_back('C'), b.push_back('S'), le16(b, 2);
        b.push_back('C'), b.push_back('T');
        le16(b, 0x0008), le16(b, 0x1140), b.push_back('S'), b.push_back('Q'), le16(b, 0);
        le32(b, 0xFFFFFFFFu);                                   // sequence, undefined length
        le16(b, 0xFFFE), le16(b, 0xE000), le32(b, 0xFFFFFFFFu); // item, undefined length
        le16(b, 0x0008), le16(b, 0x1150), b.push_back('U'), b.push_back('I');
        le16(b, inner_length);
        for (int i = 0; i < 4; ++i) b.push_back('1');
        le16(b, 0xFFFE), le16(b, 0xE00D), le32(b, 0); // item delimiter
        le16(b, 0xFFFE), le16(b, 0xE0DD), le32(b, 0); // sequence delimiter
        return b;
    };
    EXPECT_TRUE(rv::host::detail::dicom_lengths_fit(nested(4)));
    EXPECT_FALSE(rv::host::detail::dicom_lengths_fit(nested(400))); // past everything
    EXPECT_FALSE(rv::host::detail::dicom_lengths_fit(nested(6)));   // eats the item delimiter
    // The fuzzer's file: an element of ~4 GB in a small file; GDCM would allocate it.
    const std::string oom = bytes_of(corpus("fuzz_dicom", "oom-4gib-frame"));
    EXPECT_FALSE(rv::host::detail::dicom_lengths_fit(std::vector<uint8_t>(oom.begin(), oom.end())));
    fs::create_directories(m_dir / "series");
    write("series/slice.dcm", oom);
    const std::string e =
        error_of([&] { rv::host::load_dicom_series((m_dir / "series").string()); });
    EXPECT_NE(e.find("none of its 1 files is a DICOM image"), std::string::npos) << e;
}

// GDCM 3.0.21 asserts in its reader of data sets that mix explicit and implicit VR: the process
// reading the series aborts, the program names the file and goes on, and reads a good series.
TEST_F(FuzzFindings, AFileOnWhichGdcmAbortsIsRefusedNamingItAndTheProgramGoesOn)
{
    for (const char* input : {"crash-gdcm-assert-explicit-implicit-prevalue",
                              "crash-gdcm-assert-explicit-implicit-prevalue-2"}) {
        fs::create_directories(m_dir / "series");
        write("series/slice.dcm", bytes_of(corpus("fuzz_dicom", input)));
        const std::string folder = (m_dir / "series").string();
        const std::string e = error_of([&] { rv::host::load_dicom_series(folder); });
        EXPECT_EQ(e.rfind(folder + ": reading slice.dcm made GDCM abort", 0), 0u) << input << e;
        EXPECT_NE(e.find("the file is malformed"), std::string::npos) << e;
    }
    fs::remove_all(m_dir / "series");
    fs::create_directories(m_dir / "series");
    write("series/slice.dcm", bytes_of(corpus("fuzz_dicom", "uint8.dcm")));
    const rv::host::volume v = rv::host::load_dicom_series((m_dir / "series").string());
    EXPECT_EQ(v.format, "dicom");
    EXPECT_EQ(v.voxels.size(), uint64_t{v.dims[0]} * v.dims[1] * v.dims[2]);
}

// A file whose lengths all fit as dicom_lengths_fit reads it, but which GDCM parses otherwise
// and allocates 4.2 GB for: the reading process has the memory budget's address space, the
// allocation fails there, and the file is refused.
TEST_F(FuzzFindings, AFileForWhichGdcmWouldAllocateGigabytesIsRefusedWithinTheBudget)
{
    struct budget_guard {
        budget_guard() { rv::host::set_memory_budget(uint64_t{256} << 20); }
        ~budget_guard() { rv::host::set_memory_budget(0); }
    } guard;
    fs::create_directories(m_dir / "series");
    write("series/slice.dcm", bytes_of(corpus("fuzz_dicom", "oom-element-gdcm-reads-differently")));
    const std::string folder = (m_dir / "series").string();
    const std::string e = error_of([&] { rv::host::load_dicom_series(folder); });
    // A release build's GDCM catches its own failed allocation and calls the file unreadable; a
    // sanitizer build's allocator reports it and ends the child, which the parent names.
    const std::string unreadable =
        folder + ": a folder is read as a DICOM series, and none of its 1 files is a DICOM image";
    const std::string over_budget =
        folder + ": reading slice.dcm needs more than the memory budget of " +
        rv::host::memory_size_text(uint64_t{256} << 20) + " (--max-memory)";
    EXPECT_TRUE(e.rfind(unreadable, 0) == 0 || e == over_budget) << e;
}

// A slice of 24 bits allocated a value: its values were read 32 bits at a time, and the last
// ran past GDCM's buffer (ASan: heap-buffer-overflow in value_at, in the reader's child).
TEST_F(FuzzFindings, PixelsOfAWidthTheReaderDoesNotReadAreRefusedNamingTheWidth)
{
    fs::create_directories(m_dir / "series");
    write("series/slice.dcm", bytes_of(corpus("fuzz_dicom", "crash-24-bits-allocated")));
    const std::string folder = (m_dir / "series").string();
    const std::string e = error_of([&] { rv::host::load_dicom_series(folder); });
    EXPECT_EQ(e.rfind(folder + ": slice.dcm: its pixels are 24 bits allocated each", 0), 0u) << e;
}

// A native pixel data element of 32 bytes for a 4 x 43 image of 16 bits: GDCM's raw codec
// copied 344 bytes out of it (ASan: heap-buffer-overflow in gdcm::RAWCodec::DecodeBytes, in the
// reader's child; a release build read past the element into whatever followed).
TEST_F(FuzzFindings, PixelDataShorterThanItsImageIsRefusedBeforeGdcmCopiesIt)
{
    fs::create_directories(m_dir / "series");
    write("series/slice.dcm",
          bytes_of(corpus("fuzz_dicom", "crash-pixel-data-shorter-than-image")));
    const std::string folder = (m_dir / "series").string();
    const std::string e = error_of([&] { rv::host::load_dicom_series(folder); });
    EXPECT_EQ(e, folder + ": slice.dcm: its pixel data holds 32 bytes, fewer than the 344 of its "
                          "4 x 43 image");
}

size_t open_descriptors()
{
    return static_cast<size_t>(
        std::distance(fs::directory_iterator("/proc/self/fd"), fs::directory_iterator{}));
}

// One reader process for many series (as the fuzz harness keeps one): a child that GDCM stopped
// is replaced at the next read, and nothing is left behind, neither a descriptor nor a child.
TEST_F(FuzzFindings, AReaderProcessGoesOnAfterGdcmAbortedAndLeavesNothingBehind)
{
    const size_t before = open_descriptors();
    fs::create_directories(m_dir / "bad");
    fs::create_directories(m_dir / "good");
    write("bad/slice.dcm",
          bytes_of(corpus("fuzz_dicom", "crash-gdcm-assert-explicit-implicit-prevalue")));
    write("good/slice.dcm", bytes_of(corpus("fuzz_dicom", "int16.dcm")));
    {
        rv::host::detail::dicom_reader_process reader;
        for (int round = 0; round < 2; ++round) {
            const rv::host::volume good = reader.read((m_dir / "good").string(), {});
            EXPECT_EQ(good.voxel_bytes, 2u);
            const std::string e = error_of([&] { reader.read((m_dir / "bad").string(), {}); });
            EXPECT_NE(e.find("made GDCM abort"), std::string::npos) << e;
        }
        const rv::host::volume again = reader.read((m_dir / "good").string(), {});
        EXPECT_EQ(again.voxels, rv::host::load_dicom_series((m_dir / "good").string()).voxels);
    }
    EXPECT_EQ(open_descriptors(), before);
    EXPECT_EQ(waitpid(-1, nullptr, WNOHANG), -1); // no child left, not even a zombie
    EXPECT_EQ(errno, ECHILD);
}

} // namespace

namespace {

// Only GDCM's own assertion is a refused file to the fuzz harness; any other abort of the
// reading process (a check of glibc's, an assertion of ours) is a defect it reports.
TEST(DicomChildEnd, OnlyAnAssertionInGdcmsOwnFilesIsGdcmRefusingTheFile)
{
    const std::string gdcm =
        "revolver: ./Source/DataStructureAndEncodingDefinition/gdcmExplicitImplicitDataElement."
        "txx:47: std::istream& gdcm::ExplicitImplicitDataElement::ReadPreValue(std::istream&): "
        "Assertion `0 && \"Should not happen\"' failed.\n";
    EXPECT_EQ(rv::host::detail::gdcm_assertion("warning\n" + gdcm),
              "Assertion `0 && \"Should not happen\"' failed.");
    EXPECT_EQ(rv::host::detail::gdcm_assertion(
                  "revolver: host/revolver/dicom_checks.cpp:12: f(): Assertion `x' failed.\n"),
              "");
    EXPECT_EQ(rv::host::detail::gdcm_assertion("*** buffer overflow detected ***: terminated\n"),
              "");
    EXPECT_EQ(rv::host::detail::gdcm_assertion("terminate called after throwing an instance\n"),
              "");
    EXPECT_TRUE(rv::host::detail::ran_out_of_memory(
        "==1==ERROR: AddressSanitizer: allocator is out of memory trying to allocate 0xfd100008 "
        "bytes\n"));
    EXPECT_TRUE(rv::host::detail::ran_out_of_memory(
        "==1==ERROR: AddressSanitizer: requested allocation size 0x100000000000 exceeds\n"));
    EXPECT_FALSE(rv::host::detail::ran_out_of_memory(
        "==1==ERROR: AddressSanitizer: heap-buffer-overflow on address 0x6020\n"));
}

} // namespace
