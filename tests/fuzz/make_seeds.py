#!/usr/bin/env python3
"""Writes the seed corpora of the fuzzers (tests/fuzz/corpus/TARGET/): tiny
inputs made here, one per feature each reader or parser has, so that a short
run starts from every path. Run from anywhere; the files are committed, so
this runs only when a seed is added. Scene seeds are copies of scenes/.

regress_* seeds are inputs that broke a promise (docs/reliability.md,
"How each promise is tested"), kept so that every ctest run replays them;
regress_exr_opaque_attribute_1600mb.exr and regress_png_idat_length_1390mb.png
are the fuzzer's own finds, committed as they came."""
import os
import shutil
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = os.path.join(HERE, "..", "..", "scenes")


def write(target, name, data):
    folder = os.path.join(HERE, "corpus", target)
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


# --- PNG (ISO/IEC 15948): signature, IHDR, [PLTE], IDAT, IEND ---
def png_chunk(kind, body):
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))


def png(width, height, bit_depth, colour_type, rows, palette=b"", interlace=0):
    ihdr = struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, interlace)
    raw = b"".join(b"\x00" + row for row in rows)  # filter type 0 on every row
    out = b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", ihdr)
    if palette:
        out += png_chunk(b"PLTE", palette)
    return out + png_chunk(b"IDAT", zlib.compress(raw)) + png_chunk(b"IEND", b"")


# --- TGA (Truevision TGA 2.0): 18-byte header, [colour map], pixels ---
def tga(image_type, width, height, bpp, pixels, descriptor=0, cmap=b"", cmap_len=0, cmap_bits=0):
    header = struct.pack("<BBBHHBHHHHBB", 0, 1 if cmap else 0, image_type, 0, cmap_len, cmap_bits,
                         0, 0, width, height, bpp, descriptor)
    return header + cmap + pixels


# --- OpenEXR (openexr.com "OpenEXR file layout"): scan lines ---
def exr_attr(name, kind, value):
    return name.encode() + b"\0" + kind.encode() + b"\0" + struct.pack("<i", len(value)) + value


def exr_zip(data):
    """OpenEXR's ZIP(S) block: bytes split even/odd, delta-predicted, zlib."""
    tmp = bytearray(data[0::2] + data[1::2])
    for i in range(len(tmp) - 1, 0, -1):
        tmp[i] = (tmp[i] - tmp[i - 1] + 128) & 0xFF
    packed = zlib.compress(bytes(tmp))
    return packed if len(packed) < len(data) else data


def exr(width, height, channels, pixel_type, value, compression=0):
    """channels: names; pixel_type 1 half, 2 float; every sample `value`.
    compression 0 (none, one line a block) or 2 (ZIPS, one line a block)."""
    chlist = b"".join(c.encode() + b"\0" + struct.pack("<iB3xii", pixel_type, 0, 1, 1) for c in sorted(channels))
    box = struct.pack("<iiii", 0, 0, width - 1, height - 1)
    header = (b"\x76\x2f\x31\x01" + struct.pack("<I", 2)
              + exr_attr("channels", "chlist", chlist + b"\0")
              + exr_attr("compression", "compression", bytes([compression]))
              + exr_attr("dataWindow", "box2i", box) + exr_attr("displayWindow", "box2i", box)
              + exr_attr("lineOrder", "lineOrder", b"\0")
              + exr_attr("pixelAspectRatio", "float", struct.pack("<f", 1.0))
              + exr_attr("screenWindowCenter", "v2f", struct.pack("<ff", 0, 0))
              + exr_attr("screenWindowWidth", "float", struct.pack("<f", 1.0)) + b"\0")
    sample = struct.pack("<e", value) if pixel_type == 1 else struct.pack("<f", value)
    line = sample * (width * len(channels))
    blocks = []
    for y in range(height):
        data = exr_zip(line) if compression == 2 else line
        blocks.append(struct.pack("<ii", y, len(data)) + data)
    offset = len(header) + 8 * height
    table = b""
    for block in blocks:
        table += struct.pack("<Q", offset)
        offset += len(block)
    return header + table + b"".join(blocks)


def image_seeds():
    write("image", "rgb_1x1.png", png(1, 1, 8, 2, [b"\xff\x80\x00"]))
    write("image", "rgba_2x2.png", png(2, 2, 8, 6, [b"\xff\x00\x00\xff\x00\xff\x00\x80"] * 2))
    write("image", "grey_3x1.png", png(3, 1, 8, 0, [b"\x00\x80\xff"]))
    write("image", "grey_alpha_16bit_1x1.png", png(1, 1, 16, 4, [b"\x12\x34\xff\xff"]))
    write("image", "palette_2x2.png", png(2, 2, 4, 3, [b"\x01", b"\x10"], palette=b"\xff\x00\x00\x00\x00\xff"))
    write("image", "interlaced_3x3.png", png(3, 3, 8, 0, [b"\x10\x20\x30"] * 3, interlace=1))
    write("image", "truecolour_2x2.tga", tga(2, 2, 2, 24, b"\x00\x00\xff" * 4))
    write("image", "rle_top_left_2x2.tga", tga(10, 2, 2, 32, b"\x83\xff\x00\x00\xff", descriptor=0x28))
    write("image", "colour_mapped_2x1.tga",
          tga(1, 2, 1, 8, b"\x00\x01", cmap=b"\x00\x00\xff\x00\xff\x00", cmap_len=2, cmap_bits=24))
    write("image", "grey_2x2.tga", tga(3, 2, 2, 8, b"\x00\x55\xaa\xff"))
    write("image", "half_rgb_1x1.exr", exr(1, 1, "RGB", 1, 0.5))
    write("image", "float_y_2x2.exr", exr(2, 2, "Y", 2, 0.25))
    write("image", "zips_half_rgba_8x2.exr", exr(8, 2, "RGBA", 1, 1.0, compression=2))
    # 23 bytes whose header says 20000 x 20000 x 4: stb allocated 1.6 GB (tga_data.h).
    write("image", "regress_tga_header_20000x20000.tga", tga(10, 20000, 20000, 32, b"\xff\x00\x00\x00\xff"))


def scene_seeds():
    os.makedirs(os.path.join(HERE, "corpus", "scene_file"), exist_ok=True)
    for rel in ["tasks/00_red.json", "tasks/04_specular.json", "grading/02_diffuse_jade_rotated.json"]:
        shutil.copy(os.path.join(SCENES, rel), os.path.join(HERE, "corpus", "scene_file", os.path.basename(rel)))
    write("scene_file", "comments_and_overrides.json",
          '// a scene with comments\n{ /* block */ "image": {"width": 8, "height": 6},\n'
          '  "light": {"color": "Red"} }\n'
          '\0image.msaa_samples=4\0light.color="Blue"\0tolerance.threshold=0.5\0camera=null')
    write("scene_file", "empty_object.json", "{}")
    write("scene_file", "regress_override_not_utf8.json", b"{}\0camera=a\x93b")  # not UTF-8: exit 70


def leniency_seeds():
    write("leniency", "written_varying.txt",
          "varying vec3 normal;\nvoid main()\n{\n  normal = normalize(normal); // renormalise\n"
          "  gl_FragColor = vec4(normal, 1.0);\n}\n")
    write("leniency", "versioned_comments.txt",
          "/* header */\n#version 110\nuniform sampler2D tex; varying vec2 uv;\n"
          "void main(void) { gl_FragColor = texture2D(tex, uv); }\n")
    write("leniency", "conversions_with_log.txt",
          "varying vec4 colour;\nvoid main() {\n  vec3 c = colour;\n  float f; f = c;\n"
          "  gl_FragColor = vec4(c * f, 1.0);\n}\n"
          "\0attribute vec4 position;\nvoid main() { gl_Position = position; }\n"
          "\x000:3(12): error: value of type vec4 cannot be assigned to variable of type vec3\n"
          "0:4(15): error: value of type vec3 cannot be assigned to variable of type float\n")
    write("leniency", "initializer_log_vertex.txt",
          "void main() { gl_FragColor = vec4(1.0); }\n"
          "\0varying vec3 n;\nvoid main() {\n  vec3 p = gl_Vertex; n = vec3(1.0);\n"
          "  gl_Position = ftransform();\n}\n"
          "\x000:3(12): error: initializer of type vec4 cannot be assigned to variable of type vec3\n")


def leniency_regressions():
    # A written varying, 30000 spaces, its assignment: std::regex recursion
    # overflows the stack (issue 14, class 7).
    write("leniency", "regress_written_varying_30000_spaces.txt",
          "varying vec3 n;\nvoid main()\n{\n  n" + " " * 30000 + "= vec3(1.0);\n  gl_FragColor = vec4(n, 1.0);\n}\n")


def diff_seeds():
    q = "\x03\x02\x02" + "ABCDEFGHIJKL"
    r = "\x03\x02\x02" + "ABCDEFGHIJKM"
    scene = '{"tolerance": {"threshold": 0.01, "position_deviation": 1, "allowed_failing_percent": 5}}'
    def seed(name, *args):
        write("diff_command", name, "\n".join([q, r, scene, *args]))
    seed("exr_json.txt", "q.exr", "r.exr", "--json")
    seed("png_scene.txt", "q.png", "r.png", "--scene", "s.json", "--threads", "2")
    seed("mask_diff.txt", "q.exr", "r.png", "--mask", "m.png", "--diff", "d.exr", "--deviation", "2")
    seed("tolerances.txt", "q.png", "r.exr", "--threshold8", "3", "--allow-percent", "50", "--hard-cap", "0.5",
         "--warn-threshold", "0.2", "--warn-percent", "10")
    write("diff_command", "envelope.txt",
          "\n".join(["\x04\x04\x00" + "\x10\x20\xf8\x40", "\x04\x04\x00" + "\x11\x22\xf9\x44", scene,
                     "q.exr", "r.exr", "--envelope", "q.png", "--threshold", "0.001"]))
    write("diff_command", "size_mismatch.txt", "\n".join(["\x01\x01\x02", "\x02\x01\x02", "", "q.png", "r.png"]))
    # allowed_failing_percent 1e300: percent% of the pixels overflowed int64.
    write("diff_command", "regress_scene_percent_1e300.txt",
          "\n".join(["\x03\x02\x02ABCDEF", "\x03\x02\x02ABCDEG", '{"tolerance": {"allowed_failing_percent": 1e300}}',
                     "q.exr", "r.exr", "--scene", "s.json"]))


if __name__ == "__main__":
    image_seeds()
    scene_seeds()
    leniency_seeds()
    leniency_regressions()
    diff_seeds()
