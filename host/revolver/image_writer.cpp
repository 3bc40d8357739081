// SPDX-License-Identifier: MIT
// A frame as OpenEXR and as an 8-bit sRGB PNG preview (image_writer.h).
#include "image_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <gif_lib.h>
#include <openexr.h>
#include <png.h>
#include <turbojpeg.h>

#include "revolver/revolver_regs.h"

namespace rv::host {

void write_exr(const std::string& path, const std::vector<float>& rgba, uint32_t width,
               uint32_t height, const std::map<std::string, std::string>& attributes)
{
    try {
        Imf::Header header(static_cast<int>(width), static_cast<int>(height));
        for (const char* c : {"R", "G", "B", "A"}) {
            header.channels().insert(c, Imf::Channel(Imf::FLOAT));
        }
        for (const auto& [key, value] : attributes) {
            header.insert(key, Imf::StringAttribute(value));
        }
        Imf::OutputFile file(path.c_str(), header);
        Imf::FrameBuffer fb;
        const size_t xs = 4 * sizeof(float), ys = xs * width;
        char* base = reinterpret_cast<char*>(const_cast<float*>(rgba.data()));
        const char* names[4] = {"R", "G", "B", "A"};
        for (int c = 0; c < 4; ++c) {
            fb.insert(names[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), xs, ys));
        }
        file.setFrameBuffer(fb);
        file.writePixels(static_cast<int>(height));
    } catch (const std::exception& e) {
        throw std::runtime_error("cannot write " + path + ": " + e.what());
    }
}

namespace {

// OpenEXR 3.1's C++ reader trusts the header: a string attribute's claimed size is allocated
// before it is read (a 1 KB file asked for 1.9 GB), and its channel list is read past the
// size it declares. Its C core (OpenEXRCore) checks every attribute against its size and the
// file, and allocates through the context's functions: the header is first read there, with
// every allocation capped and the image sizes bounded, and a file it refuses is refused here.
constexpr size_t k_max_header_allocation = 64u << 20;

void* capped_alloc(size_t bytes)
{
    return bytes <= k_max_header_allocation ? std::malloc(bytes) : nullptr;
}

// The core's last message on this thread (its handler has no user data).
std::string& core_message()
{
    static thread_local std::string message;
    return message;
}

void core_error(exr_const_context_t, exr_result_t, const char* msg)
{
    core_message() = msg != nullptr ? msg : "";
}

void check_exr_header(const std::string& path)
{
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.error_handler_fn = core_error;
    init.alloc_fn = capped_alloc;
    init.free_fn = std::free;
    init.max_image_width = init.max_image_height = static_cast<int>(RV_MAX_IMAGE_SIDE);
    init.max_tile_width = init.max_tile_height = static_cast<int>(RV_MAX_IMAGE_SIDE);
    // Not strict (that would also refuse long names without their flag, or a missing
    // optional-in-practice attribute, which the C++ reader takes), but any error the core
    // reports refuses the file: it reports a bad attribute (an impossible size, a duplicate)
    // and goes on, and the C++ reader would trust that attribute.
    core_message().clear();
    exr_context_t ctx = nullptr;
    const exr_result_t rc = exr_start_read(&ctx, path.c_str(), &init);
    exr_finish(&ctx);
    if (rc != EXR_ERR_SUCCESS || !core_message().empty()) { // any complaint refuses it
        throw std::runtime_error(core_message().empty() ? exr_get_default_error_message(rc)
                                                        : core_message());
    }
}

// The header's attributes walked as the C++ reader walks them (Imf::Header::readFrom), each
// claimed size checked against what is left of the file: the C++ reader allocates a string
// attribute's claimed size before it reads it. The core (above) checks every attribute of a
// known type against its size, but the C++ reader reads a channel list to its empty name,
// whatever size it declares, and from there on the two can read the same bytes differently
// (a fuzzed 1 KB file had it ask for 1.9 GB): a channel list must be exactly its size here.
// A name is up to a NUL within 256 characters, as Xdr::read takes it.
void check_attribute_sizes(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    in.seekg(0, std::ios::end);
    const int64_t file_size = static_cast<int64_t>(in.tellg());
    in.seekg(0);
    auto fail = [](const std::string& why) { throw std::runtime_error(why); };
    char magic_version[8];
    if (!in.read(magic_version, 8)) fail("shorter than an EXR header");
    const bool multipart = (static_cast<unsigned char>(magic_version[5]) & 0x10) != 0;
    auto read_name = [&](std::string& name) {
        name.clear();
        for (int n = 0; n < 256; ++n) {
            char c;
            if (!in.get(c)) fail("a header that ends inside a name");
            if (c == 0) return;
            name.push_back(c);
        }
        fail("a header name without its NUL");
    };
    auto read_int = [&]() {
        unsigned char b[4];
        if (!in.read(reinterpret_cast<char*>(b), 4)) fail("a header cut short");
        return static_cast<int32_t>(uint32_t{b[0]} | uint32_t{b[1]} << 8 | uint32_t{b[2]} << 16 |
                                    uint32_t{b[3]} << 24);
    };
    for (;;) {
        std::string name, type, channel;
        int attributes = 0;
        for (;; ++attributes) {
            read_name(name);
            if (name.empty()) break;
            read_name(type);
            const int32_t size = read_int();
            const int64_t start = static_cast<int64_t>(in.tellg());
            if (size < 0 || size > file_size - start) {
                fail("its attribute '" + name + "' claims " + std::to_string(size) +
                     " bytes, more than the " + std::to_string(file_size - start) +
                     " left in the file");
            }
            if (type == "chlist") { // Imf::ChannelList: name, then 16 bytes, to an empty name
                for (read_name(channel); !channel.empty(); read_name(channel)) {
                    in.seekg(16, std::ios::cur);
                }
                if (static_cast<int64_t>(in.tellg()) - start != size) {
                    fail("its channel list '" + name + "' is not the " + std::to_string(size) +
                         " bytes it declares");
                }
            } else {
                in.seekg(size, std::ios::cur);
            }
        }
        // A single-part file has one header; a multi-part file's list ends with an empty one.
        if (!multipart || attributes == 0) return;
    }
}

} // namespace

image read_exr(const std::string& path)
{
    try {
        check_exr_header(path);
        check_attribute_sizes(path);
        // OpenEXR's own check of the header's sizes, before it allocates for them (set once:
        // process-wide state, and the viewer reads from several threads).
        static const bool limited = [] {
            Imf::Header::setMaxImageSize(RV_MAX_IMAGE_SIDE, RV_MAX_IMAGE_SIDE);
            Imf::Header::setMaxTileSize(RV_MAX_IMAGE_SIDE, RV_MAX_IMAGE_SIDE);
            return true;
        }();
        (void)limited;
        Imf::InputFile file(path.c_str());
        const Imath::Box2i win = file.header().dataWindow();
        // The size checked before anything is allocated for it (the header says what it
        // likes): no larger than the images the machine makes.
        const int64_t w = static_cast<int64_t>(win.max.x) - win.min.x + 1;
        const int64_t h = static_cast<int64_t>(win.max.y) - win.min.y + 1;
        if (w < 1 || h < 1 || w > RV_MAX_IMAGE_SIDE || h > RV_MAX_IMAGE_SIDE) {
            throw std::runtime_error("its data window is " + std::to_string(w) + " x " +
                                     std::to_string(h) + " pixels (1.." +
                                     std::to_string(RV_MAX_IMAGE_SIDE) + " a side)");
        }
        image img;
        img.width = static_cast<uint32_t>(w);
        img.height = static_cast<uint32_t>(h);
        img.rgba.assign(4 * static_cast<size_t>(img.width) * img.height, 0.0f);
        Imf::FrameBuffer fb;
        const size_t xs = 4 * sizeof(float), ys = xs * img.width;
        const char* names[4] = {"R", "G", "B", "A"};
        for (int c = 0; c < 4; ++c) {
            if (file.header().channels().findChannel(names[c]) == nullptr) {
                throw std::runtime_error(std::string("no ") + names[c] + " channel");
            }
            // Slice::Make places the window's origin at the pixel (a base pointer moved back
            // by the origin, as the plain constructor wants, is undefined for a far window).
            fb.insert(names[c], Imf::Slice::Make(Imf::FLOAT, img.rgba.data() + c, win, xs, ys));
        }
        file.setFrameBuffer(fb);
        file.readPixels(win.min.y, win.max.y);
        return img;
    } catch (const std::exception& e) {
        throw std::runtime_error("cannot read " + path + ": " + e.what());
    }
}

// Linear to sRGB, 8 bits.
static uint8_t srgb8(float linear)
{
    const float x = std::clamp(linear, 0.0f, 1.0f);
    const float s = x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
    return static_cast<uint8_t>(std::lround(s * 255.0f));
}

static std::vector<uint8_t> srgb_pixels(const std::vector<float>& rgba, uint32_t width,
                                        uint32_t height)
{
    std::vector<uint8_t> pixels(static_cast<size_t>(width) * height * 3);
    for (size_t i = 0; i < pixels.size() / 3; ++i) {
        for (int c = 0; c < 3; ++c) pixels[3 * i + c] = srgb8(rgba[4 * i + c]);
    }
    return pixels;
}

void write_png(const std::string& path, const std::vector<float>& rgba, uint32_t width,
               uint32_t height)
{
    write_png_rgb8(path, srgb_pixels(rgba, width, height), width, height);
}

std::vector<uint8_t> encode_png(const std::vector<float>& rgba, uint32_t width, uint32_t height)
{
    const std::vector<uint8_t> pixels = srgb_pixels(rgba, width, height);
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    image.width = width;
    image.height = height;
    image.format = PNG_FORMAT_RGB;
    png_alloc_size_t size = 0;
    // The size first (no memory given), then the bytes.
    if (!png_image_write_to_memory(&image, nullptr, &size, 0, pixels.data(), 0, nullptr))
        throw std::runtime_error(std::string("cannot encode a PNG: ") + image.message);
    std::vector<uint8_t> out(size);
    if (!png_image_write_to_memory(&image, out.data(), &size, 0, pixels.data(), 0, nullptr))
        throw std::runtime_error(std::string("cannot encode a PNG: ") + image.message);
    out.resize(size);
    return out;
}

void write_png_rgb8(const std::string& path, const std::vector<uint8_t>& pixels, uint32_t width,
                    uint32_t height)
{
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    image.width = width;
    image.height = height;
    image.format = PNG_FORMAT_RGB;
    if (!png_image_write_to_file(&image, path.c_str(), 0, pixels.data(), 0, nullptr)) {
        throw std::runtime_error("cannot write " + path + ": " + image.message);
    }
}

std::vector<uint8_t> encode_jpeg(const std::vector<float>& rgba, uint32_t width, uint32_t height,
                                 int quality)
{
    const std::vector<uint8_t> pixels = srgb_pixels(rgba, width, height);
    tjhandle tj = tjInitCompress();
    if (tj == nullptr) throw std::runtime_error("cannot encode a JPEG: no compressor");
    unsigned char* jpeg = nullptr;
    unsigned long size = 0;
    const int failed = tjCompress2(tj, pixels.data(), static_cast<int>(width), 0,
                                   static_cast<int>(height), TJPF_RGB, &jpeg, &size, TJSAMP_420,
                                   std::clamp(quality, 1, 100), TJFLAG_FASTDCT);
    std::vector<uint8_t> out;
    if (!failed) out.assign(jpeg, jpeg + size);
    const std::string why = failed ? tjGetErrorStr2(tj) : "";
    tjFree(jpeg);
    tjDestroy(tj);
    if (failed) throw std::runtime_error("cannot encode a JPEG: " + why);
    return out;
}

void write_gif(const std::string& path, const std::vector<std::vector<float>>& frames,
               uint32_t width, uint32_t height, unsigned delay_ms)
{
    int err = 0;
    GifFileType* gif = EGifOpenFileName(path.c_str(), false, &err);
    if (gif == nullptr)
        throw std::runtime_error("cannot write " + path + ": " + GifErrorString(err));
    auto fail = [&](const char* what) {
        int close_err = 0;
        EGifCloseFile(gif, &close_err);
        throw std::runtime_error("cannot write " + path + ": " + what);
    };
    EGifSetGifVersion(gif, true);
    if (EGifPutScreenDesc(gif, static_cast<int>(width), static_cast<int>(height), 8, 0, nullptr) ==
        GIF_ERROR) {
        fail("screen descriptor");
    }
    // NETSCAPE2.0: loop forever.
    const unsigned char loop[3] = {1, 0, 0};
    if (EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
        EGifPutExtensionBlock(gif, 11, "NETSCAPE2.0") == GIF_ERROR ||
        EGifPutExtensionBlock(gif, 3, loop) == GIF_ERROR ||
        EGifPutExtensionTrailer(gif) == GIF_ERROR) {
        fail("loop extension");
    }
    const size_t pixels = static_cast<size_t>(width) * height;
    std::vector<GifByteType> r(pixels), g(pixels), b(pixels), index(pixels);
    for (const std::vector<float>& f : frames) {
        for (size_t i = 0; i < pixels; ++i) {
            r[i] = srgb8(f[4 * i + 0]);
            g[i] = srgb8(f[4 * i + 1]);
            b[i] = srgb8(f[4 * i + 2]);
        }
        int colours = 256;
        GifColorType palette[256];
        if (GifQuantizeBuffer(width, height, &colours, r.data(), g.data(), b.data(), index.data(),
                              palette) == GIF_ERROR) {
            fail("colour quantisation");
        }
        ColorMapObject* map = GifMakeMapObject(256, palette);
        GraphicsControlBlock gcb{};
        gcb.DelayTime = static_cast<int>(delay_ms / 10);
        gcb.TransparentColor = NO_TRANSPARENT_COLOR;
        GifByteType ext[4];
        const size_t len = EGifGCBToExtension(&gcb, ext);
        const bool ok = EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(len), ext) !=
                            GIF_ERROR &&
                        EGifPutImageDesc(gif, 0, 0, static_cast<int>(width),
                                         static_cast<int>(height), false, map) != GIF_ERROR;
        GifFreeMapObject(map);
        if (!ok) fail("frame header");
        for (uint32_t y = 0; y < height; ++y) {
            if (EGifPutLine(gif, index.data() + static_cast<size_t>(y) * width,
                            static_cast<int>(width)) == GIF_ERROR) {
                fail("pixels");
            }
        }
    }
    if (EGifCloseFile(gif, &err) == GIF_ERROR)
        throw std::runtime_error("cannot write " + path + ": " + GifErrorString(err));
    // giflib creates the file 0600; an image is for everyone to read, like the PNGs.
    std::filesystem::permissions(
        path, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write |
                  std::filesystem::perms::group_read | std::filesystem::perms::others_read);
}

} // namespace rv::host
