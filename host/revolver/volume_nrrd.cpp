// SPDX-License-Identifier: MIT
// NRRD files (teem's format, version 1-5): the magic line, "field: value" lines, a blank line,
// then the data (or a detached data file). Fields that change how the data must be read are
// checked; the spacing comes from "space directions" (each axis's length) or "spacings";
// descriptive ones (kinds, labels, space, origin, content) are accepted and reported. Also the
// writer `resample` uses.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "volume_file_support.h"
#include "volume_io.h"

namespace rv::host {

using detail::file_bytes_of;
using detail::gunzip;
using detail::read_all;
using detail::set_directions;
using detail::trim;
using detail::voxel_count;

namespace {

voxel_type nrrd_type(const std::string& path, const std::string& t)
{
    static const std::map<std::string, voxel_type> names = {{"uchar", voxel_type::u8},
                                                            {"unsigned char", voxel_type::u8},
                                                            {"uint8", voxel_type::u8},
                                                            {"uint8_t", voxel_type::u8},
                                                            {"ushort", voxel_type::u16},
                                                            {"unsigned short", voxel_type::u16},
                                                            {"unsigned short int", voxel_type::u16},
                                                            {"uint16", voxel_type::u16},
                                                            {"uint16_t", voxel_type::u16},
                                                            {"short", voxel_type::i16},
                                                            {"short int", voxel_type::i16},
                                                            {"signed short", voxel_type::i16},
                                                            {"signed short int", voxel_type::i16},
                                                            {"int16", voxel_type::i16},
                                                            {"int16_t", voxel_type::i16}};
    auto it = names.find(t);
    if (it == names.end()) {
        throw volume_error(path + ": NRRD type \"" + t +
                           "\" is not supported (8-bit unsigned, 16-bit signed or unsigned; "
                           "int8, 32-bit integers, float and double are mapped onto 16 bits)");
    }
    return it->second;
}

// The NRRD types wider than the machine's 16 bits (and int8), read through from_wide_bytes.
bool nrrd_wide_type(const std::string& t, detail::wide_type& out)
{
    using detail::wide_type;
    static const std::map<std::string, wide_type> names = {
        {"signed char", wide_type::i8},   {"int8", wide_type::i8},
        {"int8_t", wide_type::i8},        {"int", wide_type::i32},
        {"signed int", wide_type::i32},   {"int32", wide_type::i32},
        {"int32_t", wide_type::i32},      {"uint", wide_type::u32},
        {"unsigned int", wide_type::u32}, {"uint32", wide_type::u32},
        {"uint32_t", wide_type::u32},     {"float", wide_type::f32},
        {"double", wide_type::f64}};
    const auto it = names.find(t);
    if (it == names.end()) return false;
    out = it->second;
    return true;
}

// "space directions: (a,b,c) (d,e,f) (g,h,i)": one vector per axis, in the space's units. The
// spacing is each vector's length (NRRD gives either these or "spacings"); the directions are
// kept for info, with a note when an axis is not along the space's axes or two are not
// orthogonal (the machine renders in index space: the picture is the scan's, unrotated).
void read_space_directions(const std::string& path, const std::string& text, volume& v)
{
    const std::string what = path + ": NRRD space directions \"" + text + "\"";
    std::istringstream s(text);
    for (auto& d : v.directions) {
        char open = 0, c1 = 0, c2 = 0, close = 0;
        if (!(s >> open >> d[0] >> c1 >> d[1] >> c2 >> d[2] >> close) || open != '(' || c1 != ',' ||
            c2 != ',' || close != ')')
            throw volume_error(what + " is not three vectors (x,y,z), one per axis");
        const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (!(length > 0) || !std::isfinite(length))
            throw volume_error(what + " has an axis of length 0 or not finite");
    }
    std::string rest;
    if (s >> rest) throw volume_error(what + " has more than three vectors");
    set_directions(v, v.directions);
}

} // namespace

volume load_nrrd(const std::string& path, const volume_load_options& options)
{
    const std::vector<uint8_t> file = read_all(path);
    size_t pos = 0;
    auto next_line = [&](std::string& line) {
        if (pos >= file.size()) return false;
        size_t end = pos;
        while (end < file.size() && file[end] != '\n') ++end;
        line.assign(reinterpret_cast<const char*>(file.data()) + pos, end - pos);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        pos = end < file.size() ? end + 1 : end;
        return true;
    };
    std::string line;
    if (!next_line(line) || line.rfind("NRRD000", 0) != 0 || line.size() != 8 || line[7] < '1' ||
        line[7] > '5') {
        throw volume_error(path + ": not a NRRD file (the first line must be NRRD0001..NRRD0005)");
    }
    std::map<std::string, std::string> fields;
    bool header_done = false;
    while (next_line(line)) {
        if (line.empty()) {
            header_done = true;
            break;
        }
        if (line[0] == '#') continue;
        const size_t colon = line.find(": ");
        if (colon == std::string::npos) {
            if (line.find(":=") != std::string::npos) continue; // key/value pairs: comments here
            throw volume_error(path + ": malformed NRRD header line \"" + line + "\"");
        }
        std::string key = trim(line.substr(0, colon));
        std::transform(key.begin(), key.end(), key.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (key == "datafile") key = "data file";
        if (key == "byteskip") key = "byte skip";
        if (key == "lineskip") key = "line skip";
        fields[key] = trim(line.substr(colon + 2));
    }
    auto field = [&](const std::string& key) -> const std::string& {
        auto it = fields.find(key);
        if (it == fields.end())
            throw volume_error(path + ": NRRD header has no \"" + key + "\" field");
        return it->second;
    };
    detail::wide_type wide{};
    const bool is_wide = nrrd_wide_type(field("type"), wide);
    const voxel_type type = is_wide ? voxel_type::u16 : nrrd_type(path, field("type"));
    if (field("dimension") != "3") {
        throw volume_error(path + ": NRRD dimension is " + field("dimension") +
                           ", only 3 is supported");
    }
    std::array<uint32_t, 3> dims{};
    {
        std::istringstream s(field("sizes"));
        for (int a = 0; a < 3; ++a) {
            long long n = -1;
            if (!(s >> n) || n <= 0 || n > 0xFFFFFFFFLL) {
                throw volume_error(path + ": NRRD sizes \"" + field("sizes") +
                                   "\" are not 3 positive integers");
            }
            dims[a] = static_cast<uint32_t>(n);
        }
        std::string extra;
        if (s >> extra)
            throw volume_error(path + ": NRRD sizes \"" + field("sizes") +
                               "\" has more than 3 values");
    }
    voxel_count(path, dims, options);
    std::string encoding = field("encoding");
    if (encoding == "gz") encoding = "gzip";
    if (encoding != "raw" && encoding != "gzip") {
        throw volume_error(path + ": NRRD encoding \"" + encoding +
                           "\" is not supported (raw or gzip)");
    }
    bool big_endian = false;
    if (type != voxel_type::u8 && !(is_wide && detail::wide_bytes_of(wide) == 1)) {
        const std::string& endian = field("endian");
        if (endian != "little" && endian != "big") {
            throw volume_error(path + ": NRRD endian \"" + endian + "\" must be little or big");
        }
        big_endian = endian == "big";
    }
    if (fields.count("line skip") && fields["line skip"] != "0") {
        throw volume_error(path + ": NRRD line skip is not supported");
    }
    long long byte_skip = 0;
    if (fields.count("byte skip")) {
        try {
            byte_skip = std::stoll(fields["byte skip"]);
        } catch (const std::exception&) {
            throw volume_error(path + ": NRRD byte skip \"" + fields["byte skip"] +
                               "\" is not an integer");
        }
        if (byte_skip < 0) throw volume_error(path + ": NRRD byte skip -1 is not supported");
    }
    std::vector<uint8_t> data_file;
    const uint8_t* data = nullptr;
    size_t size = 0;
    std::string what = path;
    if (fields.count("data file")) {
        const std::string& name = fields["data file"];
        if (name == "LIST" || name.find(' ') != std::string::npos) {
            throw volume_error(path + ": NRRD data file lists and formats are not supported");
        }
        std::filesystem::path p(name);
        if (p.is_relative()) p = std::filesystem::path(path).parent_path() / p;
        what = p.string();
        data_file = read_all(what);
        data = data_file.data();
        size = data_file.size();
    } else {
        if (!header_done)
            throw volume_error(path + ": NRRD header has no end (blank line) and no data");
        data = file.data() + pos;
        size = file.size() - pos;
    }
    if (static_cast<unsigned long long>(byte_skip) > size) {
        throw volume_error(what + ": NRRD byte skip " + std::to_string(byte_skip) +
                           " is past the end of the data");
    }
    data += byte_skip;
    size -= static_cast<size_t>(byte_skip);
    const uint64_t expected = voxel_count(path, dims, options) *
                              (is_wide ? detail::wide_bytes_of(wide) : file_bytes_of(type));
    std::vector<uint8_t> bytes = encoding == "gzip" ? gunzip(what, data, size, expected)
                                                    : std::vector<uint8_t>(data, data + size);
    volume v = is_wide ? detail::from_wide_bytes(what, dims, wide, big_endian, bytes, options)
                       : from_file_bytes(what, dims, type, big_endian, bytes, options);
    v.format = "nrrd";
    for (const char* key : {"space", "space directions", "space origin"}) {
        if (fields.count(key))
            v.orientation +=
                std::string(v.orientation.empty() ? "" : "; ") + key + ": " + fields[key];
    }
    if (fields.count("space directions")) {
        read_space_directions(path, fields["space directions"], v);
    } else if (fields.count("spacings")) {
        std::istringstream s(fields["spacings"]);
        std::array<double, 3> sp{};
        if ((s >> sp[0] >> sp[1] >> sp[2]) && sp[0] > 0 && sp[1] > 0 && sp[2] > 0) v.spacing = sp;
    }
    return v;
}

void write_nrrd(const std::string& path, const volume& v, bool data_values)
{
    std::ofstream f(path, std::ios::binary);
    if (!f) throw volume_error(path + ": cannot create");
    if (data_values && (v.slope != 1.0 || v.intercept != 0.0)) {
        f << "NRRD0004\n# written by revolver\ntype: float\ndimension: 3\nsizes: " << v.dims[0]
          << ' ' << v.dims[1] << ' ' << v.dims[2] << "\nspacings: " << v.spacing[0] << ' '
          << v.spacing[1] << ' ' << v.spacing[2] << "\nencoding: raw\nendian: little\n\n";
        const size_t count = v.voxels.size() / v.voxel_bytes;
        std::vector<float> values(count);
        for (size_t i = 0; i < count; ++i)
            values[i] = static_cast<float>(data_value(v, stored_value(v, i)));
        f.write(reinterpret_cast<const char*>(values.data()),
                static_cast<std::streamsize>(values.size() * sizeof(float)));
        if (!f) throw volume_error(path + ": write failed");
        return;
    }
    const char* type = v.file_type == voxel_type::u8    ? "uchar"
                       : v.file_type == voxel_type::u16 ? "ushort"
                                                        : "short";
    f << "NRRD0004\n# written by revolver\ntype: " << type << "\ndimension: 3\nsizes: " << v.dims[0]
      << ' ' << v.dims[1] << ' ' << v.dims[2] << "\nspacings: " << v.spacing[0] << ' '
      << v.spacing[1] << ' ' << v.spacing[2] << "\nencoding: raw\nendian: little\n\n";
    if (v.file_type == voxel_type::i16) {
        // Back from the machine's offset storage to the file's signed values.
        std::vector<uint8_t> raw(v.voxels);
        for (size_t i = 1; i < raw.size(); i += 2) raw[i] ^= 0x80;
        f.write(reinterpret_cast<const char*>(raw.data()),
                static_cast<std::streamsize>(raw.size()));
    } else {
        f.write(reinterpret_cast<const char*>(v.voxels.data()),
                static_cast<std::streamsize>(v.voxels.size()));
    }
    if (!f) throw volume_error(path + ": write failed");
}

} // namespace rv::host
