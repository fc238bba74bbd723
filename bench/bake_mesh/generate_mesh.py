#!/usr/bin/env python3
"""Writes a 1000 x 1000 grid (1,000,000 vertices, 1,996,002 triangles) as OBJ: a wavy height
field with positions, uvs and unit normals, six decimals like most exporters, and
`f a/a/a b/b/b c/c/c` faces. Usage: generate_mesh.py OUT.obj [N]"""
import math
import sys

out = sys.argv[1]
n = int(sys.argv[2]) if len(sys.argv) > 2 else 1000
with open(out, "w") as f:
    f.write(f"# cxform-bake benchmark: {n}x{n} grid\no grid\n")
    rows = []
    for j in range(n):
        y0 = j / (n - 1)
        for i in range(n):
            x0 = i / (n - 1)
            z = 0.1 * math.sin(6.0 * x0) * math.cos(4.0 * y0)
            rows.append(f"v {x0 * 10 - 5:.6f} {z:.6f} {y0 * 10 - 5:.6f}\n")
        f.write("".join(rows)); rows.clear()
    for j in range(n):
        for i in range(n):
            rows.append(f"vt {i / (n - 1):.6f} {j / (n - 1):.6f}\n")
        f.write("".join(rows)); rows.clear()
    for j in range(n):
        y0 = j / (n - 1)
        for i in range(n):
            x0 = i / (n - 1)
            dx = 0.1 * 6.0 * math.cos(6.0 * x0) * math.cos(4.0 * y0) / 10
            dy = -0.1 * 4.0 * math.sin(6.0 * x0) * math.sin(4.0 * y0) / 10
            l = math.sqrt(dx * dx + 1 + dy * dy)
            rows.append(f"vn {-dx / l:.6f} {1 / l:.6f} {-dy / l:.6f}\n")
        f.write("".join(rows)); rows.clear()
    for j in range(n - 1):
        for i in range(n - 1):
            a = j * n + i + 1
            b, c, d = a + 1, a + n + 1, a + n
            rows.append(f"f {a}/{a}/{a} {b}/{b}/{b} {c}/{c}/{c}\nf {a}/{a}/{a} {c}/{c}/{c} {d}/{d}/{d}\n")
        f.write("".join(rows)); rows.clear()
