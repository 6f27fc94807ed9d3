#!/usr/bin/env python3
"""Writes the hostile images of tests/hostile/input_*.sh (generated, never
committed). Usage:
  hostile_images.py png W H FILE  a valid 8-bit grey PNG of W x H zeros
  hostile_images.py exr W H FILE  an EXR header claiming W x H (FLOAT R, G, B,
                                  ZIP), its line offset table and no pixels
"""
import struct
import sys
import zlib


def png_chunk(kind, data):
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))


def write_png(width, height, out):
    # One zero filter byte and `width` zero samples per row, compressed row by
    # row: 1.2 MB for 16384 x 16384, decodable in full.
    deflate = zlib.compressobj(1)
    row = bytes(width + 1)
    data = b"".join(deflate.compress(row) for _ in range(height)) + deflate.flush()
    out.write(b"\x89PNG\r\n\x1a\n")
    out.write(png_chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)))
    out.write(png_chunk(b"IDAT", data))
    out.write(png_chunk(b"IEND", b""))


def exr_attribute(name, kind, value):
    return name + b"\0" + kind + b"\0" + struct.pack("<i", len(value)) + value


def write_exr(width, height, out):
    # OpenEXR file layout: magic, version 2 (scan lines), attributes, an empty
    # name ending the header, then one offset per block of 16 lines (ZIP).
    channels = b"".join(c + b"\0" + struct.pack("<iB3xii", 2, 0, 1, 1) for c in (b"B", b"G", b"R")) + b"\0"
    window = struct.pack("<iiii", 0, 0, width - 1, height - 1)
    out.write(struct.pack("<ii", 20000630, 2))
    out.write(exr_attribute(b"channels", b"chlist", channels))
    out.write(exr_attribute(b"compression", b"compression", bytes([3])))
    out.write(exr_attribute(b"dataWindow", b"box2i", window))
    out.write(exr_attribute(b"displayWindow", b"box2i", window))
    out.write(exr_attribute(b"lineOrder", b"lineOrder", bytes([0])))
    out.write(exr_attribute(b"pixelAspectRatio", b"float", struct.pack("<f", 1.0)))
    out.write(exr_attribute(b"screenWindowCenter", b"v2f", struct.pack("<ff", 0.0, 0.0)))
    out.write(exr_attribute(b"screenWindowWidth", b"float", struct.pack("<f", 1.0)))
    out.write(b"\0")
    out.write(bytes(8 * ((height + 15) // 16)))


def main():
    kind, width, height, path = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
    with open(path, "wb") as out:
        {"png": write_png, "exr": write_exr}[kind](width, height, out)


main()
