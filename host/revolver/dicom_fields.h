// SPDX-License-Identifier: MIT
// A DICOM data set's fields as the series reader (volume_dicom.cpp) takes them, read with GDCM:
// text trimmed of its padding, decimal strings as numbers, unsigned integers (0 where absent).
#ifndef RV_HOST_DICOM_FIELDS_H
#define RV_HOST_DICOM_FIELDS_H

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <gdcmAttribute.h>
#include <gdcmDataSet.h>

namespace rv::host::detail {

inline std::string text_of(const gdcm::DataSet& ds, uint16_t group, uint16_t element)
{
    const gdcm::Tag tag(group, element);
    if (!ds.FindDataElement(tag)) return {};
    const gdcm::ByteValue* bv = ds.GetDataElement(tag).GetByteValue();
    if (bv == nullptr) return {};
    std::string s(bv->GetPointer(), bv->GetLength());
    while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
    while (!s.empty() && s.front() == ' ') s.erase(s.begin());
    return s;
}

// A decimal string's numbers (DS values separated by backslashes); false if any is not a number.
inline bool numbers_of(const std::string& s, std::vector<double>& out)
{
    out.clear();
    std::stringstream in(s);
    std::string part;
    while (std::getline(in, part, '\\')) {
        char* end = nullptr;
        const double x = std::strtod(part.c_str(), &end);
        if (end == part.c_str() || !std::isfinite(x)) return false;
        out.push_back(x);
    }
    return true;
}

template <uint16_t G, uint16_t E>
inline uint32_t unsigned_of(const gdcm::DataSet& ds)
{
    if (!ds.FindDataElement(gdcm::Tag(G, E)) || ds.GetDataElement(gdcm::Tag(G, E)).IsEmpty())
        return 0;
    gdcm::Attribute<G, E> a;
    a.SetFromDataSet(ds);
    return static_cast<uint32_t>(a.GetValue());
}

} // namespace rv::host::detail

#endif
