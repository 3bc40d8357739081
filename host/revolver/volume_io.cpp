// SPDX-License-Identifier: MIT
// Volume files (volume_io.h): voxel types, file bytes into the machine's layout, and the loader
// table that picks a format by the file name's extension.
#include "volume_io.h"

#include <algorithm>
#include <filesystem>

#include "volume_file_support.h"

namespace rv::host {

using detail::file_bytes_of;
using detail::voxel_count;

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

volume from_file_bytes(const std::string& what, std::array<uint32_t, 3> dims, voxel_type type,
                       bool big_endian, const std::vector<uint8_t>& bytes,
                       const volume_load_options& options)
{
    const uint64_t count = voxel_count(what, dims, options);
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

const std::vector<volume_loader>& volume_loaders()
{
    static const std::vector<volume_loader> loaders = {
        {"nrrd", {".nrrd", ".nhdr"}, load_nrrd},
        {"nifti", {".nii", ".nii.gz", ".hdr"}, load_nifti},
        {"metaimage", {".mha", ".mhd"}, load_metaimage},
    };
    return loaders;
}

const volume_loader* loader_for(const std::string& path)
{
    for (const volume_loader& loader : volume_loaders()) {
        for (const char* extension : loader.extensions) {
            if (detail::ends_with(path, extension)) return &loader;
        }
    }
    return nullptr;
}

std::string volume_extension_list()
{
    std::string list;
    for (const volume_loader& loader : volume_loaders()) {
        for (const char* extension : loader.extensions) {
            list += (list.empty() ? "" : ", ") + std::string(extension);
        }
    }
    return list;
}

bool is_volume_folder(const std::string& path)
{
    std::error_code ec;
    return std::filesystem::is_directory(path, ec);
}

volume load_volume_file(const std::string& path, const volume_load_options& options)
{
    if (is_volume_folder(path)) return load_dicom_series(path, options);
    if (const volume_loader* loader = loader_for(path)) return loader->load(path, options);
    throw volume_error(path + ": unknown volume format (" + volume_extension_list() +
                       ", or a folder of DICOM files; raw files need \"dims\" and \"type\")");
}

} // namespace rv::host
