// SPDX-License-Identifier: MIT
// A DICOM file's element lengths checked against the bytes that hold them (dicom_checks.h),
// after PS3.5 s.7.1 (data elements), s.7.5 (sequences and items) and s.A.4 (encapsulated pixel
// data, whose fragments are items).
#include "dicom_checks.h"

#include <cctype>
#include <cstring>
#include <string>

namespace rv::host::detail {

namespace {

constexpr uint32_t k_undefined = 0xFFFFFFFFu;

struct walker {
    const uint8_t* p;
    size_t n;
    bool explicit_vr = true, big_endian = false;
    int depth = 0;

    uint32_t u16(size_t at) const
    {
        return big_endian ? (p[at] << 8 | p[at + 1]) : (p[at] | p[at + 1] << 8);
    }
    uint32_t u32(size_t at) const
    {
        return big_endian ? (uint32_t{p[at]} << 24 | p[at + 1] << 16 | p[at + 2] << 8 | p[at + 3])
                          : (p[at] | p[at + 1] << 8 | p[at + 2] << 16 | uint32_t{p[at + 3]} << 24);
    }
    // One of PS3.5's VRs (table 6.2-1): GDCM asserts on other bytes where it expects one.
    static bool valid_vr(const uint8_t* vr)
    {
        static const char* vrs[] = {"AE", "AS", "AT", "CS", "DA", "DS", "DT", "FL", "FD",
                                    "IS", "LO", "LT", "OB", "OD", "OF", "OL", "OV", "OW",
                                    "PN", "SH", "SL", "SQ", "SS", "ST", "SV", "TM", "UC",
                                    "UI", "UL", "UN", "UR", "US", "UT", "UV"};
        for (const char* v : vrs)
            if (vr[0] == v[0] && vr[1] == v[1]) return true;
        return false;
    }
    // The VRs whose length has 4 bytes after 2 reserved ones (PS3.5 table 7.1-1).
    static bool long_vr(const uint8_t* vr)
    {
        static const char* longs[] = {"OB", "OD", "OF", "OL", "OV", "OW", "SQ",
                                      "SV", "UC", "UN", "UR", "UT", "UV"};
        for (const char* l : longs)
            if (vr[0] == l[0] && vr[1] == l[1]) return true;
        return false;
    }

    enum class content { dataset, items, fragments };

    // What lies from `at` up to `end`, or (undefined length) up to the delimiter `until` (an
    // item's or a sequence's), which is consumed: a data set's elements, a sequence's items
    // (each a data set), or encapsulated pixel data's fragments (items of bytes). False if
    // anything runs past its bounds.
    bool walk(size_t& at, size_t end, uint32_t until, content what)
    {
        if (++depth > 64) return false; // nesting deeper than any real file: refuse
        while (at < end) {
            // Fewer bytes than an element header: padding after the last element of the file
            // (GDCM does not read it), or a cut element inside a sequence or an item.
            if (end - at < 8) return depth == 1 && until == 0;
            const uint32_t group = u16(at), element = u16(at + 2);
            const uint32_t tag = group << 16 | element;
            uint32_t length = 0;
            size_t header = 8;
            bool sq = false, un = false;
            if (group == 0xFFFE) { // item, item delimiter, sequence delimiter: no VR
                length = u32(at + 4);
            } else if (what != content::dataset) {
                return false; // a sequence or pixel data holds items only
            } else if (explicit_vr) {
                const uint8_t* vr = p + at + 4;
                if (!valid_vr(vr)) return false;
                if (long_vr(vr)) {
                    if (end - at < 12) return false;
                    length = u32(at + 8);
                    header = 12;
                } else {
                    length = u16(at + 6);
                }
                sq = vr[0] == 'S' && vr[1] == 'Q';
                un = vr[0] == 'U' && vr[1] == 'N';
            } else {
                length = u32(at + 4);
            }
            at += header;
            if (tag == until) {
                --depth;
                return true;
            }
            if (tag == 0xFFFEE00Du || tag == 0xFFFEE0DDu) return false; // a stray delimiter
            if (group == 0xFFFE && (tag != 0xFFFEE000u || what == content::dataset)) return false;
            const bool pixels = tag == 0x7FE00010u;
            if (length == k_undefined) {
                bool ok = false;
                if (tag == 0xFFFEE000u) {
                    if (what == content::fragments) return false; // fragments have lengths
                    ok = walk(at, end, 0xFFFEE00Du, content::dataset);
                } else {
                    // A sequence of undefined length (SQ, or UN: its items implicit VR).
                    const bool was = explicit_vr;
                    if (un) explicit_vr = false;
                    ok = walk(at, end, 0xFFFEE0DDu, pixels ? content::fragments : content::items);
                    explicit_vr = was;
                }
                if (!ok) return false;
                continue;
            }
            if (length > end - at) return false;
            size_t inner = at;
            if (sq && !walk(inner, at + length, 0, content::items)) return false;
            if (tag == 0xFFFEE000u && what == content::items &&
                !walk(inner, at + length, 0, content::dataset))
                return false;
            at += length;
        }
        --depth;
        return until == 0; // a delimiter was due and the bytes ran out
    }
};

} // namespace

bool dicom_lengths_fit(const std::vector<uint8_t>& file)
{
    walker w{file.data(), file.size()};
    size_t at = 0;
    if (file.size() >= 132 && std::memcmp(file.data() + 128, "DICM", 4) == 0) at = 132;
    // The file meta group (0002,xxxx): explicit VR little endian; its transfer syntax says how
    // the rest is encoded.
    std::string syntax;
    uint64_t group_end = 0; // where (0002,0000), the group's length, says the group ends
    while (at + 8 <= file.size() && (file[at] | file[at + 1] << 8) == 0x0002) {
        const size_t start = at;
        const uint8_t* vr = file.data() + at + 4;
        if (!walker::valid_vr(vr)) return false; // the meta group is always explicit VR
        uint32_t length = 0;
        size_t header = 8;
        if (walker::long_vr(vr)) {
            if (file.size() - at < 12) return false;
            length = w.u32(at + 8);
            header = 12;
        } else {
            length = w.u16(at + 6);
        }
        if (length > file.size() - at - header) return false;
        at += header;
        const uint32_t element = file[start + 2] | file[start + 3] << 8;
        if (element == 0x0000 && length == 4) group_end = at + 4 + uint64_t{w.u32(at)};
        if (element == 0x0010) {
            syntax.assign(reinterpret_cast<const char*>(file.data() + at), length);
            while (!syntax.empty() && (syntax.back() == '\0' || syntax.back() == ' '))
                syntax.pop_back();
        }
        at += length;
    }
    // A file that ends inside or right after its meta group (GDCM asserts reading on): no data
    // set, or a group length past the end. A stale length within the file is not refused (GDCM
    // does not trust it; anonymisers leave it so).
    if (at >= file.size() || group_end > file.size()) return false;
    if (syntax == "1.2.840.10008.1.2.1.99") return true; // deflated: GDCM inflates it
    // A private transfer syntax: its encoding is not known here; GDCM's to read or refuse.
    if (!syntax.empty() && syntax.rfind("1.2.840.10008.1.2", 0) != 0) return true;
    w.explicit_vr = syntax != "1.2.840.10008.1.2" && !(syntax.empty() && at == 0);
    w.big_endian = syntax == "1.2.840.10008.1.2.2";
    if (syntax.empty() && at == 0 && file.size() >= 6) {
        // No meta group (an old ACR-NEMA style file): implicit VR unless the bytes show a VR.
        w.explicit_vr = std::isupper(file[4]) && std::isupper(file[5]);
    }
    return w.walk(at, file.size(), 0, walker::content::dataset);
}

std::string pixel_module_problem(uint32_t bits_allocated, uint32_t bits_stored, uint32_t high_bit,
                                 uint32_t representation)
{
    // Only what no image can have (old files with 12 bits allocated, or a high bit other than
    // stored - 1, are GDCM's to read or refuse).
    const uint32_t a = bits_allocated;
    if ((a != 0 && (bits_stored > a || high_bit >= a)) || a > 64 || representation > 1) {
        return "its pixel module is not an image's (bits allocated " + std::to_string(a) +
               ", stored " + std::to_string(bits_stored) + ", high bit " +
               std::to_string(high_bit) + ", pixel representation " +
               std::to_string(representation) + ")";
    }
    return {};
}

} // namespace rv::host::detail
