# Draws assets/quadlab.png (the window icon and the .desktop icon): a quadrotor seen from above,
# 64 x 64 RGBA, 4 x 4 supersampled. Run `python3 assets/make-icon.py` from the repository root.
import math, struct, zlib
N, S = 64, 4
def seg_dist(px, py, ax, ay, bx, by):
    dx, dy = bx-ax, by-ay
    t = max(0, min(1, ((px-ax)*dx+(py-ay)*dy)/(dx*dx+dy*dy)))
    return math.hypot(px-ax-t*dx, py-ay-t*dy)
rot = [(17,17),(47,17),(17,47),(47,47)]
def shade(x, y):
    # layers bottom to top: (rgb, alpha) if covered
    layers = []
    for (cx, cy) in rot:
        d = math.hypot(x-cx, y-cy)
        if d <= 13: layers.append(((86,180,233), 0.80))
        if 11.8 <= d <= 13: layers.append(((30,100,150), 1.0))
    for (a, b) in [((17,17),(47,47)), ((47,17),(17,47))]:
        if seg_dist(x, y, a[0], a[1], b[0], b[1]) <= 2.6: layers.append(((55,60,72), 1.0))
    for (cx, cy) in rot:
        if math.hypot(x-cx, y-cy) <= 3.0: layers.append(((55,60,72), 1.0))
    if math.hypot(x-32, y-32) <= 8.5: layers.append(((55,60,72), 1.0))
    if math.hypot(x-32, y-32) <= 4.5: layers.append(((230,159,0), 1.0))
    r = g = b = a = 0.0
    for (c, al) in layers:  # premultiplied "over"
        r = c[0]*al + r*(1-al); g = c[1]*al + g*(1-al); b = c[2]*al + b*(1-al); a = al + a*(1-al)
    return r, g, b, a
rows = []
for j in range(N):
    row = bytearray([0])
    for i in range(N):
        acc = [0.0]*4
        for sj in range(S):
            for si in range(S):
                p = shade(i + (si+0.5)/S, j + (sj+0.5)/S)
                for k in range(4): acc[k] += p[k]
        r, g, b, a = [v/(S*S) for v in acc]
        if a > 0: r, g, b = r/a, g/a, b/a
        row += bytes([round(r), round(g), round(b), round(a*255)])
    rows.append(bytes(row))
def chunk(t, d): return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t+d) & 0xffffffff)
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", N, N, 8, 6, 0, 0, 0)) \
    + chunk(b"IDAT", zlib.compress(b"".join(rows), 9)) + chunk(b"IEND", b"")
open("assets/quadlab.png", "wb").write(png)
