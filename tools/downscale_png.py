#!/usr/bin/env python3
"""Halve an 8-bit RGB/RGBA PNG (2 x 2 box filter) for docs/figures, with the standard library only.

    tools/downscale_png.py IN.png OUT.png [--times N]
    tools/downscale_png.py --append OUT.png IN1.png IN2.png ...   (side by side, same height, then halved)

The figures of docs/ are `sonoservo sim` output; this makes them lighter for the repository
without a dependency (the build has no image tool in Python, and ImageMagick is not one of ours).
"""
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        sys.exit(f"{path}: not a PNG")
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = header
    if depth != 8 or colour not in (2, 6) or interlace:
        sys.exit(f"{path}: only 8-bit RGB or RGBA, non-interlaced PNGs")
    channels = 3 if colour == 2 else 4
    raw, stride = zlib.decompress(idat), width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up, corner = previous[i], previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
        rows.append([line[x * channels:x * channels + 3] for x in range(width)])
        previous = line
    return rows


def halve(rows):
    out = []
    for y in range(0, len(rows) - 1, 2):
        a, b = rows[y], rows[y + 1]
        out.append([bytes((a[x][c] + a[x + 1][c] + b[x][c] + b[x + 1][c] + 2) // 4 for c in range(3))
                    for x in range(0, len(a) - 1, 2)])
    return out


def write_png(path, rows):
    height, width = len(rows), len(rows[0])
    raw = b"".join(b"\x00" + b"".join(bytes(p) for p in row) for row in rows)  # filter 0 on every row

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)

    with open(path, "wb") as out:
        out.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) +
                  chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def main(argv):
    if len(argv) >= 3 and argv[0] == "--append":
        images = [read_png(p) for p in argv[2:]]
        if len({len(i) for i in images}) != 1:
            sys.exit("--append: the images must have the same height")
        rows = [sum((i[y] for i in images), []) for y in range(len(images[0]))]
        write_png(argv[1], halve(rows))
        return
    if len(argv) not in (2, 4) or (len(argv) == 4 and argv[2] != "--times"):
        sys.exit(__doc__)
    rows = read_png(argv[0])
    for _ in range(int(argv[3]) if len(argv) == 4 else 1):
        rows = halve(rows)
    write_png(argv[1], rows)


if __name__ == "__main__":
    main(sys.argv[1:])
