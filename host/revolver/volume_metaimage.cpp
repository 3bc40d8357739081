// SPDX-License-Identifier: MIT
// MetaImage files: "Key = Value" lines; ElementDataFile is the last, LOCAL (the data follows in
// the .mha) or a data file beside the .mhd; raw or zlib-compressed.
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "volume_file_support.h"
#include "volume_io.h"

namespace rv::host {

using detail::file_bytes_of;
using detail::gunzip;
using detail::read_all;
using detail::trim;
using detail::voxel_count;

volume load_metaimage(const std::string& path, const volume_load_options& options)
{
    const std::vector<uint8_t> file = read_all(path);
    std::map<std::string, std::string> fields;
    size_t pos = 0, data_start = 0;
    bool found_data = false;
    while (pos < file.size()) {
        size_t end = pos;
        while (end < file.size() && file[end] != '\n') ++end;
        std::string line(reinterpret_cast<const char*>(file.data()) + pos, end - pos);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        pos = end < file.size() ? end + 1 : end;
        const size_t eq = line.find('=');
        if (trim(line).empty()) continue;
        if (eq == std::string::npos)
            throw volume_error(path + ": malformed MetaImage line \"" + line + "\"");
        const std::string key = trim(line.substr(0, eq)), value = trim(line.substr(eq + 1));
        fields[key] = value;
        if (key == "ElementDataFile") {
            found_data = true;
            data_start = pos;
            break;
        }
        if (fields.size() > 200) break;
    }
    auto field = [&](const std::string& key) -> const std::string& {
        auto it = fields.find(key);
        if (it == fields.end()) throw volume_error(path + ": MetaImage header has no " + key);
        return it->second;
    };
    if (!found_data) throw volume_error(path + ": MetaImage header has no ElementDataFile");
    if (fields.count("NDims") && field("NDims") != "3") {
        throw volume_error(path + ": MetaImage NDims is " + field("NDims") +
                           ", only 3 is supported");
    }
    std::array<uint32_t, 3> dims{};
    {
        std::istringstream s(field("DimSize"));
        for (auto& d : dims) {
            long long n = 0;
            if (!(s >> n) || n <= 0 || n > 0xFFFFFFFFLL) {
                throw volume_error(path + ": MetaImage DimSize \"" + field("DimSize") +
                                   "\" is not 3 positive integers");
            }
            d = static_cast<uint32_t>(n);
        }
    }
    voxel_count(path, dims, options);
    const std::string& et = field("ElementType");
    voxel_type type = voxel_type::u16;
    bool is_wide = false; // wider than 16 bits, or signed 8: mapped onto 16 bits
    detail::wide_type wide{};
    if (et == "MET_UCHAR")
        type = voxel_type::u8;
    else if (et == "MET_SHORT")
        type = voxel_type::i16;
    else if (et == "MET_USHORT")
        type = voxel_type::u16;
    else if (et == "MET_CHAR")
        is_wide = true, wide = detail::wide_type::i8;
    else if (et == "MET_INT")
        is_wide = true, wide = detail::wide_type::i32;
    else if (et == "MET_UINT")
        is_wide = true, wide = detail::wide_type::u32;
    else if (et == "MET_FLOAT")
        is_wide = true, wide = detail::wide_type::f32;
    else if (et == "MET_DOUBLE")
        is_wide = true, wide = detail::wide_type::f64;
    else
        throw volume_error(path + ": MetaImage ElementType " + et +
                           " is not supported (MET_UCHAR, MET_SHORT, MET_USHORT; MET_CHAR, "
                           "MET_INT, MET_UINT, MET_FLOAT, MET_DOUBLE mapped onto 16 bits)");
    if (fields.count("ElementNumberOfChannels") && fields["ElementNumberOfChannels"] != "1") {
        throw volume_error(path + ": MetaImage with " + fields["ElementNumberOfChannels"] +
                           " channels is not supported");
    }
    auto is_true = [](const std::string& v) { return v == "True" || v == "true" || v == "1"; };
    bool big_endian = false;
    for (const char* k : {"BinaryDataByteOrderMSB", "ElementByteOrderMSB"}) {
        if (fields.count(k)) big_endian = is_true(fields[k]);
    }
    const bool compressed = fields.count("CompressedData") && is_true(fields["CompressedData"]);
    std::vector<uint8_t> raw;
    std::string what = path;
    const std::string& data_file = field("ElementDataFile");
    if (data_file == "LOCAL") {
        raw.assign(file.begin() + static_cast<ptrdiff_t>(data_start), file.end());
    } else {
        if (data_file == "LIST" || data_file.find('%') != std::string::npos) {
            throw volume_error(path +
                               ": MetaImage ElementDataFile lists and patterns are not supported");
        }
        std::filesystem::path p(data_file);
        if (p.is_relative()) p = std::filesystem::path(path).parent_path() / p;
        what = p.string();
        raw = read_all(what);
    }
    if (fields.count("HeaderSize")) {
        const long long skip = std::atoll(fields["HeaderSize"].c_str());
        if (skip < 0) throw volume_error(path + ": MetaImage HeaderSize -1 is not supported");
        if (static_cast<size_t>(skip) > raw.size())
            throw volume_error(what + ": HeaderSize is past the end of the data");
        raw.erase(raw.begin(), raw.begin() + skip);
    }
    const uint64_t expected = voxel_count(path, dims, options) *
                              (is_wide ? detail::wide_bytes_of(wide) : file_bytes_of(type));
    if (compressed) raw = gunzip(what, raw.data(), raw.size(), expected);
    volume v = is_wide ? detail::from_wide_bytes(what, dims, wide, big_endian, raw, options)
                       : from_file_bytes(what, dims, type, big_endian, raw, options);
    const char* spacing_key = fields.count("ElementSpacing") ? "ElementSpacing" : "ElementSize";
    if (fields.count(spacing_key)) {
        std::istringstream s(fields[spacing_key]);
        std::array<double, 3> sp{};
        if ((s >> sp[0] >> sp[1] >> sp[2]) && sp[0] > 0 && sp[1] > 0 && sp[2] > 0) v.spacing = sp;
    }
    v.format = "metaimage";
    for (const char* key : {"AnatomicalOrientation", "TransformMatrix", "Offset"}) {
        if (fields.count(key))
            v.orientation +=
                std::string(v.orientation.empty() ? "" : "; ") + key + " = " + fields[key];
    }
    return v;
}

} // namespace rv::host
