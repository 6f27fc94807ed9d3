// OpenEXR through the C++ scan-line API (Imf::InputFile / Imf::OutputFile).
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <exception>
#include <mutex>
#include <string>
#include <vector>

#include <IexBaseExc.h>
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>

#include "image/image_io.h"
#include "image/image_io_detail.h"
#include "image/length_fields.h"
#include "util/input_limits.h"
#include "util/error.h"

namespace sheen {
namespace {

// An Imf::OStream into memory. OpenEXR seeks back to fill in the line offset
// table, so a write may land before the end.
class MemoryStream : public Imf::OStream {
 public:
  explicit MemoryStream(image_detail::Bytes& out) : Imf::OStream("memory"), out_(out) {}
  void write(const char c[], int n) override {
    const size_t end = static_cast<size_t>(pos_) + static_cast<size_t>(n);
    out_.resize(std::max(out_.size(), end));
    std::memcpy(out_.data() + pos_, c, static_cast<size_t>(n));
    pos_ = end;
  }
  uint64_t tellp() override { return pos_; }
  void seekp(uint64_t pos) override { pos_ = pos; }

 private:
  image_detail::Bytes& out_;
  uint64_t pos_ = 0;
};

// An Imf::IStream over a file's bytes read by read_image_file, so that the
// file is read once, within its size cap, and never by OpenEXR's ifstream.
class MemoryInStream : public Imf::IStream {
 public:
  // `name` is the file's, for OpenEXR's messages.
  MemoryInStream(const char* name, const std::string& bytes) : Imf::IStream(name), bytes_(bytes) {}
  // As Imf::IStream asks: throw if fewer than n bytes are left, return false
  // once the last byte is read.
  bool read(char c[], int n) override {
    if (n < 0 || static_cast<uint64_t>(n) > bytes_.size() - pos_) throw Iex::InputExc("early end of file");
    std::memcpy(c, bytes_.data() + pos_, static_cast<size_t>(n));
    pos_ += static_cast<uint64_t>(n);
    return pos_ < bytes_.size();
  }
  uint64_t tellg() override { return pos_; }
  void seekg(uint64_t pos) override { pos_ = std::min<uint64_t>(pos, bytes_.size()); }

 private:
  const std::string& bytes_;
  uint64_t pos_ = 0;
};

// OpenEXR checks these when it reads a header, before it allocates the line
// offset table or any line buffer (ImfHeader.h, setMaxImageSize): a guard
// against absurd headers (2^31 a side). At 4 x kMaxImageSide it leaves the
// usual too-large file to require_image_size, whose message names sheen's
// limits, and allocates at most a few MB before that check.
void limit_openexr_sizes() {
  constexpr int kOpenExrSideGuard = 4 * kMaxImageSide;
  static std::once_flag once;
  std::call_once(once, [] {
    Imf::Header::setMaxImageSize(kOpenExrSideGuard, kOpenExrSideGuard);
    Imf::Header::setMaxTileSize(kOpenExrSideGuard, kOpenExrSideGuard);
  });
}

// Channel names by channel count: 1 = Y, 2 = Y A, 3 = R G B, 4 = R G B A.
std::vector<std::string> channel_names(int channels) {
  switch (channels) {
    case 1: return {"Y"};
    case 2: return {"Y", "A"};
    case 3: return {"R", "G", "B"};
    default: return {"R", "G", "B", "A"};
  }
}

// R, G, B (+A) if the file has all three, else Y (+A); empty if neither.
std::vector<std::string> pick_channels(const Imf::ChannelList& list) {
  std::vector<std::string> names;
  if (list.findChannel("R") && list.findChannel("G") && list.findChannel("B")) {
    names = {"R", "G", "B"};
  } else if (list.findChannel("Y")) {
    names = {"Y"};
  } else {
    return names;
  }
  if (list.findChannel("A")) names.push_back("A");
  return names;
}

// One float slice per channel, interleaved into image.pixels; `window` is the
// file's data window, whose corner need not be (0, 0).
Imf::FrameBuffer interleaved_slices(const std::vector<std::string>& names, const ImageF& image,
                                    const Imath::Box2i& window) {
  const size_t x_stride = sizeof(float) * static_cast<size_t>(image.channels);
  const size_t y_stride = x_stride * static_cast<size_t>(image.width);
  Imf::FrameBuffer frame;
  for (size_t c = 0; c < names.size(); ++c) {
    frame.insert(names[c], Imf::Slice::Make(Imf::FLOAT, image.pixels.data() + c, window,
                                            x_stride, y_stride));
  }
  return frame;
}

ImageF read_exr_file(const std::filesystem::path& file, const std::string& bytes) {
  limit_openexr_sizes();
  if (auto overrun = image_detail::exr_attribute_overrun(reinterpret_cast<const unsigned char*>(bytes.data()),
                                                         bytes.size()))
    image_detail::throw_read_error(file, *overrun);
  MemoryInStream stream(file.c_str(), bytes);
  Imf::InputFile in(stream);
  const Imf::Header& header = in.header();
  const std::vector<std::string> names = pick_channels(header.channels());
  if (names.empty()) image_detail::throw_read_error(file, "no R, G, B or Y channels");
  for (const std::string& name : names) {
    const Imf::Channel* channel = header.channels().findChannel(name);
    if (channel->xSampling != 1 || channel->ySampling != 1) {
      image_detail::throw_read_error(file, "channel " + name + " is subsampled");
    }
  }
  // The image is the data window (the pixels the file holds).
  const Imath::Box2i window = header.dataWindow();
  image_detail::require_image_size(file, std::int64_t{window.max.x} - window.min.x + 1,
                                   std::int64_t{window.max.y} - window.min.y + 1);
  ImageF image(window.max.x - window.min.x + 1, window.max.y - window.min.y + 1,
               static_cast<int>(names.size()));
  in.setFrameBuffer(interleaved_slices(names, image, window));
  in.readPixels(window.min.y, window.max.y);
  return image;
}

}  // namespace

namespace image_detail {

ImageF read_exr(const std::filesystem::path& file) {
  const std::string bytes = read_image_file(file);
  try {
    return read_exr_file(file, bytes);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw_read_error(file, e.what());
  }
}

}  // namespace image_detail

void write_exr(const std::filesystem::path& file, const ImageF& image) {
  image_detail::require_writable(file, image);
  const std::vector<std::string> names = channel_names(image.channels);
  Imf::Header header(image.width, image.height);
  header.compression() = Imf::ZIP_COMPRESSION;
  for (const std::string& name : names) header.channels().insert(name, Imf::Channel(Imf::FLOAT));
  image_detail::Bytes bytes;
  try {
    MemoryStream stream(bytes);
    Imf::OutputFile out(stream, header);
    out.setFrameBuffer(interleaved_slices(names, image, header.dataWindow()));
    out.writePixels(image.height);
  } catch (const std::exception& e) {
    image_detail::throw_write_error(file, e.what());
  }
  image_detail::write_bytes_atomic(file, bytes);
}

}  // namespace sheen
