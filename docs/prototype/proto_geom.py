#!/usr/bin/python3
"""Prototype: frame and line-scan imageToGround / groundToImage with the reference's
conventions, verified against /work/shared/reference/sensors/<isd>.json.

usage: proto_geom.py [--refstate] ISD.json ...
  default: model state built from the raw ISD by proto_state.py
  --refstate: model state taken from the reference file's model_state
"""
import os
SHARED = os.environ.get("SWATH_SHARED_DIR", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared"))
import json
import math
import sys
import numpy as np

import proto_state as ps

# ----------------------------------------------------------------------------
# small utilities (own re-statements of the USGSCSM Utilities conventions)
# ----------------------------------------------------------------------------

def focal_from_pixel(line, sample, s_origin, l_origin, s_sum, l_sum, s_start, l_start, iS, iL):
    """computeDistortedFocalPlaneCoordinates: pixel -> distorted focal plane (mm)."""
    det_s = sample * s_sum + s_start
    det_l = line * l_sum + l_start
    m11, m12, m21, m22 = iL[1], iL[2], iS[1], iS[2]
    t1 = det_l - l_origin - iL[0]
    t2 = det_s - s_origin - iS[0]
    det = m11 * m22 - m12 * m21
    x = (m22 * t1 - m12 * t2) / det
    y = (-m21 * t1 + m11 * t2) / det
    return x, y


def pixel_from_focal(x, y, s_origin, l_origin, s_sum, l_sum, s_start, l_start, iS, iL):
    """computePixel: distorted focal plane (mm) -> (line, sample)."""
    cs = iS[0] + iS[1] * x + iS[2] * y
    cl = iL[0] + iL[1] * x + iL[2] * y
    return (cl + l_origin - l_start) / l_sum, (cs + s_origin - s_start) / s_sum


def lagrange(nt, vals, t0, dt, t, vlen, i_order):
    """USGSCSM lagrangeInterp on equally spaced nodes (vals flat, time-major)."""
    fndex = (t - t0) / dt
    index = int(fndex)              # truncation toward zero
    index = max(index, 0)
    index = min(index, nt - 2)
    if 3 <= index < nt - 4:
        order = 8
    elif 2 <= index < nt - 3:
        order = 6
    elif 1 <= index < nt - 2:
        order = 4
    else:
        order = 2
    order = min(order, i_order)
    tau = fndex - index
    # nodes index-order/2+1 .. index+order/2 ; weights = Lagrange basis on integer abscissae
    first = index - order // 2 + 1
    xs = [first + k - index for k in range(order)]  # relative abscissae
    out = np.zeros(vlen)
    for i in range(order):
        w = 1.0
        for j in range(order):
            if j != i:
                w *= (tau - xs[j]) / (xs[i] - xs[j])
        out += w * np.asarray(vals[(first + i) * vlen:(first + i + 1) * vlen])
    return out


def quat_matrix_xyzw(q):
    """calculateRotationMatrixFromQuaternions: q = (x, y, z, w), normalised first."""
    q = np.asarray(q, float)
    q = q / math.sqrt(float(np.dot(q, q)))
    x, y, z, w = q
    return np.array([[x * x - y * y - z * z + w * w, 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), -x * x + y * y - z * z + w * w, 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), -x * x - y * y + z * z + w * w]])


def intersect(a, b, h, c, d, frame):
    """losEllipsoidIntersect on the inflated ellipsoid (a+h, b+h) (QUIRKS S1).
    frame: always the (-B - sqrt)/2A root; line scan: the root of smaller |scale|."""
    ap, bp = a + h, b + h
    k = ap * ap / (bp * bp)
    A = d[0] ** 2 + d[1] ** 2 + k * d[2] ** 2
    B = 2.0 * (d[0] * c[0] + d[1] * c[1] + k * d[2] * c[2])
    C = c[0] ** 2 + c[1] ** 2 + k * c[2] ** 2 - ap * ap
    disc = max(B * B - 4.0 * A * C, 0.0)
    s = math.sqrt(disc)
    if frame:
        scale = (-B - s) / (2.0 * A)
    else:
        scale = -B - s
        s1 = -B + s
        if abs(s1) < abs(scale):
            scale = s1
        scale /= 2.0 * A
    return c + scale * d

# ----------------------------------------------------------------------------
# distortion (only the models of the ISDs verified here)
# ----------------------------------------------------------------------------

def transverse_f(x, y, cx, cy):
    f = np.array([1.0, x, y, x * x, x * y, y * y, x ** 3, x * x * y, x * y * y, y ** 3])
    return float(np.dot(cx, f)), float(np.dot(cy, f))


def transverse_jac(x, y, cx, cy):
    fx = np.array([0, 1, 0, 2 * x, y, 0, 3 * x * x, 2 * x * y, y * y, 0])
    fy = np.array([0, 0, 1, 0, x, 2 * y, 0, x * x, 2 * x * y, 3 * y * y])
    return np.array([[np.dot(cx, fx), np.dot(cx, fy)], [np.dot(cy, fx), np.dot(cy, fy)]])


def remove_distortion(dx, dy, dtype, co):
    if dtype == 0:  # RADIAL: closed form, skipped when r^2 <= 1e-6 mm^2 (reference tolerance)
        rr = dx * dx + dy * dy
        if rr > 1e-6:
            c = list(co) + [0.0] * (3 - len(co))
            dr = c[0] + rr * (c[1] + rr * c[2])
            return dx * (1.0 - dr), dy * (1.0 - dr)
        return dx, dy
    if dtype == 1:  # TRANSVERSE: solve f(u) = d by Newton, start at d
        cx, cy = np.array(co[:10]), np.array(co[10:20])
        x, y = dx, dy
        for _ in range(50):
            fx, fy = transverse_f(x, y, cx, cy)
            rx, ry = dx - fx, dy - fy
            J = transverse_jac(x, y, cx, cy)
            det = J[0, 0] * J[1, 1] - J[0, 1] * J[1, 0]
            if abs(det) < 1e-6:
                break
            sx = (J[1, 1] * rx - J[0, 1] * ry) / det
            sy = (J[0, 0] * ry - J[1, 0] * rx) / det
            x += sx
            y += sy
            if abs(sx) + abs(sy) < 1e-15:
                break
        return x, y
    raise NotImplementedError("distortion type %d" % dtype)


def apply_distortion(ux, uy, dtype, co):
    if dtype == 0:  # RADIAL inverse by Newton on r (swath's choice; reference: fixed point)
        rp2 = ux * ux + uy * uy
        if rp2 <= 1e-6:
            return ux, uy
        c = list(co) + [0.0] * (3 - len(co))
        rp = math.sqrt(rp2)
        r = rp
        for _ in range(50):
            rr = r * r
            g = r * (1.0 - (c[0] + rr * (c[1] + rr * c[2]))) - rp
            dg = 1.0 - (c[0] + 3 * rr * c[1] + 5 * rr * rr * c[2])
            step = g / dg
            r -= step
            if abs(step) < 1e-16 * max(1.0, r):
                break
        return ux * r / rp, uy * r / rp
    if dtype == 1:
        return transverse_f(ux, uy, np.array(co[:10]), np.array(co[10:20]))
    raise NotImplementedError("distortion type %d" % dtype)

# ----------------------------------------------------------------------------
# jitter (frame rolling shutter)
# ----------------------------------------------------------------------------

def jitter_shift(line, lj, sj, lt):
    n = len(lt)
    idx = min(max(int(round(line)), 1), n) - 1  # C++ std::round: half away from zero
    if line >= 0 and (line - math.floor(line)) == 0.5:
        idx = min(max(int(math.floor(line)) + 1, 1), n) - 1
    t = lt[idx]
    dl = ds = 0.0
    ts = t
    for k in range(len(lj) - 1, -1, -1):  # coefficient k multiplies t^(N-k)
        dl += lj[k] * ts
        ds += sj[k] * ts
        ts *= t
    return dl, ds


def remove_jitter(line, sample, lj, sj, lt):
    dl, ds = jitter_shift(line, lj, sj, lt)
    return line - dl, sample - ds


def add_jitter(line, sample, lj, sj, lt, tol=1e-12, its=100):
    jl, js = line, sample
    for _ in range(its):
        dl, ds = jitter_shift(jl, lj, sj, lt)
        nl, ns = line + dl, sample + ds
        done = abs(nl - jl) < tol and abs(ns - js) < tol
        jl, js = nl, ns
        if done:
            break
    return jl, js

# ----------------------------------------------------------------------------
# models
# ----------------------------------------------------------------------------

class Frame:
    def __init__(self, ms):
        self.ms = ms
        self.C = np.array(ms["m_currentParameterValue"][:3])
        self.q = ms["m_currentParameterValue"][3:7]
        self.M = quat_matrix_xyzw(self.q)
        self.f = ms["m_focalLength"]
        self.a, self.b = ms["m_majorAxis"], ms["m_minorAxis"]
        self.dtype, self.co = ms["m_distortionType"], ms["m_opticalDistCoeffs"]
        cc = ms["m_ccdCenter"]
        self.det = (cc[1], cc[0], ms["m_detectorSampleSumming"], ms["m_detectorLineSumming"],
                    ms["m_startingDetectorSample"], ms["m_startingDetectorLine"],
                    ms["m_iTransS"], ms["m_iTransL"])
        self.lt = ms.get("m_lineTimes", [])
        self.lj, self.sj = ms.get("m_lineJitter", []), ms.get("m_sampleJitter", [])

    def look(self, line, sample):
        if self.lt:
            line, sample = remove_jitter(line, sample, self.lj, self.sj, self.lt)
        x, y = focal_from_pixel(line, sample, *self.det)
        ux, uy = remove_distortion(x, y, self.dtype, self.co)
        return self.M @ np.array([ux, uy, self.f])   # camera +z is the boresight

    def image_to_ground(self, line, sample, h):
        return intersect(self.a, self.b, h, self.C, self.look(line, sample), True)

    def ground_to_image(self, G):
        v = self.M.T @ (np.asarray(G) - self.C)
        ux, uy = self.f * v[0] / v[2], self.f * v[1] / v[2]
        dx, dy = apply_distortion(ux, uy, self.dtype, self.co)
        line, sample = pixel_from_focal(dx, dy, *self.det)
        if self.lt:
            line, sample = add_jitter(line, sample, self.lj, self.sj, self.lt)
        return line, sample


class LineScan:
    def __init__(self, ms, aberration=False, half=0.5):
        self.ms = ms
        self.P = ms["m_positions"]
        self.V = ms["m_velocities"]
        self.Q = ms["m_quaternions"]
        self.nP = len(self.P) // 3
        self.nQ = len(self.Q) // 4
        self.t0e, self.dte = ms["m_t0Ephem"], ms["m_dtEphem"]
        self.t0q, self.dtq = ms["m_t0Quat"], ms["m_dtQuat"]
        self.f = ms["m_focalLength"]
        self.zd = ms["m_zDirection"]
        self.a, self.b = ms["m_majorAxis"], ms["m_minorAxis"]
        self.dtype, self.co = ms["m_distortionType"], ms["m_opticalDistCoeffs"]
        self.det = (ms["m_detectorSampleOrigin"], ms["m_detectorLineOrigin"],
                    ms["m_detectorSampleSumming"], ms["m_detectorLineSumming"],
                    ms["m_startingDetectorSample"], ms["m_startingDetectorLine"],
                    ms["m_iTransS"], ms["m_iTransL"])
        self.L = ms["m_intTimeLines"]
        self.T0 = ms["m_intTimeStartTimes"]
        self.DT = ms["m_intTimes"]
        self.aberration = aberration
        self.half = half
        self.qorder = 8 if len(self.Q) >= 6 else 4   # reference compares the DOUBLE count with 6

    def time(self, line):
        import bisect
        i = bisect.bisect_right(self.L, line)
        if i != 0:
            i -= 1
        return self.T0[i] + self.DT[i] * (line - self.L[i] + self.half)

    def pos(self, t):
        return lagrange(self.nP, self.P, self.t0e, self.dte, t, 3, 8)

    def vel(self, t):
        return lagrange(self.nP, self.V, self.t0e, self.dte, t, 3, 8)

    def rot(self, t):
        q = lagrange(self.nQ, self.Q, self.t0q, self.dtq, t, 4, self.qorder)
        return quat_matrix_xyzw(q)

    def look(self, line, sample):
        t = self.time(line)
        x, y = focal_from_pixel(0.0, sample, *self.det)
        ux, uy = remove_distortion(x, y, self.dtype, self.co)
        cam = np.array([-ux * self.zd, -uy * self.zd, -self.f])
        cam /= np.linalg.norm(cam)
        d = self.rot(t) @ cam
        return t, d

    def image_to_ground(self, line, sample, h):
        t, d = self.look(line, sample)
        C = self.pos(t)
        if self.aberration:
            d = d + aberration_corr(self.vel(t), d)
        return intersect(self.a, self.b, h, C, d, False)

    def detector_view(self, t, G):
        C = self.pos(t)
        v = self.rot(t).T @ (np.asarray(G) - C)
        s = self.f / v[2]
        return v[0] * s, v[1] * s

    def line_residual(self, line, G):
        """detector line (summed pixels) of G seen at the time of `line`; zero on the true line."""
        ux, uy = self.detector_view(self.time(line), G)
        dx, dy = apply_distortion(ux, uy, self.dtype, self.co)
        iS, iL = self.det[6], self.det[7]
        dl = iL[0] + iL[1] * dx + iL[2] * dy + self.det[1] - self.det[5]
        return dl / self.det[3]

    def ground_to_image(self, G, guess_line=None, tol=1e-12):
        # secant on the line, then the reference's final update of line and sample
        l0 = self.ms["m_nLines"] / 2.0 if guess_line is None else guess_line
        l1 = l0 + 0.1
        e0, e1 = self.line_residual(l0, G), self.line_residual(l1, G)
        it = 0
        while abs(e1) > tol and it < 50 and e1 != e0:
            l2 = l1 - e1 * (l1 - l0) / (e1 - e0)
            l0, e0 = l1, e1
            l1, e1 = l2, self.line_residual(l2, G)
            it += 1
            if abs(l1 - l0) < 1e-11:   # step below rounding noise of the residual
                break
        ux, uy = self.detector_view(self.time(l1), G)
        dx, dy = apply_distortion(ux, uy, self.dtype, self.co)
        line, sample = pixel_from_focal(dx, dy, *self.det)
        return l1 + line, sample, it


def aberration_corr(v, d):
    """USGSCSM lightAberrationCorr (relativistic); returns the correction added to d."""
    dot = float(np.dot(d, v))
    lm, vm = np.linalg.norm(d), np.linalg.norm(v)
    cp = dot / (lm * vm)
    sp = math.sqrt(1.0 - cp * cp)
    beta = vm / 299792458.0
    ct = (beta - cp) / (beta * cp - 1.0)
    st = math.sqrt(1.0 - ct * ct)
    cfac = ((ct * sp - st * cp) * lm) / (st * vm)
    return cfac * np.asarray(v)

# ----------------------------------------------------------------------------
# state from the ISD (proto_state) in reference field names
# ----------------------------------------------------------------------------

def own_state(isd, ms_ref):
    """Model state from the raw ISD via proto_state; scalar fields copied from the ISD."""
    model = isd["name_model"]
    ms = dict(ms_ref)  # start from the reference only for names/shape, then overwrite
    ms["m_focalLength"] = isd["focal_length_model"]["focal_length"]
    ms["m_majorAxis"] = isd["radii"]["semimajor"] * 1000.0
    ms["m_minorAxis"] = isd["radii"]["semiminor"] * 1000.0
    ms["m_iTransS"] = isd["focal2pixel_samples"]
    ms["m_iTransL"] = isd["focal2pixel_lines"]
    ms["m_detectorSampleSumming"] = isd["detector_sample_summing"]
    ms["m_detectorLineSumming"] = isd["detector_line_summing"]
    ms["m_startingDetectorSample"] = isd["starting_detector_sample"]
    ms["m_startingDetectorLine"] = isd["starting_detector_line"]
    od = isd["optical_distortion"]
    key = sorted(od.keys())[0]
    if key == "radial":
        ms["m_distortionType"], ms["m_opticalDistCoeffs"] = 0, od["radial"]["coefficients"]
    elif key == "transverse":
        cx = (od["transverse"]["x"] + [0.0] * 10)[:10]
        cy = (od["transverse"]["y"] + [0.0] * 10)[:10]
        ms["m_distortionType"], ms["m_opticalDistCoeffs"] = 1, cx + cy
    if model == "USGS_ASTRO_FRAME_SENSOR_MODEL":
        s = ps.frame_state(isd)
        ms["m_currentParameterValue"] = list(s["position"]) + list(s["quaternions"])
        ms["m_ccdCenter"] = [isd["detector_center"]["line"], isd["detector_center"]["sample"]]
        if "jitter" in isd:
            ms["m_lineJitter"] = isd["jitter"]["lineJitterCoefficients"]
            ms["m_sampleJitter"] = isd["jitter"]["sampleJitterCoefficients"]
            ms["m_lineTimes"] = isd["jitter"]["lineExposureTimes"]
        else:
            ms["m_lineJitter"] = ms["m_sampleJitter"] = ms["m_lineTimes"] = []
    else:
        s = ps.ls_state(isd)
        ms["m_positions"], ms["m_velocities"] = list(s["positions"]), list(s["velocities"])
        ms["m_quaternions"] = list(s["quaternions"])
        for k in ("t0Ephem", "dtEphem", "t0Quat", "dtQuat"):
            ms["m_" + k] = s[k]
        lsr = isd["line_scan_rate"]
        ms["m_intTimeLines"] = [r[0] for r in lsr]
        ms["m_intTimeStartTimes"] = [r[1] for r in lsr]
        ms["m_intTimes"] = [r[2] for r in lsr]
        ms["m_detectorSampleOrigin"] = isd["detector_center"]["sample"]
        ms["m_detectorLineOrigin"] = isd["detector_center"]["line"]
        ms["m_zDirection"] = 1.0
        ms["m_nLines"] = isd["image_lines"]
    return ms


def run(name, use_ref_state=False, guess="near", **kw):
    isd, ref = ps.load(name)
    model = isd["name_model"]
    R = ref["results"][model]
    ms = R["model_state"] if use_ref_state else own_state(isd, R["model_state"])
    pts = R["image_points"]
    h0 = [h for h in R["heights"] if h["height"] == 0.0][0]
    xyz = np.array(h0["imageToGround_xyz"], dtype=object)
    if model == "USGS_ASTRO_FRAME_SENSOR_MODEL":
        cam = Frame(ms)
    else:
        cam = LineScan(ms, **kw)
    d_g, d_px, its = [], [], []
    for (l, s), G in zip(pts, h0["imageToGround_xyz"]):
        if any(isinstance(g, str) for g in G):
            continue
        P = cam.image_to_ground(l, s, 0.0)
        d_g.append(np.linalg.norm(P - np.array(G)))
        if model == "USGS_ASTRO_FRAME_SENSOR_MODEL":
            li, si = cam.ground_to_image(G)
        else:
            li, si, it = cam.ground_to_image(G, guess_line=(l + 3.0) if guess == "near" else None)
            its.append(it)
        d_px.append(max(abs(li - l), abs(si - s)))
    d_g, d_px = np.array(d_g), np.array(d_px)
    print("%-34s %-5s state=%s  n=%d  i2g max %.3e m (mean %.1e)  g2i max %.3e px (mean %.1e)%s" % (
        name, "frame" if model.endswith("FRAME_SENSOR_MODEL") else "ls",
        "ref" if use_ref_state else "own", len(d_g), d_g.max(), d_g.mean(), d_px.max(), d_px.mean(),
        ("  secant its<=%d" % max(its)) if its else ""))
    # other heights: the reference intersects the inflated ellipsoid (a+h, b+h)
    d_h = []
    for hh in R["heights"]:
        if hh["height"] == 0.0:
            continue
        for (l, s), G in zip(pts, hh["imageToGround_xyz"]):
            if any(isinstance(g, str) for g in G):
                continue
            d_h.append(np.linalg.norm(cam.image_to_ground(l, s, hh["height"]) - np.array(G)))
    # the reference's own groundToImage (desired precision 1e-3 px) against ours
    d_r = []
    for (l, s), LS in zip(pts, h0["groundToImage_line_sample"]):
        if any(isinstance(g, str) for g in LS):
            continue
        d_r.append(max(abs(LS[0] - l), abs(LS[1] - s)))
    print("    other heights (inflated ellipsoid) i2g max %.3e m ; reference's own g2i vs grid max %.3e px" % (
        max(d_h) if d_h else float('nan'), max(d_r) if d_r else float('nan')))
    return d_g, d_px


if __name__ == "__main__":
    args = sys.argv[1:]
    ref = "--refstate" in args
    args = [a for a in args if not a.startswith("--")]
    for nm in args or ["messmdis_isd.json", "cassiniiss_isd.json", "ctx_isd.json", "ctxLineScan.json"]:
        run(nm, ref)
