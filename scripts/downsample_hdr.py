#!/usr/bin/env python3
"""Box-filter a Radiance .hdr (RGBE, new-style RLE or flat) by an integer factor and write it
flat (uncompressed RGBE), so a small copy of a shared map can live in the repository.
Averages in linear float, so the map's energy is kept. Usage: downsample_hdr.py IN OUT FACTOR"""
import math
import sys


def read_header(data):
    pos = 0
    while True:
        end = data.index(b"\n", pos)
        line = data[pos:end]
        pos = end + 1
        if line.startswith(b"-Y"):
            _, h, _, w = line.split()
            return int(w), int(h), pos


def read_scanline(data, pos, width):
    if data[pos] == 2 and data[pos + 1] == 2 and (data[pos + 2] << 8 | data[pos + 3]) == width:
        pos += 4
        channels = []
        for _ in range(4):
            out = bytearray()
            while len(out) < width:
                count = data[pos]
                pos += 1
                if count > 128:
                    out += bytes([data[pos]]) * (count - 128)
                    pos += 1
                else:
                    out += data[pos:pos + count]
                    pos += count
            channels.append(out)
        return [tuple(c[x] for c in channels) for x in range(width)], pos
    return [tuple(data[pos + 4 * x:pos + 4 * x + 4]) for x in range(width)], pos + 4 * width


def to_float(rgbe):
    r, g, b, e = rgbe
    if e == 0:
        return (0.0, 0.0, 0.0)
    f = math.ldexp(1.0, e - 136)
    return ((r + 0.5) * f, (g + 0.5) * f, (b + 0.5) * f)


def to_rgbe(rgb):
    v = max(rgb)
    if v < 1e-32:
        return bytes(4)
    m, e = math.frexp(v)
    scale = m * 256.0 / v
    return bytes([min(255, int(c * scale)) for c in rgb] + [e + 128])


def main():
    src, dst, factor = sys.argv[1], sys.argv[2], int(sys.argv[3])
    data = open(src, "rb").read()
    width, height, pos = read_header(data)
    rows = []
    for _ in range(height):
        line, pos = read_scanline(data, pos, width)
        rows.append([to_float(p) for p in line])
    w, h = width // factor, height // factor
    out = bytearray(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n" % (h, w))
    for y in range(h):
        for x in range(w):
            acc = [0.0, 0.0, 0.0]
            for dy in range(factor):
                for dx in range(factor):
                    p = rows[y * factor + dy][x * factor + dx]
                    acc = [a + c for a, c in zip(acc, p)]
            out += to_rgbe([a / factor ** 2 for a in acc])
    open(dst, "wb").write(out)


if __name__ == "__main__":
    main()
