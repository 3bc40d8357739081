// SPDX-License-Identifier: MIT
#include "volume_io.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <zlib.h>

namespace rv::host {

voxel_type parse_voxel_type(const std::string& name)
{
    if (name == "uint8") return voxel_type::u8;
    if (name == "uint16") return voxel_type::u16;
    if (name == "int16") return voxel_type::i16;
    throw volume_error("unknown voxel type \"" + name + "\" (uint8, uint16 or int16)");
}

const char* voxel_type_name(voxel_type t)
{
    switch (t) {
    case voxel_type::u8: return "uint8";
    case voxel_type::u16: return "uint16";
    case voxel_type::i16: return "int16";
    }
    return "?";
}

static unsigned file_bytes_of(voxel_type t) { return t == voxel_type::u8 ? 1u : 2u; }

static std::vector<uint8_t> read_all(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw volume_error(path + ": cannot open (" + std::strerror(errno) + ")");
    std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw volume_error(path + ": read error");
    return bytes;
}

// The largest side the loaders accept: the node count, unless a resample_scope raises it.
static thread_local uint32_t g_max_side = k_max_side;

resample_scope::resample_scope(uint32_t max_side) : m_previous(g_max_side) { g_max_side = max_side; }
resample_scope::~resample_scope() { g_max_side = m_previous; }

static uint64_t voxel_count(const std::string& what, const std::array<uint32_t, 3>& dims)
{
    for (int a = 0; a < 3; ++a) {
        if (dims[a] == 0 || dims[a] > g_max_side) {
            std::string why = what + ": size " + std::to_string(dims[a]) + " along " + "xyz"[a] +
                              " is outside 1.." + std::to_string(g_max_side);
            if (g_max_side == k_max_side) {
                why += " (the machine has " + std::to_string(k_max_side) +
                       " nodes; halve the volume with `revolver resample " + what + " -o OUT.nrrd`)";
            }
            throw volume_error(why);
        }
    }
    return static_cast<uint64_t>(dims[0]) * dims[1] * dims[2];
}

volume from_file_bytes(const std::string& what, std::array<uint32_t, 3> dims, voxel_type type,
                       bool big_endian, const std::vector<uint8_t>& bytes)
{
    const uint64_t count = voxel_count(what, dims);
    const uint64_t expected = count * file_bytes_of(type);
    if (bytes.size() < expected) {
        throw volume_error(what + ": truncated: " + std::to_string(bytes.size()) +
                           " bytes of voxel data, " + std::to_string(dims[0]) + "x" +
                           std::to_string(dims[1]) + "x" + std::to_string(dims[2]) + " " +
                           voxel_type_name(type) + " needs " + std::to_string(expected));
    }
    if (bytes.size() > expected) {
        throw volume_error(what + ": " + std::to_string(bytes.size()) + " bytes of voxel data, " +
                           std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
                           std::to_string(dims[2]) + " " + voxel_type_name(type) + " is " +
                           std::to_string(expected) + ": the size does not match");
    }
    volume v;
    v.dims = dims;
    v.file_type = type;
    v.voxel_bytes = file_bytes_of(type);
    v.voxels.resize(expected);
    if (type == voxel_type::u8) {
        std::copy(bytes.begin(), bytes.end(), v.voxels.begin());
        return v;
    }
    v.value_offset = type == voxel_type::i16 ? 32768 : 0;
    for (uint64_t i = 0; i < count; ++i) {
        const uint8_t b0 = bytes[2 * i], b1 = bytes[2 * i + 1];
        uint16_t word = big_endian ? static_cast<uint16_t>((b0 << 8) | b1)
                                   : static_cast<uint16_t>((b1 << 8) | b0);
        if (type == voxel_type::i16) word = static_cast<uint16_t>(word ^ 0x8000u); // +32768
        v.voxels[2 * i] = static_cast<uint8_t>(word);
        v.voxels[2 * i + 1] = static_cast<uint8_t>(word >> 8);
    }
    return v;
}

volume load_raw(const std::string& path, std::array<uint32_t, 3> dims, voxel_type type)
{
    voxel_count(path, dims); // reject bad dims before reading anything
    volume v = from_file_bytes(path, dims, type, false, read_all(path));
    v.format = "raw";
    return v;
}


// ---------------------------------------------------------------------------------------------
// NRRD (teem's format, version 1-5): the magic line, "field: value" lines, a blank line, then the
// data (or a detached data file). Fields that change how the data must be read are checked;
// descriptive ones (kinds, labels, space, origin, content) are accepted and not needed here.
// ---------------------------------------------------------------------------------------------
static std::string trim(const std::string& s)
{
    size_t a = 0, b = s.size();
    while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
    while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
    return s.substr(a, b - a);
}

static voxel_type nrrd_type(const std::string& path, const std::string& t)
{
    static const std::map<std::string, voxel_type> names = {
        {"uchar", voxel_type::u8},          {"unsigned char", voxel_type::u8},
        {"uint8", voxel_type::u8},          {"uint8_t", voxel_type::u8},
        {"ushort", voxel_type::u16},        {"unsigned short", voxel_type::u16},
        {"unsigned short int", voxel_type::u16}, {"uint16", voxel_type::u16},
        {"uint16_t", voxel_type::u16},      {"short", voxel_type::i16},
        {"short int", voxel_type::i16},     {"signed short", voxel_type::i16},
        {"signed short int", voxel_type::i16}, {"int16", voxel_type::i16},
        {"int16_t", voxel_type::i16}};
    auto it = names.find(t);
    if (it == names.end()) {
        throw volume_error(path + ": NRRD type \"" + t +
                           "\" is not supported (8-bit unsigned, 16-bit signed or unsigned)");
    }
    return it->second;
}

static std::vector<uint8_t> gunzip(const std::string& path, const uint8_t* data, size_t size,
                                   uint64_t expected)
{
    std::vector<uint8_t> out(static_cast<size_t>(expected) + 1); // one more: detects excess
    z_stream z{};
    if (inflateInit2(&z, 15 + 32) != Z_OK) throw volume_error(path + ": zlib init failed");
    z.next_in = const_cast<Bytef*>(data);
    z.avail_in = static_cast<uInt>(size);
    z.next_out = out.data();
    z.avail_out = static_cast<uInt>(out.size());
    int rc = Z_OK;
    while (rc == Z_OK && z.avail_out > 0) rc = inflate(&z, Z_NO_FLUSH);
    const size_t produced = out.size() - z.avail_out;
    const std::string message = z.msg ? z.msg : "zlib error";
    const bool input_used_up = z.avail_in == 0;
    inflateEnd(&z);
    if (rc != Z_STREAM_END && rc != Z_OK && !(rc == Z_BUF_ERROR && input_used_up)) {
        throw volume_error(path + ": gzip data is corrupt (" + message + ")");
    }
    if (rc != Z_STREAM_END && produced <= expected) {
        throw volume_error(path + ": gzip data is truncated: " + std::to_string(produced) +
                           " bytes decompressed, the header needs " + std::to_string(expected));
    }
    out.resize(produced);
    return out;
}

volume load_nrrd(const std::string& path)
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
    if (!next_line(line) || line.rfind("NRRD000", 0) != 0 || line.size() != 8 ||
        line[7] < '1' || line[7] > '5') {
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
        if (it == fields.end()) throw volume_error(path + ": NRRD header has no \"" + key + "\" field");
        return it->second;
    };
    const voxel_type type = nrrd_type(path, field("type"));
    if (field("dimension") != "3") {
        throw volume_error(path + ": NRRD dimension is " + field("dimension") + ", only 3 is supported");
    }
    std::array<uint32_t, 3> dims{};
    {
        std::istringstream s(field("sizes"));
        for (int a = 0; a < 3; ++a) {
            long long n = -1;
            if (!(s >> n) || n <= 0 || n > 0xFFFFFFFFLL) {
                throw volume_error(path + ": NRRD sizes \"" + field("sizes") + "\" are not 3 positive integers");
            }
            dims[a] = static_cast<uint32_t>(n);
        }
        std::string extra;
        if (s >> extra) throw volume_error(path + ": NRRD sizes \"" + field("sizes") + "\" has more than 3 values");
    }
    voxel_count(path, dims);
    std::string encoding = field("encoding");
    if (encoding == "gz") encoding = "gzip";
    if (encoding != "raw" && encoding != "gzip") {
        throw volume_error(path + ": NRRD encoding \"" + encoding + "\" is not supported (raw or gzip)");
    }
    bool big_endian = false;
    if (type != voxel_type::u8) {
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
            throw volume_error(path + ": NRRD byte skip \"" + fields["byte skip"] + "\" is not an integer");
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
        if (!header_done) throw volume_error(path + ": NRRD header has no end (blank line) and no data");
        data = file.data() + pos;
        size = file.size() - pos;
    }
    if (static_cast<unsigned long long>(byte_skip) > size) {
        throw volume_error(what + ": NRRD byte skip " + std::to_string(byte_skip) + " is past the end of the data");
    }
    data += byte_skip;
    size -= static_cast<size_t>(byte_skip);
    const uint64_t expected = voxel_count(path, dims) * file_bytes_of(type);
    std::vector<uint8_t> bytes = encoding == "gzip" ? gunzip(what, data, size, expected)
                                                    : std::vector<uint8_t>(data, data + size);
    volume v = from_file_bytes(what, dims, type, big_endian, bytes);
    v.format = "nrrd";
    for (const char* key : {"space", "space directions", "space origin"}) {
        if (fields.count(key)) v.orientation += std::string(v.orientation.empty() ? "" : "; ") + key + ": " + fields[key];
    }
    if (fields.count("spacings")) {
        std::istringstream s(fields["spacings"]);
        std::array<double, 3> sp{};
        if ((s >> sp[0] >> sp[1] >> sp[2]) && sp[0] > 0 && sp[1] > 0 && sp[2] > 0) v.spacing = sp;
    }
    return v;
}

// The whole file, gunzipped if it is gzip (zlib's gzread reads plain files as they are).
static std::vector<uint8_t> read_maybe_gzip(const std::string& path)
{
    gzFile f = gzopen(path.c_str(), "rb");
    if (f == nullptr) throw volume_error(path + ": cannot open (" + std::strerror(errno) + ")");
    std::vector<uint8_t> out;
    uint8_t buf[1 << 16];
    int n = 0;
    while ((n = gzread(f, buf, sizeof buf)) > 0) {
        out.insert(out.end(), buf, buf + n);
        if (out.size() > (1ull << 31)) {
            gzclose(f);
            throw volume_error(path + ": larger than 2 GiB");
        }
    }
    int err = 0;
    const char* msg = gzerror(f, &err);
    const std::string message = msg ? msg : "";
    gzclose(f);
    if (n < 0 || (err != Z_OK && err != Z_STREAM_END)) {
        throw volume_error(path + ": gzip data is corrupt or truncated (" + message + ")");
    }
    return out;
}

static bool ends_with(const std::string& s, const std::string& suffix)
{
    if (s.size() < suffix.size()) return false;
    return std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(), [](char a, char b) {
        return std::tolower(static_cast<unsigned char>(a)) == b;
    });
}

// ---------------------------------------------------------------------------------------------
// NIfTI-1: a 348-byte header (sizeof_hdr = 348 says the byte order), then the data at
// vox_offset (single file, magic "n+1") or in the .img beside a .hdr (magic "ni1").
// ---------------------------------------------------------------------------------------------
volume load_nifti(const std::string& path)
{
    const std::vector<uint8_t> file = read_maybe_gzip(path);
    if (file.size() < 348) {
        throw volume_error(path + ": not a NIfTI-1 file (" + std::to_string(file.size()) +
                           " bytes, the header alone is 348)");
    }
    auto u32 = [&](size_t o, bool swap) {
        uint32_t v = file[o] | (file[o + 1] << 8) | (file[o + 2] << 16) | (static_cast<uint32_t>(file[o + 3]) << 24);
        return swap ? __builtin_bswap32(v) : v;
    };
    bool swap = false;
    if (u32(0, false) != 348) {
        if (u32(0, true) != 348) throw volume_error(path + ": not a NIfTI-1 file (sizeof_hdr is not 348)");
        swap = true;
    }
    auto i16 = [&](size_t o) {
        uint16_t v = static_cast<uint16_t>(file[o] | (file[o + 1] << 8));
        if (swap) v = static_cast<uint16_t>((v >> 8) | (v << 8));
        return static_cast<int16_t>(v);
    };
    auto f32 = [&](size_t o) {
        const uint32_t bits = u32(o, swap);
        float f;
        std::memcpy(&f, &bits, sizeof f);
        return f;
    };
    const std::string magic(reinterpret_cast<const char*>(file.data()) + 344, 3);
    if (magic != "n+1" && magic != "ni1") {
        throw volume_error(path + ": NIfTI magic is not n+1 or ni1 (NIfTI-2 and Analyze are not supported)");
    }
    const int ndim = i16(40);
    if (ndim < 3 || ndim > 7) throw volume_error(path + ": NIfTI dim[0] is " + std::to_string(ndim) + ", need 3");
    for (int d = 4; d <= ndim; ++d) {
        if (i16(40 + 2 * d) > 1) {
            throw volume_error(path + ": NIfTI dim[" + std::to_string(d) + "] is " +
                               std::to_string(i16(40 + 2 * d)) + ": only one 3D volume is supported");
        }
    }
    std::array<uint32_t, 3> dims{};
    for (int a = 0; a < 3; ++a) {
        const int n = i16(42 + 2 * a);
        if (n <= 0) throw volume_error(path + ": NIfTI dim[" + std::to_string(a + 1) + "] is " + std::to_string(n));
        dims[a] = static_cast<uint32_t>(n);
    }
    const int datatype = i16(70);
    voxel_type type = voxel_type::u16;
    // Types wider than the machine's 16 bits (or signed 8-bit) are read as numbers and mapped
    // linearly from their range onto 16 bits; the scaling keeps the data's own units.
    unsigned wide_bytes = 0;
    const char* wide_name = nullptr;
    switch (datatype) {
    case 2: type = voxel_type::u8; break;
    case 4: type = voxel_type::i16; break;
    case 512: type = voxel_type::u16; break;
    case 256: wide_bytes = 1; wide_name = "int8"; break;
    case 8: wide_bytes = 4; wide_name = "int32"; break;
    case 768: wide_bytes = 4; wide_name = "uint32"; break;
    case 16: wide_bytes = 4; wide_name = "float32"; break;
    case 64: wide_bytes = 8; wide_name = "float64"; break;
    default:
        throw volume_error(path + ": NIfTI datatype " + std::to_string(datatype) +
                           " is not supported (2 uint8, 4 int16, 8 int32, 16 float32, 64 float64, "
                           "256 int8, 512 uint16, 768 uint32)");
    }
    voxel_count(path, dims);
    std::vector<uint8_t> data;
    std::string what = path;
    if (magic == "n+1") {
        const float vox_offset = f32(108);
        if (!(vox_offset >= 348.0f) || vox_offset > static_cast<float>(file.size())) {
            throw volume_error(path + ": NIfTI vox_offset " + std::to_string(vox_offset) + " is outside the file");
        }
        data.assign(file.begin() + static_cast<ptrdiff_t>(vox_offset), file.end());
        // A single file may carry padding or extensions after the voxels: take what is needed.
        const uint64_t need = voxel_count(path, dims) * (wide_bytes ? wide_bytes : file_bytes_of(type));
        if (data.size() > need) data.resize(need);
    } else {
        std::string img = path;
        const size_t dot = img.rfind(".hdr");
        if (dot == std::string::npos) throw volume_error(path + ": a ni1 header must be a .hdr with its .img");
        img.replace(dot, 4, ".img");
        what = img;
        data = read_maybe_gzip(img);
    }
    volume v;
    if (wide_bytes == 0) {
        v = from_file_bytes(what, dims, type, swap, data);
    } else {
        const uint64_t count = voxel_count(path, dims);
        if (data.size() < count * wide_bytes) {
            throw volume_error(what + ": truncated: " + std::to_string(data.size()) + " bytes of voxel data, " +
                               wide_name + " " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) +
                               "x" + std::to_string(dims[2]) + " needs " + std::to_string(count * wide_bytes));
        }
        std::vector<double> x(count);
        for (uint64_t i = 0; i < count; ++i) {
            uint8_t b[8];
            std::memcpy(b, data.data() + i * wide_bytes, wide_bytes);
            if (swap) std::reverse(b, b + wide_bytes);
            switch (datatype) {
            case 256: x[i] = static_cast<int8_t>(b[0]); break;
            case 8: { int32_t t; std::memcpy(&t, b, 4); x[i] = t; break; }
            case 768: { uint32_t t; std::memcpy(&t, b, 4); x[i] = t; break; }
            case 16: { float t; std::memcpy(&t, b, 4); x[i] = t; break; }
            default: { double t; std::memcpy(&t, b, 8); x[i] = t; break; }
            }
            if (!std::isfinite(x[i])) {
                throw volume_error(what + ": voxel " + std::to_string(i) + " is not a finite number");
            }
        }
        const double lo = *std::min_element(x.begin(), x.end()), hi = *std::max_element(x.begin(), x.end());
        const double step = hi > lo ? (hi - lo) / 65535.0 : 1.0;
        v.dims = dims;
        v.file_type = voxel_type::u16;
        v.voxel_bytes = 2;
        v.voxels.resize(2 * count);
        for (uint64_t i = 0; i < count; ++i) {
            const auto q = static_cast<uint16_t>(std::lround((x[i] - lo) / step));
            v.voxels[2 * i] = static_cast<uint8_t>(q);
            v.voxels[2 * i + 1] = static_cast<uint8_t>(q >> 8);
        }
        v.slope = step;
        v.intercept = lo;
        v.stored_from = wide_name;
    }
    for (int a = 0; a < 3; ++a) {
        const float p = std::fabs(f32(80 + 4 * a));
        if (std::isfinite(p) && p > 0) v.spacing[a] = p;
    }
    const float slope = f32(112), inter = f32(116);
    if (std::isfinite(slope) && slope != 0.0f) {
        // physical = scl_slope x + scl_inter, on top of any range mapping of x.
        v.intercept = slope * v.intercept + (std::isfinite(inter) ? inter : 0.0);
        v.slope = slope * v.slope;
    }
    v.format = "nifti";
    v.orientation = "qform_code " + std::to_string(i16(252)) + ", sform_code " + std::to_string(i16(254));
    return v;
}

// ---------------------------------------------------------------------------------------------
// MetaImage: "Key = Value" lines; ElementDataFile is the last, LOCAL (the data follows) or a file.
// ---------------------------------------------------------------------------------------------
volume load_metaimage(const std::string& path)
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
        if (eq == std::string::npos) throw volume_error(path + ": malformed MetaImage line \"" + line + "\"");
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
        throw volume_error(path + ": MetaImage NDims is " + field("NDims") + ", only 3 is supported");
    }
    std::array<uint32_t, 3> dims{};
    {
        std::istringstream s(field("DimSize"));
        for (auto& d : dims) {
            long long n = 0;
            if (!(s >> n) || n <= 0 || n > 0xFFFFFFFFLL) {
                throw volume_error(path + ": MetaImage DimSize \"" + field("DimSize") + "\" is not 3 positive integers");
            }
            d = static_cast<uint32_t>(n);
        }
    }
    voxel_count(path, dims);
    const std::string& et = field("ElementType");
    voxel_type type;
    if (et == "MET_UCHAR") type = voxel_type::u8;
    else if (et == "MET_SHORT") type = voxel_type::i16;
    else if (et == "MET_USHORT") type = voxel_type::u16;
    else throw volume_error(path + ": MetaImage ElementType " + et + " is not supported (MET_UCHAR, MET_SHORT, MET_USHORT)");
    if (fields.count("ElementNumberOfChannels") && fields["ElementNumberOfChannels"] != "1") {
        throw volume_error(path + ": MetaImage with " + fields["ElementNumberOfChannels"] + " channels is not supported");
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
            throw volume_error(path + ": MetaImage ElementDataFile lists and patterns are not supported");
        }
        std::filesystem::path p(data_file);
        if (p.is_relative()) p = std::filesystem::path(path).parent_path() / p;
        what = p.string();
        raw = read_all(what);
    }
    if (fields.count("HeaderSize")) {
        const long long skip = std::atoll(fields["HeaderSize"].c_str());
        if (skip < 0) throw volume_error(path + ": MetaImage HeaderSize -1 is not supported");
        if (static_cast<size_t>(skip) > raw.size()) throw volume_error(what + ": HeaderSize is past the end of the data");
        raw.erase(raw.begin(), raw.begin() + skip);
    }
    const uint64_t expected = voxel_count(path, dims) * file_bytes_of(type);
    if (compressed) raw = gunzip(what, raw.data(), raw.size(), expected);
    volume v = from_file_bytes(what, dims, type, big_endian, raw);
    const char* spacing_key = fields.count("ElementSpacing") ? "ElementSpacing" : "ElementSize";
    if (fields.count(spacing_key)) {
        std::istringstream s(fields[spacing_key]);
        std::array<double, 3> sp{};
        if ((s >> sp[0] >> sp[1] >> sp[2]) && sp[0] > 0 && sp[1] > 0 && sp[2] > 0) v.spacing = sp;
    }
    v.format = "metaimage";
    for (const char* key : {"AnatomicalOrientation", "TransformMatrix", "Offset"}) {
        if (fields.count(key)) v.orientation += std::string(v.orientation.empty() ? "" : "; ") + key + " = " + fields[key];
    }
    return v;
}

volume load_volume_file(const std::string& path)
{
    if (ends_with(path, ".nrrd") || ends_with(path, ".nhdr")) return load_nrrd(path);
    if (ends_with(path, ".nii") || ends_with(path, ".nii.gz") || ends_with(path, ".hdr")) return load_nifti(path);
    if (ends_with(path, ".mha") || ends_with(path, ".mhd")) return load_metaimage(path);
    throw volume_error(path + ": unknown volume format (.nrrd, .nhdr, .nii, .nii.gz, .hdr, .mha, .mhd; "
                       "raw files need \"dims\" and \"type\")");
}

void value_range(const volume& v, double& low, double& high)
{
    const size_t count = static_cast<size_t>(v.dims[0]) * v.dims[1] * v.dims[2];
    uint32_t lo = UINT32_MAX, hi = 0;
    for (size_t i = 0; i < count; ++i) {
        const uint32_t s = v.voxel_bytes == 2 ? static_cast<uint32_t>(v.voxels[2 * i] | (v.voxels[2 * i + 1] << 8))
                                              : v.voxels[i];
        lo = std::min(lo, s);
        hi = std::max(hi, s);
    }
    const double a = v.slope * (static_cast<double>(lo) - v.value_offset) + v.intercept;
    const double b = v.slope * (static_cast<double>(hi) - v.value_offset) + v.intercept;
    low = std::min(a, b);
    high = std::max(a, b);
}

volume apply_window(const volume& v, double low, double high)
{
    if (!(high > low)) throw volume_error("window [" + std::to_string(low) + ", " + std::to_string(high) + "] is empty");
    volume out = v;
    const size_t count = static_cast<size_t>(v.dims[0]) * v.dims[1] * v.dims[2];
    out.voxels.assign(count, 0);
    for (size_t i = 0; i < count; ++i) {
        const double s = v.voxel_bytes == 2 ? static_cast<double>(v.voxels[2 * i] | (v.voxels[2 * i + 1] << 8))
                                            : v.voxels[i];
        const double value = v.slope * (s - v.value_offset) + v.intercept;
        out.voxels[i] = static_cast<uint8_t>(std::lround(std::clamp((value - low) / (high - low), 0.0, 1.0) * 255.0));
    }
    out.voxel_bytes = 1;
    out.file_type = voxel_type::u8;
    out.value_offset = 0;
    out.slope = (high - low) / 255.0;
    out.intercept = low;
    return out;
}

volume halve(const volume& v)
{
    volume out;
    out.format = v.format;
    out.file_type = v.file_type;
    out.voxel_bytes = v.voxel_bytes;
    out.value_offset = v.value_offset;
    out.slope = v.slope;
    out.intercept = v.intercept;
    for (int a = 0; a < 3; ++a) {
        out.dims[a] = (v.dims[a] + 1) / 2;
        out.spacing[a] = v.spacing[a] * (v.dims[a] > 1 ? 2.0 : 1.0);
    }
    const size_t nx = v.dims[0], ny = v.dims[1];
    auto at = [&](size_t x, size_t y, size_t z) -> uint32_t {
        const size_t i = x + nx * (y + ny * z);
        return v.voxel_bytes == 2 ? static_cast<uint32_t>(v.voxels[2 * i] | (v.voxels[2 * i + 1] << 8))
                                  : v.voxels[i];
    };
    out.voxels.assign(static_cast<size_t>(out.dims[0]) * out.dims[1] * out.dims[2] * v.voxel_bytes, 0);
    for (uint32_t z = 0; z < out.dims[2]; ++z)
        for (uint32_t y = 0; y < out.dims[1]; ++y)
            for (uint32_t x = 0; x < out.dims[0]; ++x) {
                // The mean of the 2 x 2 x 2 block (fewer at an odd side's end), rounded.
                uint64_t sum = 0, n = 0;
                for (uint32_t dz = 0; dz < 2 && 2 * z + dz < v.dims[2]; ++dz)
                    for (uint32_t dy = 0; dy < 2 && 2 * y + dy < v.dims[1]; ++dy)
                        for (uint32_t dx = 0; dx < 2 && 2 * x + dx < v.dims[0]; ++dx) {
                            sum += at(2 * x + dx, 2 * y + dy, 2 * z + dz);
                            ++n;
                        }
                const uint32_t mean = static_cast<uint32_t>((sum + n / 2) / n);
                const size_t i = x + static_cast<size_t>(out.dims[0]) * (y + static_cast<size_t>(out.dims[1]) * z);
                if (v.voxel_bytes == 2) {
                    out.voxels[2 * i] = static_cast<uint8_t>(mean);
                    out.voxels[2 * i + 1] = static_cast<uint8_t>(mean >> 8);
                } else {
                    out.voxels[i] = static_cast<uint8_t>(mean);
                }
            }
    return out;
}

void write_nrrd(const std::string& path, const volume& v)
{
    std::ofstream f(path, std::ios::binary);
    if (!f) throw volume_error(path + ": cannot create");
    const char* type = v.file_type == voxel_type::u8 ? "uchar" : v.file_type == voxel_type::u16 ? "ushort" : "short";
    f << "NRRD0004\n# written by revolver resample\ntype: " << type << "\ndimension: 3\nsizes: "
      << v.dims[0] << ' ' << v.dims[1] << ' ' << v.dims[2] << "\nspacings: " << v.spacing[0] << ' '
      << v.spacing[1] << ' ' << v.spacing[2] << "\nencoding: raw\nendian: little\n\n";
    if (v.file_type == voxel_type::i16) {
        // Back from the machine's offset storage to the file's signed values.
        std::vector<uint8_t> raw(v.voxels);
        for (size_t i = 1; i < raw.size(); i += 2) raw[i] ^= 0x80;
        f.write(reinterpret_cast<const char*>(raw.data()), static_cast<std::streamsize>(raw.size()));
    } else {
        f.write(reinterpret_cast<const char*>(v.voxels.data()), static_cast<std::streamsize>(v.voxels.size()));
    }
    if (!f) throw volume_error(path + ": write failed");
}

} // namespace rv::host
