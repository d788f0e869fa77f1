#!/usr/bin/python3
"""Conditioning of the reference's ray/ellipsoid quadratic for far-range frame cameras:
exact-arithmetic root (Fractions + 50-digit Decimal) vs the reference and vs the double formula."""
import os
SHARED = os.environ.get("SWATH_SHARED_DIR", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared"))
import numpy as np
from fractions import Fraction as F
from decimal import Decimal, getcontext
import proto_geom as pg
import proto_state as ps

getcontext().prec = 50


def dec(x):
    return Decimal(x.numerator) / Decimal(x.denominator)


def exact_int(a, b, c, d):
    a, b = F(a), F(b)
    c = [F(x) for x in c]
    d = [F(x) for x in d]
    k = a * a / (b * b)
    A = d[0] ** 2 + d[1] ** 2 + k * d[2] ** 2
    B = 2 * (d[0] * c[0] + d[1] * c[1] + k * d[2] * c[2])
    C = c[0] ** 2 + c[1] ** 2 + k * c[2] ** 2 - a * a
    D = max(B * B - 4 * A * C, F(0))
    s = (-dec(B) - dec(D).sqrt()) / (2 * dec(A))
    return np.array([float(dec(c[i]) + s * dec(d[i])) for i in range(3)])


for name in ["galileossi_isd.json", "cassiniiss_isd.json", "messmdis_isd.json"]:
    isd, ref = ps.load(name)
    R = ref["results"][isd["name_model"]]
    cam = pg.Frame(R["model_state"])
    h0 = [h for h in R["heights"] if h["height"] == 0][0]
    mr = md = 0.0
    for (l, s), G in zip(R["image_points"], h0["imageToGround_xyz"]):
        P = exact_int(cam.a, cam.b, cam.C, cam.look(l, s))
        mr = max(mr, np.linalg.norm(P - np.array(G)))
        md = max(md, np.linalg.norm(P - cam.image_to_ground(l, s, 0.0)))
    print("%-22s range %.3g km: exact root vs reference max %.2e m, vs double formula %.2e m" % (
        name, np.linalg.norm(cam.C) / 1e3, mr, md))
