#!/usr/bin/python3
"""How much each construction convention matters (what goes wrong if swath deviates).
Compares the reference m_positions / m_quaternions with variants of proto_state."""
import os
SHARED = os.environ.get("SWATH_SHARED_DIR", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared"))
import numpy as np
import proto_state as ps
import proto_geom as pg


def lagrange_state(st, t, order):
    """ALE-style lagrangeInterpolate (window order/2 each side, clipped) on the raw ISD nodes."""
    T = st.t
    i = ps.interp_index(T, t)
    w = min(i + 1, len(T) - i - 1, order // 2)
    idx = range(i - w + 1, i + w + 1)
    p = np.zeros(3)
    for a in idx:
        L = 1.0
        for b in idx:
            if a != b:
                L *= (t - T[b]) / (T[a] - T[b])
        p += L * st.p[a]
    return p


def variant_positions(name, mode):
    isd, ref = ps.load(name)
    ms = ref["results"][isd["name_model"]]["model_state"]
    ip = ps.read_states(isd["instrument_position"])
    body = ps.read_orientations(isd["body_rotation"])
    n = max(25, len(ip.t))
    dt = (ip.t[-1] - ip.t[0]) / (n - 1)
    out = []
    for k in range(n):
        t = ip.t[0] + k * dt
        if mode == "hermite":
            p, v = ip.get_state(t)
        elif mode.startswith("lagrange"):
            p, v = lagrange_state(ip, t, int(mode[8:])), np.zeros(3)
        elif mode == "linear":
            i = ps.interp_index(ip.t, t)
            u = (t - ip.t[i]) / (ip.t[i + 1] - ip.t[i])
            p, v = ip.p[i] + u * (ip.p[i + 1] - ip.p[i]), np.zeros(3)
        p, v = body.rotate_state(t, p, v)
        out.append(p * 1000)
    return np.abs(np.array(out).ravel() - np.array(ms["m_positions"])).max()


for name in ["ctxLineScan.json", "ctx_isd.json", "toughLroNacLineScan.json"]:
    print(name, " ".join("%s: %.2e m" % (m, variant_positions(name, m))
                         for m in ["hermite", "lagrange4", "lagrange8", "linear"]))

# body rotation without the omega x r term -> velocity error
isd, ref = ps.load("ctx_isd.json")
ms = ref["results"][isd["name_model"]]["model_state"]
ip = ps.read_states(isd["instrument_position"])
body = ps.read_orientations(isd["body_rotation"])
t = ip.t[0]
p, v = ip.get_state(t)
R = ps.qmat(body.interpolate(t))
print("ctx velocity without omega x r term: %.3f m/s off" % np.abs(R @ v * 1000 - np.array(ms["m_velocities"][:3])).max())
