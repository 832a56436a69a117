#!/usr/bin/python3
"""Writes the fixtures of tests/formats/picture_test.cpp into this folder (README.md says what
each is). Run from anywhere with Debian's python3 (python3-pil for the JPEGs):

    /usr/bin/python3 tests/data/pictures/make_pictures.py

The PNGs come from the small writer below, not from PIL, so that every colour type, bit depth,
filter and Adam7 pass is what the file says it is; their pixels follow the formulas that the
test computes again (sample, palette_entry, palette_alpha, palette_index). The JPEGs are PIL's
(libjpeg-turbo), with a few markers spliced in or out by hand.
"""

import io
import os
import struct
import zlib

from PIL import Image

HERE = os.path.dirname(os.path.abspath(__file__))
W, H = 7, 5  # 7 × 5: every Adam7 pass holds pixels, and rows of 1, 2 and 4 bits end mid-byte


# --- the formulas (picture_test.cpp has the same) ------------------------------------------------

def sample(x, y, c, depth):
    """Channel c (0 grey or R, 1 G or grey's alpha, 2 B, 3 alpha) of pixel (x, y), 0..2^depth-1."""
    return (x * 12345 + y * 23457 + c * 3457 + 1) % (1 << depth)


def palette_size(depth):
    return 200 if depth == 8 else 1 << depth


def palette_index(x, y, depth):
    return (x * 3 + y * 5 + 1) % palette_size(depth)


def palette_entry(i):
    return ((i * 53 + 17) % 256, (i * 101 + 3) % 256, (i * 29 + 200) % 256)


def palette_trns_count(depth):
    """Fewer tRNS entries than palette entries: the last index (and more for 8 bits) is opaque."""
    return 150 if depth == 8 else palette_size(depth) - 1


def palette_alpha(i):
    return (i * 67 + 5) % 256


# --- a PNG writer ---------------------------------------------------------------------------------

def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def pack_row(values, depth):
    """Samples of one row, packed MSB first (depth < 8), as bytes, or big-endian 16-bit."""
    if depth == 16:
        return b"".join(struct.pack(">H", v) for v in values)
    if depth == 8:
        return bytes(values)
    out, acc, bits = bytearray(), 0, 0
    for v in values:
        acc = (acc << depth) | v
        bits += depth
        if bits == 8:
            out.append(acc)
            acc, bits = 0, 0
    if bits:
        out.append(acc << (8 - bits))
    return bytes(out)


def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    return b if pb <= pc else c


def filter_row(kind, row, prev, bpp):
    """PNG filter `kind` (0 None, 1 Sub, 2 Up, 3 Average, 4 Paeth) of `row` over `prev`."""
    out = bytearray([kind])
    for i, v in enumerate(row):
        a = row[i - bpp] if i >= bpp else 0
        b = prev[i] if prev is not None else 0
        c = prev[i - bpp] if prev is not None and i >= bpp else 0
        pred = [0, a, b, (a + b) // 2, paeth(a, b, c)][kind]
        out.append((v - pred) % 256)
    return bytes(out)


ADAM7 = [(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4), (1, 0, 2, 2),
         (0, 1, 1, 2)]  # (x0, y0, dx, dy) of the seven passes


def image_data(pixels, depth, channels, interlaced):
    """The filtered scanlines of `pixels` (rows of per-pixel sample lists); filters cycle by row."""
    W, H = len(pixels[0]), len(pixels)
    bpp = max(1, channels * depth // 8)
    passes = ADAM7 if interlaced else [(0, 0, 1, 1)]
    raw, row_count = bytearray(), 0
    for x0, y0, dx, dy in passes:
        xs = range(x0, W, dx)
        if not xs:
            continue
        prev = None
        for y in range(y0, H, dy):
            row = pack_row([s for x in xs for s in pixels[y][x]], depth)
            raw += filter_row(row_count % 5, row, prev, bpp)
            prev = row
            row_count += 1
    return zlib.compress(bytes(raw), 9)


def write_png(name, colour_type, depth, pixels, plte=None, trns=None, interlaced=False):
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[colour_type]
    out = b"\x89PNG\r\n\x1a\n"
    size = (len(pixels[0]), len(pixels))
    out += chunk(b"IHDR", struct.pack(">IIBBBBB", *size, depth, colour_type, 0, 0, int(interlaced)))
    if plte is not None:
        out += chunk(b"PLTE", b"".join(bytes(e) for e in plte))
    if trns is not None:
        out += chunk(b"tRNS", trns)
    out += chunk(b"IDAT", image_data(pixels, depth, channels, interlaced))
    out += chunk(b"IEND", b"")
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(out)


def gradient(channels, depth):
    return [[[sample(x, y, c, depth) for c in range(channels)] for x in range(W)] for y in range(H)]


def write_pngs():
    for depth in (1, 2, 4, 8, 16):
        write_png(f"grey{depth}.png", 0, depth, gradient(1, depth))
    for depth in (8, 16):
        write_png(f"grey_alpha{depth}.png", 4, depth, gradient(2, depth))
        write_png(f"rgb{depth}.png", 2, depth, gradient(3, depth))
        write_png(f"rgba{depth}.png", 6, depth, gradient(4, depth))
    for depth in (1, 2, 4, 8):
        indices = [[[palette_index(x, y, depth)] for x in range(W)] for y in range(H)]
        plte = [palette_entry(i) for i in range(palette_size(depth))]
        trns = bytes(palette_alpha(i) for i in range(palette_trns_count(depth)))
        write_png(f"palette{depth}.png", 3, depth, indices, plte)
        write_png(f"palette{depth}_trns.png", 3, depth, indices, plte, trns)
    # tRNS of grey and RGB: the colour of pixel (3, 2) is the transparent one.
    for depth in (2, 8, 16):
        key = sample(3, 2, 0, depth)
        write_png(f"grey{depth}_trns.png", 0, depth, gradient(1, depth),
                  trns=struct.pack(">H", key))
    for depth in (8, 16):
        key = [sample(3, 2, c, depth) for c in range(3)]
        write_png(f"rgb{depth}_trns.png", 2, depth, gradient(3, depth),
                  trns=struct.pack(">HHH", *key))
    # Adam7: the same pictures interlaced.
    write_png("grey1_adam7.png", 0, 1, gradient(1, 1), interlaced=True)
    write_png("grey16_adam7.png", 0, 16, gradient(1, 16), interlaced=True)
    write_png("grey_alpha8_adam7.png", 4, 8, gradient(2, 8), interlaced=True)
    write_png("rgb8_adam7.png", 2, 8, gradient(3, 8), interlaced=True)
    write_png("rgba16_adam7.png", 6, 16, gradient(4, 16), interlaced=True)
    indices = [[[palette_index(x, y, 4)] for x in range(W)] for y in range(H)]
    write_png("palette4_trns_adam7.png", 3, 4, indices, [palette_entry(i) for i in range(16)],
              bytes(palette_alpha(i) for i in range(palette_trns_count(4))), interlaced=True)
    # 1 × 1 (the reader takes it; the tracer refuses it).
    write_png("one_pixel.png", 2, 8, [[[200, 100, 50]]])
    # Refused: 2-bit indices up to 3 into a palette of 2 entries.
    indices = [[[palette_index(x, y, 2)] for x in range(W)] for y in range(H)]
    write_png("palette_index_past_end.png", 3, 2, indices, [(0, 0, 0), (255, 255, 255)])


# --- JPEGs ----------------------------------------------------------------------------------------

def smooth(x, y, c):
    """A smooth 16 × 16 gradient, 0..255, that JPEG keeps within a few levels."""
    return [40 + 8 * x + 4 * y, 200 - 6 * x + 2 * y, 60 + 3 * x + 7 * y, 30 + 5 * x + 5 * y][c]


def cmyk_ink(x, y, c):
    """Ink (0 none, 255 full) of C, M, Y, K at (x, y) of the 16 × 16 CMYK pictures."""
    return [20 + 8 * x, 180 - 5 * y, 40 + 4 * x + 4 * y, 30 + 3 * x][c]


QUADRANTS = [[(230, 30, 30), (30, 200, 40), (40, 50, 220)],
             [(240, 230, 40), (30, 210, 220), (120, 40, 160)]]  # 3 × 2 blocks of 8 × 8


def save_jpeg(name, image, **options):
    buffer = io.BytesIO()
    image.save(buffer, "JPEG", **options)
    data = buffer.getvalue()
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)
    return data


def without_marker(data, marker):
    """`data` with its first segment of marker `marker` (0xEE: APP14 "Adobe") left out."""
    at = 2
    while at + 4 <= len(data) and data[at] == 0xFF:
        length = struct.unpack(">H", data[at + 2:at + 4])[0]
        if data[at + 1] == marker:
            return data[:at] + data[at + 2 + length:]
        at += 2 + length
    raise ValueError("no such marker")


def write_jpegs():
    grey = Image.new("L", (16, 16))
    grey.putdata([smooth(x, y, 0) for y in range(16) for x in range(16)])
    save_jpeg("gradient_grey.jpg", grey, quality=95)

    colour = Image.new("RGB", (16, 16))
    colour.putdata([tuple(smooth(x, y, c) for c in range(3)) for y in range(16) for x in range(16)])
    save_jpeg("gradient_colour.jpg", colour, quality=95, subsampling=0)
    save_jpeg("gradient_progressive.jpg", colour, quality=95, subsampling=2, progressive=True)

    # PIL writes CMYK as Adobe does (an APP14 "Adobe" marker, samples stored inverted: 255 − ink).
    cmyk = Image.new("CMYK", (16, 16))
    cmyk.putdata([tuple(cmyk_ink(x, y, c) for c in range(4)) for y in range(16) for x in range(16)])
    save_jpeg("gradient_cmyk_adobe.jpg", cmyk, quality=95)
    # A plain CMYK JPEG (no APP14, ink stored as is): PIL's inversion undone before it writes,
    # then its APP14 marker left out.
    inverted = Image.new("CMYK", (16, 16))
    inverted.putdata([tuple(255 - cmyk_ink(x, y, c) for c in range(4))
                      for y in range(16) for x in range(16)])
    buffer = io.BytesIO()
    inverted.save(buffer, "JPEG", quality=95)
    with open(os.path.join(HERE, "gradient_cmyk_plain.jpg"), "wb") as f:
        f.write(without_marker(buffer.getvalue(), 0xEE))

    quadrants = Image.new("RGB", (24, 16))
    quadrants.putdata([QUADRANTS[y // 8][x // 8] for y in range(16) for x in range(24)])
    save_jpeg("quadrants.jpg", quadrants, quality=95, subsampling=0)
    save_jpeg("one_pixel.jpg", Image.new("RGB", (1, 1), (200, 100, 50)), quality=95)

    exif = Image.Exif()
    exif[0x0112] = 6  # PIL writes the TIFF header little-endian ("II")
    save_jpeg("quadrants_exif6.jpg", quadrants, quality=95, subsampling=0, exif=exif.tobytes())


if __name__ == "__main__":
    write_pngs()
    write_jpegs()
