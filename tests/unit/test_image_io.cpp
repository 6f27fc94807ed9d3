// The image module: TGA variants written byte by byte, PNG and EXR round
// trips, errors, atomic writes, and agreement with OpenImageIO's tools.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <half.h>

#include "image/image_io.h"
#include "util/error.h"
#include "util/input_limits.h"
#include "test_paths.h"

namespace sheen {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;

constexpr const char* kOiiotool = "/usr/bin/oiiotool";
constexpr const char* kIdiff = "/usr/bin/idiff";

fs::path fresh_dir(const std::string& name) {
  fs::path dir = fs::path(SHEEN_TEST_TMP) / "image_io" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void save_bytes(const fs::path& file, const Bytes& bytes) {
  std::ofstream out(file, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

Bytes load_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  return names;
}

// Distinct values per pixel and channel; rows differ, so a flip shows.
Image8 pattern8(int w, int h, int c) {
  Image8 image(w, h, c);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    image.pixels[i] = static_cast<std::uint8_t>((i * 37 + i / 7) % 256);
  }
  return image;
}

// Pseudo-random bytes (a fixed LCG): they do not compress, so the file is big.
Image8 noise8(int w, int h, int c) {
  Image8 image(w, h, c);
  std::uint32_t state = 12345;
  for (auto& v : image.pixels) {
    state = state * 1664525u + 1013904223u;
    v = static_cast<std::uint8_t>(state >> 24);
  }
  return image;
}

// Runs of equal pixels on the left half (for RLE run packets), distinct
// pixels on the right (raw packets), every row different.
Image8 banded8(int w, int h, int c) {
  Image8 image(w, h, c);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int k = 0; k < c; ++k) {
        image.at(x, y, k) = static_cast<std::uint8_t>(x < w / 2 ? y * 40 + k * 7 : (x * 31 + y * 17 + k * 50) % 256);
      }
    }
  }
  return image;
}

// ---- TGA, byte by byte (Truevision TGA 2.0: 18-byte header, pixels BGR(A)).

enum TgaType : std::uint8_t { kMapped = 1, kTrue = 2, kMappedRle = 9, kTrueRle = 10 };

void put16(Bytes& out, int v) {
  out.push_back(static_cast<std::uint8_t>(v & 0xff));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
}

// The pixels in file order: bottom row first unless top_left; each element
// is B G R [A] for true colour or one palette index.
std::vector<Bytes> file_order(const Image8& image, bool top_left) {
  std::vector<Bytes> pixels;
  for (int row = 0; row < image.height; ++row) {
    int y = top_left ? row : image.height - 1 - row;
    for (int x = 0; x < image.width; ++x) {
      Bytes p(&image.at(x, y), &image.at(x, y) + image.channels);
      if (p.size() >= 3) std::swap(p[0], p[2]);
      pixels.push_back(p);
    }
  }
  return pixels;
}

Bytes concatenated(const std::vector<Bytes>& px) {
  Bytes out;
  for (const Bytes& p : px) out.insert(out.end(), p.begin(), p.end());
  return out;
}

// RLE packets: 0x80 | (n - 1) then one pixel for a run, (n - 1) then n pixels
// for raw data. Packets may span rows, as in many real files.
Bytes rle_encode(const std::vector<Bytes>& px) {
  Bytes out;
  std::size_t i = 0;
  while (i < px.size()) {
    std::size_t run = 1;
    while (i + run < px.size() && run < 128 && px[i + run] == px[i]) ++run;
    if (run >= 2) {
      out.push_back(static_cast<std::uint8_t>(0x80 | (run - 1)));
      out.insert(out.end(), px[i].begin(), px[i].end());
      i += run;
      continue;
    }
    std::size_t raw = 1;
    while (i + raw < px.size() && raw < 128 && !(i + raw + 1 < px.size() && px[i + raw] == px[i + raw + 1])) ++raw;
    out.push_back(static_cast<std::uint8_t>(raw - 1));
    for (std::size_t k = 0; k < raw; ++k) out.insert(out.end(), px[i + k].begin(), px[i + k].end());
    i += raw;
  }
  return out;
}

// A true-colour TGA (24 or 32 bits) of `image` (RGB or RGBA).
Bytes true_colour_tga(const Image8& image, bool rle, bool top_left) {
  const int alpha_bits = image.channels == 4 ? 8 : 0;
  Bytes out = {0, 0, rle ? kTrueRle : kTrue, 0, 0, 0, 0, 0};
  put16(out, 0);
  put16(out, 0);
  put16(out, image.width);
  put16(out, image.height);
  out.push_back(static_cast<std::uint8_t>(8 * image.channels));
  out.push_back(static_cast<std::uint8_t>(alpha_bits | (top_left ? 0x20 : 0)));
  std::vector<Bytes> px = file_order(image, top_left);
  Bytes data = rle ? rle_encode(px) : concatenated(px);
  out.insert(out.end(), data.begin(), data.end());
  return out;
}

// An 8-bit colour-mapped TGA, bottom-left origin, with a 256-entry 24-bit grey
// palette (entry i = (i, i, i)), like the course's height maps.
Bytes grey_mapped_tga(const Image8& indices, bool rle) {
  Bytes out = {0, 1, rle ? kMappedRle : kMapped};
  put16(out, 0);    // first palette entry
  put16(out, 256);  // palette length
  out.push_back(24);
  put16(out, 0);
  put16(out, 0);
  put16(out, indices.width);
  put16(out, indices.height);
  out.push_back(8);
  out.push_back(0);
  for (int i = 0; i < 256; ++i) out.insert(out.end(), 3, static_cast<std::uint8_t>(i));
  std::vector<Bytes> px = file_order(indices, false);
  Bytes data = rle ? rle_encode(px) : concatenated(px);
  out.insert(out.end(), data.begin(), data.end());
  return out;
}

void expect_same_image(const Image8& a, const Image8& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.channels, b.channels);
  EXPECT_TRUE(a.pixels == b.pixels);
}

// Runs `call`, expects Error with `code` and a message naming `file`.
void expect_error(const std::function<void()>& call, ExitCode code, const fs::path& file) {
  try {
    call();
    ADD_FAILURE() << "no error for " << file;
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), code) << e.what();
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
}

TEST(ImageIo, TgaBottomLeftAndTopLeftGiveTopRowFirst) {
  fs::path dir = fresh_dir("tga_origin");
  Image8 picture = banded8(6, 4, 3);
  save_bytes(dir / "bottom.tga", true_colour_tga(picture, false, false));
  save_bytes(dir / "top.tga", true_colour_tga(picture, false, true));
  expect_same_image(read_image8(dir / "bottom.tga"), picture);
  expect_same_image(read_image8(dir / "top.tga"), picture);
}

TEST(ImageIo, TgaRle32BitKeepsAlpha) {
  fs::path dir = fresh_dir("tga_rle32");
  Image8 picture = banded8(8, 5, 4);
  Bytes file = true_colour_tga(picture, true, false);
  ASSERT_LT(file.size(), 18u + picture.pixels.size());  // the runs did compress
  save_bytes(dir / "rle.tga", file);
  expect_same_image(read_image8(dir / "rle.tga"), picture);
  expect_same_image(read_image8(dir / "rle.tga", 3), keep_channels(picture, 3));
}

void check_grey_mapped(bool rle) {
  fs::path dir = fresh_dir(rle ? "tga_mapped_rle" : "tga_mapped");
  Image8 grey = banded8(9, 4, 1);
  save_bytes(dir / "height.tga", grey_mapped_tga(grey, rle));
  // The palette's 24-bit entries give RGB; asking for one channel gives the
  // grey level exactly (stb's luma of r = g = b is that value).
  Image8 rgb = read_image8(dir / "height.tga");
  ASSERT_EQ(rgb.channels, 3);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 9; ++x) EXPECT_EQ(rgb.at(x, y, 1), grey.at(x, y)) << x << "," << y;
  }
  expect_same_image(read_image8(dir / "height.tga", 1), grey);
}

TEST(ImageIo, TgaColourMappedRleGreyPalette) { check_grey_mapped(true); }
TEST(ImageIo, TgaColourMappedUncompressedGreyPalette) { check_grey_mapped(false); }

// Found by tests/fuzz/fuzz_image: stb_image reads missing TGA bytes as zeros,
// so a truncated TGA loaded, and 24 bytes claiming 8192 x 4096 were decoded.
TEST(ImageIo, TruncatedTgaIsRefusedNamingTheFile) {
  fs::path dir = fresh_dir("tga_truncated");
  const Image8 picture = pattern8(16, 8, 4);
  const Image8 grey = pattern8(16, 8, 1);
  for (Bytes file : {true_colour_tga(picture, false, false), true_colour_tga(picture, true, false),
                     grey_mapped_tga(grey, false), grey_mapped_tga(grey, true)}) {
    file.resize(file.size() - 1);
    save_bytes(dir / "cut.tga", file);
    try {
      read_image8(dir / "cut.tga");
      FAIL() << "a truncated TGA was read";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::input);
      const std::string message = e.what();
      EXPECT_EQ(message.rfind((dir / "cut.tga").string() + ": cannot read image: truncated", 0), 0u) << message;
    }
  }
}

TEST(ImageIo, NonPowerOfTwoSizesRoundTripThroughPngAndTga) {
  fs::path dir = fresh_dir("npot");
  for (int size : {129, 200, 257}) {
    Image8 picture = pattern8(size, size, size == 200 ? 3 : 4);
    fs::path png = dir / ("p" + std::to_string(size) + ".png");
    fs::path tga = dir / ("p" + std::to_string(size) + ".tga");
    write_png(png, picture);
    write_tga(tga, picture);
    expect_same_image(read_image8(png), picture);
    expect_same_image(read_image8(tga), picture);
  }
}

TEST(ImageIo, OneChannelPngStaysOneChannel) {
  fs::path dir = fresh_dir("grey_png");
  Image8 grey = pattern8(13, 7, 1);
  write_png(dir / "g.png", grey);
  expect_same_image(read_image8(dir / "g.png"), grey);
  Image8 rgba = read_image8(dir / "g.png", 4);
  EXPECT_EQ(rgba.at(5, 3, 2), grey.at(5, 3));
  EXPECT_EQ(rgba.at(5, 3, 3), 255);
}

ImageF pattern_f(int w, int h, int c) {
  ImageF image(w, h, c);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    image.pixels[i] = static_cast<float>(i) * 0.37f - 3.0f;  // negative, > 1, not dyadic
  }
  image.pixels[0] = std::numeric_limits<float>::infinity();
  image.pixels[1] = 1e-40f;  // a denormal
  return image;
}

TEST(ImageIo, ExrRoundTripIsBitExact) {
  fs::path dir = fresh_dir("exr");
  for (int channels = 1; channels <= 4; ++channels) {
    ImageF image = pattern_f(11, 6, channels);
    fs::path file = dir / ("c" + std::to_string(channels) + ".exr");
    write_exr(file, image);
    ImageF back = read_image_float(file);
    ASSERT_EQ(back.width, 11);
    ASSERT_EQ(back.height, 6);
    ASSERT_EQ(back.channels, channels);
    EXPECT_EQ(std::memcmp(back.pixels.data(), image.pixels.data(), image.pixels.size() * sizeof(float)), 0);
  }
}

TEST(ImageIo, ExrWritesAreDeterministic) {
  fs::path dir = fresh_dir("exr_determinism");
  ImageF image = pattern_f(17, 9, 3);
  write_exr(dir / "a.exr", image);
  write_exr(dir / "b.exr", image);
  EXPECT_TRUE(load_bytes(dir / "a.exr") == load_bytes(dir / "b.exr"));
}

// A half-float RGB file whose data window starts at (3, -2), written with
// OpenEXR directly.
TEST(ImageIo, ExrHalfChannelsAndOffsetDataWindow) {
  fs::path file = fresh_dir("exr_window") / "w.exr";
  const Imath::Box2i display(Imath::V2i(0, 0), Imath::V2i(9, 9));
  const Imath::Box2i data(Imath::V2i(3, -2), Imath::V2i(6, 0));  // 4 x 3
  std::vector<half> pixels(4 * 3 * 3);
  for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = half(static_cast<float>(i) * 0.5f - 2.0f);
  {
    Imf::Header header(display, data);
    for (const char* name : {"R", "G", "B"}) header.channels().insert(name, Imf::Channel(Imf::HALF));
    Imf::FrameBuffer frame;
    for (std::size_t c = 0; c < 3; ++c) {
      frame.insert(std::string(1, "RGB"[c]),
                   Imf::Slice::Make(Imf::HALF, pixels.data() + c, data, 3 * sizeof(half), 12 * sizeof(half)));
    }
    Imf::OutputFile out(file.c_str(), header);
    out.setFrameBuffer(frame);
    out.writePixels(3);
  }
  ImageF image = read_image_float(file);
  ASSERT_EQ(image.width, 4);
  ASSERT_EQ(image.height, 3);
  ASSERT_EQ(image.channels, 3);
  for (std::size_t i = 0; i < pixels.size(); ++i) EXPECT_EQ(image.pixels[i], static_cast<float>(pixels[i]));
}

TEST(ImageIo, MissingEmptyAndGarbageFilesAreInputErrors) {
  fs::path dir = fresh_dir("bad_input");
  save_bytes(dir / "empty.png", {});
  save_bytes(dir / "garbage.png", Bytes(300, 0x5a));
  save_bytes(dir / "garbage.exr", Bytes(300, 0x5a));
  Bytes zero_size = true_colour_tga(Image8(1, 1, 3), false, false);
  zero_size[12] = 0;  // width 0
  save_bytes(dir / "zero.tga", zero_size);
  for (const char* name : {"missing.png", "empty.png", "garbage.png", "zero.tga"}) {
    expect_error([&] { read_image8(dir / name); }, ExitCode::input, dir / name);
  }
  for (const char* name : {"missing.exr", "garbage.exr", "garbage.png"}) {
    expect_error([&] { read_image_float(dir / name); }, ExitCode::input, dir / name);
  }
  expect_error([&] { read_image8(dir); }, ExitCode::input, dir);
  expect_error([&] { read_image(dir / "x.tif"); }, ExitCode::input, dir / "x.tif");
}

TEST(ImageLimits, SizeProblemsNameTheLimit) {
  EXPECT_EQ(image_size_problem(kMaxImageSide, kMaxImagePixels / kMaxImageSide), "");
  EXPECT_EQ(image_size_problem(1, 1), "");
  EXPECT_EQ(image_size_problem(8193, 1), "8193 x 1 pixels: wider than the limit of 8192");
  EXPECT_EQ(image_size_problem(1, 8193), "1 x 8193 pixels: taller than the limit of 8192");
  EXPECT_EQ(image_size_problem(8192, 4097), "8192 x 4097 pixels: more than the limit of 33554432 pixels");
  EXPECT_EQ(image_size_problem(0, 5), "0 x 5 pixels: empty");
  EXPECT_EQ(image_size_problem(-4294967296, 3), "-4294967296 x 3 pixels: empty");
  EXPECT_NE(image_size_problem(INT64_MAX, INT64_MAX), "");
}

void put32be(Bytes& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

// A PNG chunk: length, type, data, CRC-32 (PNG spec, 5.3; the bitwise form).
void put_png_chunk(Bytes& out, const char* type, const Bytes& data) {
  put32be(out, static_cast<std::uint32_t>(data.size()));
  Bytes body(type, type + 4);
  body.insert(body.end(), data.begin(), data.end());
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::uint8_t b : body) {
    crc ^= b;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  out.insert(out.end(), body.begin(), body.end());
  put32be(out, crc ^ 0xFFFFFFFFu);
}

// Signature, IHDR of an 8-bit RGB image of w x h, IEND: only the header a
// reader must check before it allocates anything.
Bytes png_header_only(std::uint32_t w, std::uint32_t h) {
  Bytes out{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  Bytes ihdr;
  put32be(ihdr, w);
  put32be(ihdr, h);
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});
  put_png_chunk(out, "IHDR", ihdr);
  put_png_chunk(out, "IEND", {});
  return out;
}

void expect_read_error(const std::function<void()>& call, const fs::path& file, const std::string& reason) {
  try {
    call();
    ADD_FAILURE() << "no error for " << file;
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::input) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(file.string() + ": cannot read image: ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
  }
}

TEST(ImageIo, PngAndTgaHeadersBeyondTheLimitsAreRefused) {
  const fs::path dir = fresh_dir("png_limits");
  save_bytes(dir / "wide.png", png_header_only(16384, 16384));
  expect_read_error([&] { read_image8(dir / "wide.png"); }, dir / "wide.png",
                    "16384 x 16384 pixels: wider than the limit of 8192");
  save_bytes(dir / "many.png", png_header_only(6000, 6000));
  expect_read_error([&] { read_image_float(dir / "many.png"); }, dir / "many.png",
                    "6000 x 6000 pixels: more than the limit of 33554432 pixels");
  Bytes tall = true_colour_tga(Image8(1, 1, 3), false, false);
  tall[14] = 0x01;  // height 8193, little-endian at bytes 14-15
  tall[15] = 0x20;
  save_bytes(dir / "tall.tga", tall);
  expect_read_error([&] { read_image8(dir / "tall.tga"); }, dir / "tall.tga", "taller than the limit of 8192");
}

// A real EXR with its dataWindow attribute rewritten to (0,0)-(w-1,h-1) and
// zeros appended for the longer line offset table: a small file whose header
// claims a huge image.
void write_exr_claiming(const fs::path& file, int w, int h) {
  write_exr(file, pattern_f(4, 4, 3));
  Bytes bytes = load_bytes(file);
  const std::string key("dataWindow\0box2i\0", 17);
  const auto at = std::search(bytes.begin(), bytes.end(), key.begin(), key.end());
  ASSERT_NE(at, bytes.end());
  const std::size_t box = static_cast<std::size_t>(at - bytes.begin()) + key.size() + 4;  // after the size
  const std::int32_t window[4] = {0, 0, w - 1, h - 1};
  std::memcpy(bytes.data() + box, window, sizeof(window));  // little-endian, as EXR
  bytes.resize(bytes.size() + 65536, 0);
  save_bytes(file, bytes);
}

TEST(ImageIo, ExrHeadersBeyondTheLimitsAreRefused) {
  const fs::path dir = fresh_dir("exr_limits");
  write_exr_claiming(dir / "wide.exr", 20000, 20000);
  ASSERT_LT(fs::file_size(dir / "wide.exr"), 100000u);
  expect_read_error([&] { read_image_float(dir / "wide.exr"); }, dir / "wide.exr",
                    "20000 x 20000 pixels: wider than the limit of 8192");
  // OpenEXR's own guard refuses an absurd window when it reads the header.
  write_exr_claiming(dir / "absurd.exr", 100000, 100000);
  expect_read_error([&] { read_image_float(dir / "absurd.exr"); }, dir / "absurd.exr", "maximum width of 32768");
  write_exr_claiming(dir / "many.exr", 6000, 6000);
  expect_read_error([&] { read_image_float(dir / "many.exr"); }, dir / "many.exr",
                    "6000 x 6000 pixels: more than the limit of 33554432 pixels");
}

TEST(ImageIo, FifosDevicesAndHugeFilesAreRefusedBeforeReading) {
  const fs::path dir = fresh_dir("bounded");
  const fs::path fifo = dir / "fifo.png";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_read_error([&] { read_image8(fifo); }, fifo, "not a regular file");  // no writer: would hang
  expect_read_error([&] { read_image_float("/dev/zero"); }, "/dev/zero", "not a regular file");
  const fs::path huge = dir / "huge.exr";
  { std::ofstream create(huge); }
  fs::resize_file(huge, kMaxImageFileBytes + 1);  // sparse: no disk used
  expect_read_error([&] { read_image_float(huge); }, huge,
                    std::to_string(kMaxImageFileBytes + 1) + " bytes; the limit is 513 MiB");
}

TEST(ImageIo, WriteIntoMissingDirectoryLeavesNothing) {
  fs::path dir = fresh_dir("missing_dir");
  ImageF image = pattern_f(4, 4, 3);
  expect_error([&] { write_png(dir / "no" / "a.png", to_image8(image)); }, ExitCode::output, dir / "no" / "a.png");
  expect_error([&] { write_exr(dir / "no" / "a.exr", image); }, ExitCode::output, dir / "no" / "a.exr");
  EXPECT_TRUE(listing(dir).empty());
}

// Lowers the file size limit so that a write fails part way, after the
// temporary file exists (SIGXFSZ ignored: write(2) then fails with EFBIG).
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &saved_);
    previous_ = signal(SIGXFSZ, SIG_IGN);
    rlimit limit = saved_;
    limit.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &saved_);
    signal(SIGXFSZ, previous_);
  }

 private:
  rlimit saved_{};
  sighandler_t previous_ = SIG_DFL;
};

void check_failed_write_keeps_target(const fs::path& target, const std::function<void()>& small,
                                     const std::function<void()>& large) {
  small();
  const Bytes before = load_bytes(target);
  ASSERT_LT(before.size(), 4096u);
  // Only the call runs under the limit: gtest's own output may go to a file.
  std::optional<Error> error;
  {
    FileSizeLimit limit(4096);
    try {
      large();
    } catch (const Error& e) {
      error = e;
    }
  }
  ASSERT_TRUE(error.has_value()) << "the large write did not fail";
  EXPECT_EQ(error->code(), ExitCode::output);
  EXPECT_NE(std::string(error->what()).find(target.string() + ": cannot write"), std::string::npos) << error->what();
  EXPECT_TRUE(load_bytes(target) == before);
  EXPECT_EQ(listing(target.parent_path()), std::vector<std::string>{target.filename().string()});
}

TEST(ImageIo, FailedPngWriteKeepsTargetAndLeavesNoTemporary) {
  fs::path target = fresh_dir("failed_png") / "t.png";
  check_failed_write_keeps_target(target, [&] { write_png(target, pattern8(4, 4, 3)); },
                                  [&] { write_png(target, noise8(64, 64, 3)); });
}

TEST(ImageIo, FailedExrWriteKeepsTargetAndLeavesNoTemporary) {
  fs::path target = fresh_dir("failed_exr") / "t.exr";
  check_failed_write_keeps_target(target, [&] { write_exr(target, pattern_f(4, 4, 3)); },
                                  [&] { write_exr(target, pattern_f(129, 129, 4)); });
}

TEST(ImageIo, ToImage8RoundsClampsAndSendsNanToZero) {
  ImageF image(6, 1, 1);
  image.pixels = {-0.5f, 0.5f / 255.0f - 1e-4f, 0.5f / 255.0f + 1e-4f, 0.5f, 2.0f, std::nanf("")};
  Image8 bytes = to_image8(image);
  EXPECT_EQ(bytes.pixels, (PixelVector<std::uint8_t>{0, 0, 1, 128, 255, 0}));
  Image8 all(256, 1, 1);
  for (int i = 0; i < 256; ++i) all.pixels[i] = static_cast<std::uint8_t>(i);
  ImageF f = to_float(all);
  EXPECT_EQ(f.pixels[51], 51.0f / 255.0f);
  EXPECT_TRUE(to_image8(f).pixels == all.pixels);
}

TEST(ImageIo, KeepChannelsTakesTheFirstOnes) {
  Image8 rgba = pattern8(3, 2, 4);
  Image8 rgb = keep_channels(rgba, 3);
  ASSERT_EQ(rgb.channels, 3);
  EXPECT_EQ(rgb.at(2, 1, 2), rgba.at(2, 1, 2));
  EXPECT_EQ(rgb.at(1, 1, 0), rgba.at(1, 1, 0));
  ImageF grey = keep_channels(pattern_f(3, 2, 3), 1);
  EXPECT_EQ(grey.at(2, 1), pattern_f(3, 2, 3).at(2, 1, 0));
  EXPECT_THROW(keep_channels(rgb, 4), std::invalid_argument);
}

TEST(ImageIo, WriteImageDispatchesOnExtension) {
  fs::path dir = fresh_dir("dispatch");
  ImageF image = to_float(pattern8(5, 3, 3));
  write_image(dir / "a.png", image);
  write_image(dir / "a.EXR", image);
  EXPECT_TRUE(read_image(dir / "a.png").pixels == image.pixels);
  EXPECT_TRUE(read_image(dir / "a.EXR").pixels == image.pixels);
  expect_error([&] { write_image(dir / "a.tif", image); }, ExitCode::output, dir / "a.tif");
  EXPECT_FALSE(fs::exists(dir / "a.tif"));
}

// ---- Interoperability with OpenImageIO's command-line tools.

struct ToolRun {
  int status = -1;
  std::string output;
};

ToolRun run_tool(const std::string& command) {
  ToolRun result;
  std::FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) result.output += buffer;
  int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string quoted(const fs::path& file) { return "'" + file.string() + "'"; }

bool oiio_tools_installed() { return fs::exists(kOiiotool) && fs::exists(kIdiff); }
// A missing tool fails the test, never skips it: CI installs them.
constexpr const char* kInstallTools = "/usr/bin/oiiotool or /usr/bin/idiff is missing: install openimageio-tools (CI installs it)";

// `oiiotool --info --dumpdata FILE` prints "Pixel (x, y): v v v" per pixel
// (for 8-bit files followed by "(f f f)", the values / 255). Returns the
// numbers of each pixel, indexed y * width + x.
std::vector<std::vector<double>> dump_pixels(const fs::path& file, int width) {
  ToolRun r = run_tool(std::string(kOiiotool) + " --info --dumpdata " + quoted(file));
  EXPECT_EQ(r.status, 0) << r.output;
  std::vector<std::vector<double>> pixels;
  std::istringstream lines(r.output);
  std::string line;
  while (std::getline(lines, line)) {
    int x = 0;
    int y = 0;
    const auto at = line.find("Pixel (");
    if (at == std::string::npos || std::sscanf(line.c_str() + at, "Pixel (%d, %d):", &x, &y) != 2) continue;
    std::string values = line.substr(line.find(':', at) + 1);
    for (char& ch : values) ch = (ch == '(' || ch == ')') ? ' ' : ch;
    std::istringstream in(values);
    std::size_t index = static_cast<std::size_t>(y * width + x);
    if (pixels.size() <= index) pixels.resize(index + 1);
    for (double v; in >> v;) pixels[index].push_back(v);
  }
  return pixels;
}

// Checks oiiotool's dump of `file` against `expected(x, y)`, the numbers it
// should print for that pixel.
void expect_dump(const fs::path& file, int width, int height,
                 const std::function<std::vector<double>(int, int)>& expected, double tolerance) {
  auto pixels = dump_pixels(file, width);
  ASSERT_EQ(pixels.size(), static_cast<std::size_t>(width * height));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::vector<double> want = expected(x, y);
      const auto& got = pixels[static_cast<std::size_t>(y * width + x)];
      ASSERT_EQ(got.size(), want.size()) << x << "," << y;
      for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(got[i], want[i], tolerance) << x << "," << y;
    }
  }
}

TEST(ImageIo, OiiotoolReadsOurPngValues) {
  ASSERT_TRUE(oiio_tools_installed()) << kInstallTools;
  fs::path file = fresh_dir("oiio_png") / "a.png";
  Image8 image = pattern8(7, 5, 3);
  write_png(file, image);
  // The bytes, then the bytes / 255 (printed with 6 digits).
  expect_dump(file, 7, 5, [&](int x, int y) {
    std::vector<double> v;
    for (int c = 0; c < 3; ++c) v.push_back(image.at(x, y, c));
    for (int c = 0; c < 3; ++c) v.push_back(image.at(x, y, c) / 255.0);
    return v;
  }, 1e-6);
}

TEST(ImageIo, OiiotoolReadsOurExrValues) {
  ASSERT_TRUE(oiio_tools_installed()) << kInstallTools;
  fs::path file = fresh_dir("oiio_exr") / "a.exr";
  ImageF image(7, 5, 4);
  // Dyadic values, so that oiiotool's 9 decimals print them exactly.
  for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = static_cast<float>(i) / 16.0f - 3.0f;
  write_exr(file, image);
  expect_dump(file, 7, 5, [&](int x, int y) {
    return std::vector<double>(&image.at(x, y), &image.at(x, y) + 4);
  }, 0.0);
}

TEST(ImageIo, IdiffFindsOurPngEqualToOiiotoolsConversionOfOurExr) {
  ASSERT_TRUE(oiio_tools_installed()) << kInstallTools;
  fs::path dir = fresh_dir("oiio_idiff");
  ImageF image(7, 5, 3);
  // (k + 0.25) / 255 and (k + 0.75) / 255 for k in -20..275: clamped at both
  // ends, rounded both ways, never a tie.
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const float fraction = i % 2 == 0 ? 0.25f : 0.75f;
    image.pixels[i] = (static_cast<float>((i * 41) % 296) - 20.0f + fraction) / 255.0f;
  }
  write_image(dir / "ours.png", image);
  write_image(dir / "ours.exr", image);
  ToolRun convert =
      run_tool(std::string(kOiiotool) + " " + quoted(dir / "ours.exr") + " -d uint8 -o " + quoted(dir / "theirs.png"));
  ASSERT_EQ(convert.status, 0) << convert.output;
  ToolRun diff = run_tool(std::string(kIdiff) + " " + quoted(dir / "ours.png") + " " + quoted(dir / "theirs.png"));
  EXPECT_EQ(diff.status, 0) << diff.output;
}

// A length field that runs past the end of the file is refused before a
// decoder allocates what it says (image/length_fields.h): the fuzzer's finds,
// a PNG whose IDAT says 1.39 GB and an EXR whose attribute says 1.6 GB.
TEST(ImageIo, LengthFieldsPastTheEndOfTheFileAreRefused) {
  const fs::path corpus = fs::path(SHEEN_SOURCE_DIR) / "tests/fuzz/corpus/image";
  for (const char* name : {"regress_png_idat_length_1390mb.png", "regress_exr_opaque_attribute_1600mb.exr"}) {
    try {
      read_image(corpus / name);
      FAIL() << name << " was read";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::input) << e.what();
      const std::string message = e.what();
      EXPECT_NE(message.find(": cannot read image: truncated: "), std::string::npos) << message;
    }
  }
}

}  // namespace
}  // namespace sheen
