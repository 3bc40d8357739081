// SPDX-License-Identifier: MIT
// A DICOM series (a folder of single-frame image files) as a volume, read with GDCM: the series
// chosen by its Series Instance UID, the slices ordered by their Image Position (Patient) along
// the normal of the Image Orientation (Patient), the slice spacing from those positions (not from
// Slice Thickness, which is the beam's width, nor from the file names), the stored values kept
// with the Rescale Slope and Intercept as the data's units (Hounsfield for CT). GDCM decodes the
// compressed transfer syntaxes it has codecs for; any other is refused by name. This is the reading
// itself; volume_dicom_child.cpp runs it in a child process (GDCM may abort on a malformed file).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>

#include <gdcmAttribute.h>
#include <gdcmImageHelper.h>
#include <gdcmImageReader.h>
#include <gdcmReader.h>
#include <gdcmTrace.h>
#include <gdcmUIDs.h>

#include "dicom_checks.h"
#include "dicom_fields.h"
#include "volume_dicom_reader.h"
#include "volume_file_support.h"

namespace rv::host {

namespace {

namespace fs = std::filesystem;
using vec3 = std::array<double, 3>;
using detail::numbers_of;
using detail::text_of;
using detail::unsigned_of;

// What the header of one file says (read up to the pixel data, not decoded).
struct slice_header {
    std::string path, name;
    std::string series, modality, description;
    uint32_t rows = 0, columns = 0, frames = 1;
    // The image pixel module (PS3.3 C.7.6.3), 0 where absent: checked before GDCM decodes the
    // pixels (GDCM asserts, and so aborts, on values no image can have: 7 samples a pixel).
    uint32_t samples = 0, bits_allocated = 0, bits_stored = 0, high_bit = 0, representation = 0;
    bool has_position = false, has_orientation = false;
    vec3 position{}, row{}, column{};
    double row_spacing = 1.0, column_spacing = 1.0; // Pixel Spacing: between rows, columns
    double between_slices = 0.0;                    // Spacing Between Slices, else Slice Thickness
    double along_normal = 0.0;                      // position . normal, for ordering
};

double dot(const vec3& a, const vec3& b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// The header of a file, or false if it is not a DICOM image of a series (another file, a
// DICOMDIR, a report).
bool read_header(const fs::path& file, slice_header& h, const detail::file_notice& reading)
{
    reading(file.filename().string());
    // Every length checked first: GDCM would allocate what a corrupt one claims. A file that
    // cannot be read (no permission, not a regular file, over 2 GiB) is not a slice, as before.
    try {
        if (!detail::dicom_lengths_fit(detail::read_all(file.string()))) return false;
    } catch (const volume_error&) {
        return false;
    }
    gdcm::Reader reader;
    reader.SetFileName(file.string().c_str());
    if (!reader.ReadUpToTag(gdcm::Tag(0x7fe0, 0x0010))) return false;
    const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
    h.path = file.string();
    h.name = file.filename().string();
    h.series = text_of(ds, 0x0020, 0x000e);
    h.rows = unsigned_of<0x0028, 0x0010>(ds);
    h.columns = unsigned_of<0x0028, 0x0011>(ds);
    if (h.series.empty() || h.rows == 0 || h.columns == 0) return false;
    h.samples = unsigned_of<0x0028, 0x0002>(ds);
    h.bits_allocated = unsigned_of<0x0028, 0x0100>(ds);
    h.bits_stored = unsigned_of<0x0028, 0x0101>(ds);
    h.high_bit = unsigned_of<0x0028, 0x0102>(ds);
    h.representation = unsigned_of<0x0028, 0x0103>(ds);
    h.modality = text_of(ds, 0x0008, 0x0060);
    h.description = text_of(ds, 0x0008, 0x103e);
    std::vector<double> n;
    if (numbers_of(text_of(ds, 0x0028, 0x0008), n) && n.size() == 1 && n[0] >= 1)
        h.frames = static_cast<uint32_t>(n[0]);
    if (numbers_of(text_of(ds, 0x0020, 0x0032), n) && n.size() == 3) {
        h.has_position = true;
        h.position = {n[0], n[1], n[2]};
    }
    if (numbers_of(text_of(ds, 0x0020, 0x0037), n) && n.size() == 6) {
        h.has_orientation = true;
        h.row = {n[0], n[1], n[2]};
        h.column = {n[3], n[4], n[5]};
    }
    if (numbers_of(text_of(ds, 0x0028, 0x0030), n) && n.size() == 2 && n[0] > 0 && n[1] > 0) {
        h.row_spacing = n[0];
        h.column_spacing = n[1];
    }
    for (uint16_t element : {uint16_t{0x0088}, uint16_t{0x0050}}) {
        if (h.between_slices > 0) break;
        if (numbers_of(text_of(ds, 0x0018, element), n) && n.size() == 1 && n[0] > 0)
            h.between_slices = n[0];
    }
    return true;
}

// "UID (CT, 120 slices, "description")" for the list of a folder's series.
std::string series_line(const std::string& uid, const std::vector<slice_header>& slices)
{
    std::string line = uid + " (";
    if (!slices.front().modality.empty()) line += slices.front().modality + ", ";
    line += std::to_string(slices.size()) + (slices.size() == 1 ? " file" : " files");
    if (!slices.front().description.empty()) line += ", \"" + slices.front().description + "\"";
    return line + ")";
}

std::vector<slice_header> choose_series(const std::string& folder,
                                        std::map<std::string, std::vector<slice_header>>& series,
                                        const std::string& wanted)
{
    auto list = [&] {
        std::string s;
        for (const auto& [uid, slices] : series) s += "\n  " + series_line(uid, slices);
        return s;
    };
    if (!wanted.empty()) {
        const auto it = series.find(wanted);
        if (it == series.end())
            throw volume_error(folder + ": no series " + wanted + " in it; it holds:" + list());
        return it->second;
    }
    if (series.size() > 1)
        throw volume_error(folder + " holds " + std::to_string(series.size()) +
                           " series; choose one by its Series Instance UID (\"series\" in the "
                           "scene's volume, --series on the command line):" +
                           list());
    return series.begin()->second;
}

// Orders the slices along their normal and returns axis 2's direction (one slice step, in mm);
// refuses what would give a wrong volume: slices of different sizes or orientations, two at one
// position, a gap (a missing slice) or uneven steps.
vec3 order_slices(const std::string& folder, std::vector<slice_header>& slices)
{
    const slice_header& first = slices.front();
    for (const slice_header& h : slices) {
        if (h.rows != first.rows || h.columns != first.columns)
            throw volume_error(folder + ": " + h.name + " is " + std::to_string(h.columns) + "x" +
                               std::to_string(h.rows) + ", " + first.name + " " +
                               std::to_string(first.columns) + "x" + std::to_string(first.rows) +
                               ": the series' slices differ in size");
        if (h.frames != 1)
            throw volume_error(folder + ": " + h.name + " holds " + std::to_string(h.frames) +
                               " frames; only series of single-frame files are read");
    }
    const vec3 normal = {first.row[1] * first.column[2] - first.row[2] * first.column[1],
                         first.row[2] * first.column[0] - first.row[0] * first.column[2],
                         first.row[0] * first.column[1] - first.row[1] * first.column[0]};
    if (slices.size() == 1) {
        const double step = first.between_slices > 0 ? first.between_slices : 1.0;
        return first.has_orientation ? vec3{normal[0] * step, normal[1] * step, normal[2] * step}
                                     : vec3{0, 0, step};
    }
    for (const slice_header& h : slices) {
        if (!h.has_position || !h.has_orientation)
            throw volume_error(folder + ": " + h.name +
                               " has no Image Position or Orientation (Patient): the slices "
                               "cannot be ordered");
        for (int i = 0; i < 3; ++i) {
            if (std::fabs(h.row[i] - first.row[i]) > 1e-4 ||
                std::fabs(h.column[i] - first.column[i]) > 1e-4)
                throw volume_error(folder + ": " + h.name + " and " + first.name +
                                   " differ in Image Orientation (Patient): not one stack");
        }
    }
    for (slice_header& h : slices) h.along_normal = dot(h.position, normal);
    std::stable_sort(slices.begin(), slices.end(),
                     [](const slice_header& a, const slice_header& b) {
                         return a.along_normal < b.along_normal;
                     });
    auto at = [](const slice_header& h) {
        return h.name + " (" + std::to_string(h.along_normal) + " mm)";
    };
    double smallest = INFINITY;
    for (size_t k = 0; k + 1 < slices.size(); ++k) {
        const slice_header &a = slices[k], &b = slices[k + 1];
        const double gap = b.along_normal - a.along_normal;
        if (gap < 1e-3)
            throw volume_error(folder + ": " + at(a) + " and " + at(b) +
                               " are at the same position: two acquisitions in one series?");
        smallest = std::min(smallest, gap);
    }
    // DS values carry a few decimals: steps within 1 % (and 1 um) of the smallest are one step.
    const double tolerance = std::max(0.01 * smallest, 1e-3);
    for (size_t k = 0; k + 1 < slices.size(); ++k) {
        const slice_header &a = slices[k], &b = slices[k + 1];
        const double gap = b.along_normal - a.along_normal;
        if (gap - smallest > tolerance)
            throw volume_error(folder + ": the slices are not evenly spaced: " +
                               std::to_string(gap) + " mm between " + at(a) + " and " + at(b) +
                               ", the smallest step is " + std::to_string(smallest) + " mm" +
                               (gap > 1.5 * smallest ? " (a missing slice?)" : ""));
    }
    const vec3& p0 = slices.front().position;
    const vec3& p1 = slices.back().position;
    const double n = static_cast<double>(slices.size() - 1);
    return {(p1[0] - p0[0]) / n, (p1[1] - p0[1]) / n, (p1[2] - p0[2]) / n};
}

// One slice's values as numbers and its rescale; refuses colour and what GDCM cannot decode.
struct slice_pixels {
    std::vector<uint8_t> bytes; // as GDCM gives them: little-endian, bits_allocated per value
    gdcm::PixelFormat format;
    double slope = 1.0, intercept = 0.0;
};

// The bytes of one value as value_at reads it, or 0 for a width it does not read: GDCM's buffer
// holds bits_allocated of them per value, so the two must agree (a 24-bit value read as 32 bits
// ran past the buffer).
unsigned value_bytes(const gdcm::PixelFormat& format)
{
    unsigned bytes = 0;
    switch (format.GetScalarType()) {
    case gdcm::PixelFormat::FLOAT32: bytes = 4; break;
    case gdcm::PixelFormat::FLOAT64: bytes = 8; break;
    default: {
        const unsigned bits = format.GetBitsAllocated();
        bytes = bits == 8 || bits == 16 || bits == 32 ? bits / 8 : 0;
    }
    }
    return bytes * 8 == format.GetBitsAllocated() ? bytes : 0;
}

slice_pixels read_pixels(const std::string& folder, const slice_header& h,
                         const detail::file_notice& reading)
{
    if (h.samples > 1)
        throw volume_error(folder + ": " + h.name + " has " + std::to_string(h.samples) +
                           " samples per pixel (colour); a volume is one value per voxel");
    const std::string problem =
        detail::pixel_module_problem(h.bits_allocated, h.bits_stored, h.high_bit, h.representation);
    if (!problem.empty()) throw volume_error(folder + ": " + h.name + ": " + problem);
    reading(h.name);
    gdcm::ImageReader reader;
    reader.SetFileName(h.path.c_str());
    if (!reader.Read()) throw volume_error(folder + ": " + h.name + ": GDCM cannot read its image");
    const gdcm::Image& image = reader.GetImage();
    const gdcm::TransferSyntax& ts = image.GetTransferSyntax();
    slice_pixels out;
    out.format = image.GetPixelFormat();
    if (out.format.GetSamplesPerPixel() != 1)
        throw volume_error(folder + ": " + h.name + " has " +
                           std::to_string(out.format.GetSamplesPerPixel()) +
                           " samples per pixel (colour); a volume is one value per voxel");
    const unsigned bytes = value_bytes(out.format);
    if (bytes == 0)
        throw volume_error(folder + ": " + h.name + ": its pixels are " +
                           std::to_string(out.format.GetBitsAllocated()) + " bits allocated each" +
                           (out.format.GetScalarType() == gdcm::PixelFormat::FLOAT32 ||
                                    out.format.GetScalarType() == gdcm::PixelFormat::FLOAT64
                                ? std::string(" of floating point")
                                : std::string()) +
                           "; a slice is read with 8, 16 or 32 bits a value (or 32- or 64-bit "
                           "floats)");
    const unsigned long length = image.GetBufferLength();
    const uint64_t expected = static_cast<uint64_t>(h.rows) * h.columns * bytes;
    // GDCM's raw codec copies the image's size out of a native pixel data element however
    // short it is (a read past its end): the element must hold the whole image. (Encapsulated
    // pixel data, in fragments, is its codecs' to check.)
    if (const gdcm::ByteValue* raw = image.GetDataElement().GetByteValue();
        raw != nullptr && raw->GetLength() < expected)
        throw volume_error(folder + ": " + h.name + ": its pixel data holds " +
                           std::to_string(raw->GetLength()) + " bytes, fewer than the " +
                           std::to_string(expected) + " of its " + std::to_string(h.rows) + " x " +
                           std::to_string(h.columns) + " image");
    out.bytes.resize(length);
    if (length != expected || !image.GetBuffer(reinterpret_cast<char*>(out.bytes.data()))) {
        const std::string uid = ts.GetString() != nullptr ? ts.GetString() : "?";
        gdcm::UIDs named;
        const bool known = named.SetFromUID(uid.c_str()) && named.GetName() != nullptr;
        throw volume_error(folder + ": " + h.name + ": its pixel data, in transfer syntax " +
                           (known ? std::string(named.GetName()) + " (" + uid + ")" : uid) +
                           ", could not be decoded");
    }
    out.slope = image.GetSlope();
    out.intercept = image.GetIntercept();
    return out;
}

double value_at(const slice_pixels& p, size_t i)
{
    const uint8_t* b = p.bytes.data();
    switch (p.format.GetScalarType()) {
    case gdcm::PixelFormat::FLOAT32: {
        float f;
        std::memcpy(&f, b + 4 * i, 4);
        return f;
    }
    case gdcm::PixelFormat::FLOAT64: {
        double d;
        std::memcpy(&d, b + 8 * i, 8);
        return d;
    }
    default: break;
    }
    const bool is_signed = p.format.GetPixelRepresentation() == 1;
    switch (p.format.GetBitsAllocated()) {
    case 8: return is_signed ? static_cast<int8_t>(b[i]) : b[i];
    case 16: {
        uint16_t u;
        std::memcpy(&u, b + 2 * i, 2);
        return is_signed ? static_cast<int16_t>(u) : u;
    }
    default: {
        uint32_t u;
        std::memcpy(&u, b + 4 * i, 4);
        return is_signed ? static_cast<int32_t>(u) : u;
    }
    }
}

} // namespace

volume detail::read_dicom_series_here(const std::string& folder, const volume_load_options& options,
                                      const file_notice& reading)
{
    gdcm::Trace::WarningOff(); // GDCM's own chatter: the errors below name what went wrong
    gdcm::Trace::ErrorOff();
    gdcm::Trace::DebugOff();
    // GDCM's ImageHelper may leave Rescale Slope/Intercept out for some SOP classes unless
    // forced: the data's units are the rescaled values whatever the modality.
    gdcm::ImageHelper::SetForceRescaleInterceptSlope(true);
    std::vector<fs::path> files;
    try {
        std::error_code ec;
        for (const fs::directory_entry& e : fs::directory_iterator(folder, ec)) {
            std::error_code kind; // a dangling link is not a file, and not an error
            if (e.is_regular_file(kind)) files.push_back(e.path());
        }
        if (ec) throw volume_error(folder + ": cannot list the folder (" + ec.message() + ")");
    } catch (const fs::filesystem_error& e) {
        throw volume_error(folder + ": cannot list the folder (" + e.code().message() + ")");
    }
    std::sort(files.begin(), files.end()); // the same order on every file system
    std::map<std::string, std::vector<slice_header>> series;
    for (const fs::path& f : files) {
        slice_header h;
        if (read_header(f, h, reading)) series[h.series].push_back(h);
    }
    if (series.empty())
        throw volume_error(folder + ": a folder is read as a DICOM series, and none of its " +
                           std::to_string(files.size()) +
                           " files is a DICOM image (sub-folders are not searched)");
    std::vector<slice_header> slices = choose_series(folder, series, options.series);
    const slice_header& first = slices.front();
    const std::array<uint32_t, 3> dims = {
        first.columns, first.rows,
        static_cast<uint32_t>(std::min<size_t>(slices.size(), UINT32_MAX))};
    const uint64_t count = detail::voxel_count(folder, dims, options); // before any allocation
    // The loader holds the slices, their joined bytes and the machine's copy (or 10 bytes a voxel
    // for values): a bound on the whole, not only on each side.
    constexpr uint64_t k_max_voxels = uint64_t{1} << 30;
    if (count > k_max_voxels)
        throw volume_error(folder + ": " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) +
                           "x" + std::to_string(dims[2]) +
                           " is more than the 2^30 voxels read at once");
    const vec3 slice_step = order_slices(folder, slices);

    const size_t per_slice = static_cast<size_t>(dims[0]) * dims[1];
    std::vector<slice_pixels> pixels;
    pixels.reserve(slices.size());
    bool one_rescale = true, machine_type = true;
    for (const slice_header& h : slices) {
        pixels.push_back(read_pixels(folder, h, reading));
        const slice_pixels& p = pixels.back();
        one_rescale = one_rescale && p.slope == pixels.front().slope &&
                      p.intercept == pixels.front().intercept;
        const auto st = p.format.GetScalarType();
        machine_type =
            machine_type && st != gdcm::PixelFormat::FLOAT32 && st != gdcm::PixelFormat::FLOAT64 &&
            (p.format.GetBitsAllocated() == 16 ||
             (p.format.GetBitsAllocated() == 8 && p.format.GetPixelRepresentation() == 0));
    }
    volume v;
    if (one_rescale && machine_type) {
        // 8 or 16 bits as they are, the rescale as the data's units: the machine's own voxels.
        const slice_pixels& p0 = pixels.front();
        const bool wide = p0.format.GetBitsAllocated() == 16;
        const bool is_signed = p0.format.GetPixelRepresentation() == 1;
        std::vector<uint8_t> bytes(count * (wide ? 2 : 1));
        std::vector<double> mixed;
        for (size_t k = 0; k < pixels.size(); ++k) {
            if (pixels[k].format.GetPixelRepresentation() != p0.format.GetPixelRepresentation() ||
                pixels[k].format.GetBitsAllocated() != p0.format.GetBitsAllocated())
                throw volume_error(folder + ": " + slices[k].name + " and " + first.name +
                                   " differ in their pixel type");
            std::memcpy(bytes.data() + k * pixels[k].bytes.size(), pixels[k].bytes.data(),
                        pixels[k].bytes.size());
        }
        pixels.clear();
        v = from_file_bytes(folder, dims,
                            wide ? (is_signed ? voxel_type::i16 : voxel_type::u16) : voxel_type::u8,
                            false, bytes, options);
        v.slope = p0.slope;
        v.intercept = p0.intercept;
    } else {
        // Floats, 32 bits, signed bytes or a rescale per slice: the data values, onto 16 bits.
        std::vector<double> x(count);
        for (size_t k = 0; k < pixels.size(); ++k) {
            for (size_t i = 0; i < per_slice; ++i) {
                x[k * per_slice + i] =
                    pixels[k].slope * value_at(pixels[k], i) + pixels[k].intercept;
                if (!std::isfinite(x[k * per_slice + i]))
                    throw volume_error(folder + ": " + slices[k].name + ": pixel " +
                                       std::to_string(i) + " is not a finite number");
            }
            pixels[k].bytes = {};
        }
        v = detail::from_values(folder, dims, x,
                                one_rescale ? "DICOM values" : "DICOM values rescaled per slice");
    }
    v.format = "dicom";
    v.series = first.series;
    v.orientation = "LPS (DICOM patient coordinates)";
    const vec3 r = first.has_orientation ? first.row : vec3{1, 0, 0};
    const vec3 c = first.has_orientation ? first.column : vec3{0, 1, 0};
    // Pixel Spacing is (between rows, between columns): x steps along a row by the latter.
    detail::set_directions(
        v, {vec3{r[0] * first.column_spacing, r[1] * first.column_spacing,
                 r[2] * first.column_spacing},
            vec3{c[0] * first.row_spacing, c[1] * first.row_spacing, c[2] * first.row_spacing},
            slice_step});
    return v;
}

} // namespace rv::host
