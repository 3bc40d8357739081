// SPDX-License-Identifier: MIT
// DICOM slices for the tests (dicom_writer.h), written with GDCM's ImageWriter: it fills Image
// Position/Orientation (Patient), Pixel Spacing and the Rescale from the image's own fields.
#include "support/dicom_writer.h"

#include <cstring>
#include <stdexcept>

#include <gdcmAttribute.h>
#include <gdcmImageChangeTransferSyntax.h>
#include <gdcmImageHelper.h>
#include <gdcmImageWriter.h>
#include <gdcmSequenceOfFragments.h>
#include <gdcmTrace.h>

namespace rv::test {

void write_dicom_slice(const std::string& path, const dicom_slice& slice)
{
    if (slice.pixels.size() != static_cast<size_t>(slice.columns) * slice.rows)
        throw std::runtime_error("write_dicom_slice: pixels are not columns x rows");
    gdcm::SmartPointer<gdcm::Image> image = new gdcm::Image;
    // Three dimensions while the origin is set (a 2-D image keeps only its x and y), then two: a
    // single-frame CT slice, not an enhanced multi-frame image.
    image->SetNumberOfDimensions(3);
    image->SetOrigin(slice.position.data());
    image->SetNumberOfDimensions(2);
    image->SetDimension(0, slice.columns);
    image->SetDimension(1, slice.rows);
    image->SetPixelFormat(slice.unsigned_pixels ? gdcm::PixelFormat::UINT16
                                                : gdcm::PixelFormat::INT16);
    image->SetPhotometricInterpretation(gdcm::PhotometricInterpretation::MONOCHROME2);
    gdcm::Trace::WarningOff();
    // GDCM's spacing is (x, y): between columns, then between rows.
    image->SetSpacing(0, slice.pixel_spacing[1]);
    image->SetSpacing(1, slice.pixel_spacing[0]);
    image->SetDirectionCosines(slice.orientation.data());
    image->SetSlope(slice.slope);
    image->SetIntercept(slice.intercept);
    gdcm::DataElement pixel_data(gdcm::Tag(0x7fe0, 0x0010));
    if (slice.undecodable) {
        gdcm::SmartPointer<gdcm::SequenceOfFragments> fragments = new gdcm::SequenceOfFragments;
        gdcm::Fragment junk;
        const char bytes[8] = {0, 0, 1, static_cast<char>(0xb3), 1, 2, 3, 4};
        junk.SetByteValue(bytes, sizeof bytes);
        fragments->AddFragment(junk);
        pixel_data.SetValue(*fragments);
        pixel_data.SetVR(gdcm::VR::OB);
        image->SetTransferSyntax(gdcm::TransferSyntax::MPEG2MainProfile);
    } else {
        pixel_data.SetByteValue(reinterpret_cast<const char*>(slice.pixels.data()),
                                static_cast<uint32_t>(slice.pixels.size() * 2));
        image->SetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
    }
    image->SetDataElement(pixel_data);

    // GDCM writes Rescale Slope/Intercept for some SOP classes only unless told (MR: not).
    gdcm::ImageHelper::SetForceRescaleInterceptSlope(true);
    gdcm::ImageWriter writer;
    if (slice.jpeg_lossless) {
        gdcm::ImageChangeTransferSyntax change;
        change.SetTransferSyntax(gdcm::TransferSyntax::JPEGLosslessProcess14_1);
        change.SetInput(*image);
        if (!change.Change()) throw std::runtime_error("write_dicom_slice: JPEG lossless failed");
        writer.SetImage(change.GetOutput());
    } else {
        writer.SetImage(*image);
    }
    gdcm::DataSet& ds = writer.GetFile().GetDataSet();
    gdcm::Attribute<0x0008, 0x0016> sop_class = {slice.sop_class.c_str()};
    ds.Replace(sop_class.GetAsDataElement());
    gdcm::Attribute<0x0008, 0x0060> modality = {slice.modality.c_str()};
    ds.Replace(modality.GetAsDataElement());
    gdcm::Attribute<0x0020, 0x000e> series = {slice.series_uid.c_str()};
    ds.Replace(series.GetAsDataElement());
    writer.SetFileName(path.c_str());
    const bool written = writer.Write();
    gdcm::ImageHelper::SetForceRescaleInterceptSlope(false); // GDCM's default again: the loader
                                                             // must ask for it itself
    if (!written) throw std::runtime_error("write_dicom_slice: GDCM cannot write " + path);
}

} // namespace rv::test
