#!/usr/bin/env python3
"""Generate data/scenes/ribcage_points.csv: a ribcage-like point set for the
polynomial patch of the complex-geometry benchmark (Scholz2015 Sec. 6.2, Fig. 8).

Model (patch frame, metres): the posterior-lateral thorax as a height field over
x in [-0.12, 0.12] (lateral), y in [0, 0.30] (cranio-caudal):
    z = H * sqrt(1 - (x/A)^2) * (1 - C * ((y - 0.15) / 0.15)^2)      (barrel)
      + RIB * sin(2 pi y / PITCH) * (1 - (x/A)^2)                    (rib ridges)
      + noise, uniform in [-NOISE, NOISE]   (deterministic LCG, seed 2015)
with H = 0.10, A = 0.16, C = 0.25, RIB = 1.5e-3, PITCH = 0.025, NOISE = 5e-4,
sampled on a 25 x 31 grid (775 points). A degree-4 least-squares polynomial smooths
the ribs away; the fit residual is printed by `sinew bench wrapping-complex`.
Usage: python3 make_ribcage_points.py > ribcage_points.csv
"""
import math

H, A, C, RIB, PITCH, NOISE = 0.10, 0.16, 0.25, 1.5e-3, 0.025, 5e-4
NX, NY = 25, 31


class Lcg:
    def __init__(self, seed):
        self.s = seed

    def uniform(self):
        self.s = (1103515245 * self.s + 12345) % (1 << 31)
        return self.s / float(1 << 31)


def main():
    rng = Lcg(2015)
    print("# x,y,z [m] ribcage-like height field; generator: make_ribcage_points.py")
    print("x,y,z")
    for j in range(NY):
        y = 0.30 * j / (NY - 1)
        for i in range(NX):
            x = -0.12 + 0.24 * i / (NX - 1)
            q = 1.0 - (x / A) ** 2
            z = H * math.sqrt(q) * (1.0 - C * ((y - 0.15) / 0.15) ** 2)
            z += RIB * math.sin(2.0 * math.pi * y / PITCH) * q
            z += NOISE * (2.0 * rng.uniform() - 1.0)
            print("%.6f,%.6f,%.6f" % (x, y, z))


if __name__ == "__main__":
    main()
