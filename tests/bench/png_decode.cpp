// png_decode_bench FILE.png [RUNS=21] : decodes one PNG to 8-bit pixels
// with stb_image, libpng (its simplified API), libspng and sheen's common-PNG
// path (image/png_decode.h: libdeflate) in turn, RUNS times each,
// interleaved, from the same bytes in memory; prints each decoder's median
// wall and CPU (this thread's, which a loaded machine stretches much less)
// milliseconds, and says so if its pixels differ from stb's.
// The numbers behind harness/image's choice of decoder (docs/benchmarks.md).
#include <png.h>
#include <spng.h>
#include <stb_image.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <functional>
#include <string>
#include <vector>

#include "image/png_decode.h"

namespace {

using Pixels = std::vector<unsigned char>;

Pixels decode_stb(const std::string& bytes) {
  int w = 0, h = 0, n = 0;
  unsigned char* p = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()),
                                           static_cast<int>(bytes.size()), &w, &h, &n, 0);
  if (p == nullptr) return {};
  Pixels out(p, p + static_cast<std::size_t>(w) * h * n);
  stbi_image_free(p);
  return out;
}

Pixels decode_libpng(const std::string& bytes) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size())) return {};
  image.format = (image.format & PNG_FORMAT_FLAG_ALPHA) ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB;
  Pixels out(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.data(), 0, nullptr)) return {};
  return out;
}

Pixels decode_spng(const std::string& bytes) {
  spng_ctx* ctx = spng_ctx_new(0);
  spng_set_png_buffer(ctx, bytes.data(), bytes.size());
  spng_ihdr ihdr{};
  spng_get_ihdr(ctx, &ihdr);
  const bool alpha = ihdr.color_type == SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
  const int format = alpha ? SPNG_FMT_RGBA8 : SPNG_FMT_RGB8;
  std::size_t size = 0;
  Pixels out;
  if (spng_decoded_image_size(ctx, format, &size) == 0) {
    out.resize(size);
    if (spng_decode_image(ctx, out.data(), size, format, SPNG_DECODE_TRNS) != 0) out.clear();
  }
  spng_ctx_free(ctx);
  return out;
}

Pixels decode_sheen(const std::string& bytes) {
  const auto image =
      sheen::image_detail::decode_common_png(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size());
  return image ? Pixels(image->pixels.begin(), image->pixels.end()) : Pixels();
}

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: png_decode_bench FILE.png [RUNS]\n");
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 21;
  struct Decoder {
    const char* name;
    std::function<Pixels(const std::string&)> decode;
    std::vector<double> ms, cpu_ms;
  };
  std::vector<Decoder> decoders{{"stb_image", decode_stb, {}, {}}, {"libpng", decode_libpng, {}, {}},
                                {"libspng", decode_spng, {}, {}}, {"sheen", decode_sheen, {}, {}}};
  const Pixels expected = decode_stb(bytes);
  for (int r = 0; r < runs; ++r) {
    for (Decoder& d : decoders) {
      const double c0 = thread_cpu_ms();
      const auto t0 = std::chrono::steady_clock::now();
      const Pixels p = d.decode(bytes);
      const auto t1 = std::chrono::steady_clock::now();
      d.cpu_ms.push_back(thread_cpu_ms() - c0);
      d.ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      if (p != expected) std::printf("%s: pixels differ from stb_image's\n", d.name);
    }
  }
  for (const Decoder& d : decoders)
    std::printf("%-10s wall median %6.2f ms  min %6.2f ms  CPU median %6.2f ms\n", d.name, median(d.ms),
                *std::min_element(d.ms.begin(), d.ms.end()), median(d.cpu_ms));
  return 0;
}
