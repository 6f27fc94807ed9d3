// OpenEXR through the C++ scan-line API (Imf::InputFile / Imf::OutputFile).
#include <algorithm>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>

#include "image/image_io.h"
#include "image/image_io_detail.h"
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

ImageF read_exr_file(const std::filesystem::path& file) {
  Imf::InputFile in(file.c_str());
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
  ImageF image(window.max.x - window.min.x + 1, window.max.y - window.min.y + 1,
               static_cast<int>(names.size()));
  in.setFrameBuffer(interleaved_slices(names, image, window));
  in.readPixels(window.min.y, window.max.y);
  return image;
}

}  // namespace

namespace image_detail {

ImageF read_exr(const std::filesystem::path& file) {
  require_regular_file(file);
  try {
    return read_exr_file(file);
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
