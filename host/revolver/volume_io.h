// SPDX-License-Identifier: MIT
// Volume files: the volume as the machine takes it, its loaders (raw: no header, dims and type
// given; NRRD, NIfTI-1 and MetaImage: one file each, volume_<format>.cpp, behind one loader table
// keyed by extension), and what the CLI does to volumes (halve, window, write NRRD). Every failure
// is a volume_error whose message names the file and what is wrong.
#ifndef RV_HOST_VOLUME_IO_H
#define RV_HOST_VOLUME_IO_H

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace rv::host {

class volume_error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class voxel_type { u8, u16, i16 };

// "uint8", "uint16", "int16"; throws volume_error for anything else.
voxel_type parse_voxel_type(const std::string& name);
const char* voxel_type_name(voxel_type t);

// A volume as the machine takes it: index = x + nx (y + ny z); 8-bit or little-endian 16-bit.
// int16 data is stored offset by +32768 (so -32768 -> 0), and `value_offset` says so: a file
// value v is at table index v + value_offset.
struct volume {
    std::array<uint32_t, 3> dims{};
    voxel_type file_type = voxel_type::u8;
    unsigned voxel_bytes = 1;
    int32_t value_offset = 0;
    std::vector<uint8_t> voxels;
    std::array<double, 3> spacing{1.0, 1.0, 1.0}; // from the header when it has them
    // The data's own units (e.g. Hounsfield) of a stored value v: slope (v - value_offset) +
    // intercept (NIfTI's scl_slope / scl_inter; 1 and 0 elsewhere).
    double slope = 1.0, intercept = 0.0;
    std::string format;      // "raw", "nrrd", "nifti", "metaimage", "phantom"
    std::string orientation; // what the header says (reported, not applied)
    // NRRD's space directions: axis i steps by directions[i] in the space (world units); the
    // spacing is their lengths. A note when they are not the space's axes (reported by info).
    bool has_directions = false;
    std::array<std::array<double, 3>, 3> directions{};
    std::string directions_note;
    std::string stored_from; // a wider file type mapped onto 16 bits, if any
    std::string series;      // a DICOM series' Series Instance UID
};

constexpr uint32_t k_max_side = 512; // the VMU has 512 nodes (s.4.2.2)

// What a loader accepts.
struct volume_load_options {
    // The largest side; above the node count only to read a volume for halving (resample).
    uint32_t max_side = k_max_side;
    // A DICOM folder's series, by Series Instance UID; empty: the folder must hold one.
    std::string series;
};

// Voxel i's stored value (the machine's 8 or 16 bits, little-endian).
inline uint32_t stored_value(const volume& v, size_t i)
{
    return v.voxel_bytes == 2 ? static_cast<uint32_t>(v.voxels[2 * i] | (v.voxels[2 * i + 1] << 8))
                              : v.voxels[i];
}
// A stored value in the data's own units.
inline double data_value(const volume& v, double stored)
{
    return v.slope * (stored - v.value_offset) + v.intercept;
}

// Half the size along each axis (odd sides round up), each voxel the rounded mean of its
// 2 x 2 x 2 block; the spacing doubles.
volume halve(const volume& v);
// The data's window [low, high] (its own units) mapped linearly onto 8 bits: the machine's
// native voxel, half the banks of 16-bit data. The scaling then says what each of the 256 table
// indices stands for (low + i (high - low) / 255).
volume apply_window(const volume& v, double low, double high);
// The smallest and largest value in the data's own units.
void value_range(const volume& v, double& low, double& high);

// A NRRD file (raw encoding) of the volume, in its file type and spacing.
// With data_values, a volume whose stored values are scaled (NIfTI's slope and intercept, a wide
// type mapped onto 16 bits) is written as float data values, so that its units survive.
void write_nrrd(const std::string& path, const volume& v, bool data_values = false);

// Raw voxels in file order, little-endian (volume_raw.cpp).
volume load_raw(const std::string& path, std::array<uint32_t, 3> dims, voxel_type type,
                const volume_load_options& options = {});
// NRRD, raw or gzip encoding, data attached or detached (volume_nrrd.cpp).
volume load_nrrd(const std::string& path, const volume_load_options& options = {});
// NIfTI-1 (.nii, .nii.gz, or a .hdr with its .img): uint8, int16, uint16 data, either byte order;
// wider types mapped onto uint16 over their range (volume_nifti.cpp).
volume load_nifti(const std::string& path, const volume_load_options& options = {});
// MetaImage (.mha with the data inside, .mhd with a data file): MET_UCHAR, MET_SHORT, MET_USHORT,
// raw or zlib-compressed (volume_metaimage.cpp).
volume load_metaimage(const std::string& path, const volume_load_options& options = {});

// A folder of DICOM files, one series of single-frame slices (volume_dicom.cpp, with GDCM).
volume load_dicom_series(const std::string& folder, const volume_load_options& options = {});
// Whether a volume path names a folder (a DICOM series) rather than a file.
bool is_volume_folder(const std::string& path);

// A format whose header gives dims and type, and the file name endings that select it.
struct volume_loader {
    const char* format;                  // as volume::format says it
    std::vector<const char*> extensions; // lower case, as a file name must end
    volume (*load)(const std::string& path, const volume_load_options& options);
};
// NRRD (.nrrd, .nhdr), NIfTI-1 (.nii, .nii.gz, .hdr), MetaImage (.mha, .mhd), in this order.
const std::vector<volume_loader>& volume_loaders();
// The loader for the file name's extension; nullptr if none (a raw file, or no volume).
const volume_loader* loader_for(const std::string& path);
// Every loader's extensions: ".nrrd, .nhdr, .nii, .nii.gz, .hdr, .mha, .mhd".
std::string volume_extension_list();
// A folder as a DICOM series, a file by its name's extension (loader_for); anything else is an
// error (raw files need dims and type: load_raw).
volume load_volume_file(const std::string& path, const volume_load_options& options = {});

// Checks dims (1..options.max_side each) and converts file-order voxels of `type` (little-endian
// unless big_endian) into the machine's layout. `what` names the source in errors.
volume from_file_bytes(const std::string& what, std::array<uint32_t, 3> dims, voxel_type type,
                       bool big_endian, const std::vector<uint8_t>& bytes,
                       const volume_load_options& options = {});

} // namespace rv::host

#endif
