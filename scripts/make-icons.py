#!/usr/bin/env python3
"""Writes the web app manifest's PNG icons (assets/icons/), drawn from assets/favicon.svg's
shapes with nothing but the standard library (zlib + struct). Committed output; rerun only to
change the picture:  python3 scripts/make-icons.py

icon-192.png, icon-512.png: the kite on a rounded dark square (purpose "any").
maskable-512.png: full-bleed background, the kite inside the central 80 % safe zone.
"""
import os
import struct
import zlib

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "assets", "icons")
BG = (0x1B, 0x1B, 0x1B)
SS = 3  # supersampling per axis


def bezier(p0, p1, p2, p3, n=24):
    pts = []
    for i in range(n + 1):
        t = i / n
        u = 1 - t
        pts.append(tuple(u**3 * a + 3 * u * u * t * b + 3 * u * t * t * c + t**3 * d
                         for a, b, c, d in zip(p0, p1, p2, p3)))
    return pts


# The favicon's paths, in its 64x64 viewBox.
CANOPY = (bezier((8, 30), (14, 10), (50, 10), (56, 30)) + [(50, 32)]
          + bezier((50, 32), (44, 22), (20, 22), (14, 32)))
CELLS = [[(22, 23.5), (21, 29)], [(32, 21), (32, 27)], [(42, 23.5), (43, 29)]]
BRIDLE = [(11, 31), (32, 56), (53, 31)]
EIGHT = (bezier((20, 50), (12, 44), (12, 38), (20, 40)) + bezier((20, 40), (28, 42), (36, 50), (44, 52))
         + bezier((44, 52), (52, 54), (52, 46), (44, 44)) + bezier((44, 44), (36, 42), (28, 50), (20, 50)))

# (kind, points, width, colour), painted in order
SHAPES = [
    ("fill", CANOPY, 0, (0xF2, 0x9B, 0x1D)),
    ("line", CANOPY + [CANOPY[0]], 2.0, (0x7A, 0x3E, 0x00)),
    *[("line", c, 1.5, (0x7A, 0x3E, 0x00)) for c in CELLS],
    ("line", BRIDLE, 1.5, (0xCF, 0xD8, 0xE3)),
    ("line", EIGHT, 2.5, (0x37, 0xA3, 0xF0)),
]


def inside(poly, x, y):
    c = False
    j = len(poly) - 1
    for i in range(len(poly)):
        xi, yi = poly[i]
        xj, yj = poly[j]
        if (yi > y) != (yj > y) and x < (xj - xi) * (y - yi) / (yj - yi) + xi:
            c = not c
        j = i
    return c


def near(line, w, x, y):
    r2 = (w / 2) ** 2
    for (ax, ay), (bx, by) in zip(line, line[1:]):
        dx, dy = bx - ax, by - ay
        L = dx * dx + dy * dy
        t = 0 if L == 0 else max(0, min(1, ((x - ax) * dx + (y - ay) * dy) / L))
        px, py = ax + t * dx - x, ay + t * dy - y
        if px * px + py * py <= r2:
            return True
    return False


def render(size, maskable):
    # viewBox 64 -> pixels; the drawing's extent is about x 8..56, y 14..56, centred on (32, 35)
    inner = size * (0.72 if maskable else 0.84)
    scale = inner / 50.0
    ox, oy = size / 2 - 32 * scale, size / 2 - 35 * scale
    radius = 0 if maskable else size * 0.18
    acc = [[0.0, 0.0, 0.0, 0.0] for _ in range(size * size)]  # premultiplied rgb + alpha sums

    def bg_alpha(x, y):
        if radius == 0:
            return 1.0
        cx = min(max(x, radius), size - radius)
        cy = min(max(y, radius), size - radius)
        return 1.0 if (x - cx) ** 2 + (y - cy) ** 2 <= radius * radius else 0.0

    n = SS * SS
    for py in range(size):
        for px in range(size):
            a = acc[py * size + px]
            for sy in range(SS):
                for sx in range(SS):
                    x = px + (sx + 0.5) / SS
                    y = py + (sy + 0.5) / SS
                    if bg_alpha(x, y):
                        a[0] += BG[0]; a[1] += BG[1]; a[2] += BG[2]; a[3] += 1
    for kind, pts, w, col in SHAPES:
        spts = [(ox + X * scale, oy + Y * scale) for X, Y in pts]
        sw = w * scale
        x0 = int(max(0, min(p[0] for p in spts) - sw)); x1 = int(min(size - 1, max(p[0] for p in spts) + sw))
        y0 = int(max(0, min(p[1] for p in spts) - sw)); y1 = int(min(size - 1, max(p[1] for p in spts) + sw))
        for py in range(y0, y1 + 1):
            for px in range(x0, x1 + 1):
                hits = 0
                for sy in range(SS):
                    for sx in range(SS):
                        x = px + (sx + 0.5) / SS
                        y = py + (sy + 0.5) / SS
                        if (inside(spts, x, y) if kind == "fill" else near(spts, sw, x, y)):
                            hits += 1
                if hits:
                    a = acc[py * size + px]
                    f = hits / n
                    # paint over what is there (the shapes lie inside the background)
                    for k in range(3):
                        cur = a[k] / max(a[3], 1e-9)
                        a[k] = (cur * (1 - f) + col[k] * f) * a[3]
    rows = bytearray()
    for py in range(size):
        rows.append(0)
        for px in range(size):
            r, g, b, cov = acc[py * size + px]
            alpha = cov / n
            if cov:
                rows += bytes((round(r / cov), round(g / cov), round(b / cov), round(alpha * 255)))
            else:
                rows += b"\0\0\0\0"
    return png(size, size, bytes(rows))


def png(w, h, raw):
    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)
    ihdr = struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0)  # 8-bit RGBA
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")


def main():
    os.makedirs(OUT, exist_ok=True)
    for name, size, maskable in [("icon-192.png", 192, False), ("icon-512.png", 512, False),
                                 ("maskable-512.png", 512, True)]:
        data = render(size, maskable)
        with open(os.path.join(OUT, name), "wb") as f:
            f.write(data)
        print(f"{name}: {len(data)} bytes")


if __name__ == "__main__":
    main()
