#!/usr/bin/python3
"""Prototype: build USGSCSM-style model state from an ALE ISD (frame and line scanner).

Own re-statement of the conventions of ALE (States / Orientations / Rotation) and
USGSCSM constructStateFromIsd, written for verification against
/work/shared/reference/sensors/<isd>.json model_state.  numpy only.

Quaternions inside this file are numpy arrays (w, x, y, z) (scalar FIRST, like
Eigen / ale::Rotation).  ALE ISD quaternions are stored (w, x, y, z) (scalar FIRST,
verified: reading them as x,y,z,w fails by hundreds of km); USGSCSM *state* quaternions
(m_quaternions, m_currentParameterValue[3..6]) are (x, y, z, w), scalar last.
"""
import os
SHARED = os.environ.get("SWATH_SHARED_DIR", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared"))
import json
import math
import numpy as np

# ----------------------------------------------------------------------------
# quaternion helpers (w, x, y, z), Hamilton product, active rotation q v q*
# ----------------------------------------------------------------------------

def qmul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return np.array([aw * bw - ax * bx - ay * by - az * bz,
                     aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw])


def qinv(q):
    # Eigen's inverse(): conjugate / squared norm
    n2 = float(np.dot(q, q))
    return np.array([q[0], -q[1], -q[2], -q[3]]) / n2


def qnormalized(q):
    return q / math.sqrt(float(np.dot(q, q)))


def qmat(q):
    """Rotation matrix of a (not necessarily unit) quaternion, Eigen toRotationMatrix style
    (assumes unit quaternion; Eigen does not normalise)."""
    w, x, y, z = q
    tx, ty, tz = 2 * x, 2 * y, 2 * z
    twx, twy, twz = tx * w, ty * w, tz * w
    txx, txy, txz = tx * x, ty * x, tz * x
    tyy, tyz, tzz = ty * y, tz * y, tz * z
    return np.array([[1 - (tyy + tzz), txy - twz, txz + twy],
                     [txy + twz, 1 - (txx + tzz), tyz - twx],
                     [txz - twy, tyz + twx, 1 - (txx + tyy)]])


def mat2q(m):
    """Eigen's Quaternion(Matrix3) (Shepperd); m is a 3x3 numpy array (row = first index)."""
    t = m[0, 0] + m[1, 1] + m[2, 2]
    if t > 0:
        s = math.sqrt(t + 1.0)
        w = 0.5 * s
        s = 0.5 / s
        return np.array([w, (m[2, 1] - m[1, 2]) * s, (m[0, 2] - m[2, 0]) * s, (m[1, 0] - m[0, 1]) * s])
    i = 0
    if m[1, 1] > m[0, 0]:
        i = 1
    if m[2, 2] > m[i, i]:
        i = 2
    j = (i + 1) % 3
    k = (j + 1) % 3
    s = math.sqrt(m[i, i] - m[j, j] - m[k, k] + 1.0)
    q = [0.0, 0.0, 0.0, 0.0]
    q[1 + i] = 0.5 * s
    s = 0.5 / s
    q[0] = (m[k, j] - m[j, k]) * s
    q[1 + j] = (m[j, i] + m[i, j]) * s
    q[1 + k] = (m[k, i] + m[i, k]) * s
    return np.array(q)


def slerp(a, b, t):
    """Eigen Quaternion::slerp (no normalisation; shortest arc; linear below 1e-12)."""
    one = 1.0 - 1e-12
    d = float(np.dot(a, b))
    ad = abs(d)
    if ad >= one:
        s0, s1 = 1.0 - t, t
    else:
        th = math.acos(ad)
        st = math.sin(th)
        s0 = math.sin((1.0 - t) * th) / st
        s1 = math.sin(t * th) / st
    if d < 0:
        s1 = -s1
    return s0 * a + s1 * b


def axis_angle_q(axis, angle):
    ax = np.asarray(axis, float)
    nrm = np.linalg.norm(ax)
    if nrm > 0:  # Eigen normalized(): a zero vector is returned unchanged
        ax = ax / nrm
    h = 0.5 * angle
    return np.concatenate([[math.cos(h)], math.sin(h) * ax])


def interp_index(times, t):
    """ALE interpolationIndex: lower index of the bracketing interval, clamped to [0, n-2]."""
    n = len(times)
    import bisect
    k = bisect.bisect_right(times, t)  # upper_bound
    if k == n:
        k -= 1
    if k != 0:
        k -= 1
    return k

# ----------------------------------------------------------------------------
# ALE States
# ----------------------------------------------------------------------------

class States:
    def __init__(self, times, pos, vel=None):
        self.t = list(map(float, times))
        self.p = np.array(pos, float).reshape(-1, 3)
        self.v = None if vel is None else np.array(vel, float).reshape(-1, 3)

    def has_velocity(self):
        # ALE: every state has a (non-zero) velocity
        return self.v is not None and all(np.any(v != 0.0) for v in self.v)

    def get_state(self, t):
        """getState(t, SPLINE)."""
        import bisect
        k = bisect.bisect_left(self.t, t)
        if k < len(self.t) and self.t[k] == t:  # exact node: returned as stored
            return self.p[k].copy(), (self.v[k].copy() if self.v is not None else np.zeros(3))
        n = len(self.t)
        if n > 1:
            if not self.has_velocity():
                raise NotImplementedError("SPLINE without velocities -> 4-point Lagrange (not needed here)")
            lb = interp_index(self.t, t)
            s0 = max(0, lb - 3)
            s1 = min(lb + 4, n - 1)
            base = (self.t[s0] + self.t[s1]) / 2.0
            x0 = self.t[lb] - base
            x1 = self.t[lb + 1] - base
            st = t - base
            h = x1 - x0
            u = (st - x0) / h
            y0, y1 = self.p[lb], self.p[lb + 1]
            m0, m1 = self.v[lb], self.v[lb + 1]
            pos = ((2 * u ** 3 - 3 * u ** 2 + 1) * y0 + (u ** 3 - 2 * u ** 2 + u) * h * m0
                   + (-2 * u ** 3 + 3 * u ** 2) * y1 + (u ** 3 - u ** 2) * h * m1)
            vel = ((6 * u * u - 6 * u) * y0 + (3 * u * u - 4 * u + 1) * h * m0
                   + (-6 * u * u + 6 * u) * y1 + (3 * u * u - 2 * u) * h * m1) / h
            return pos, vel
        if self.has_velocity():
            return self.p[0] + self.v[0] * (t - self.t[0]), self.v[0].copy()
        return self.p[0].copy(), np.zeros(3)

# ----------------------------------------------------------------------------
# ALE Orientations (SLERP only)
# ----------------------------------------------------------------------------

class Orientations:
    def __init__(self, rots, times, avs=None, const=None):
        self.r = [np.asarray(q, float) for q in rots]
        self.t = list(map(float, times))
        self.av = [] if avs is None else [np.asarray(a, float) for a in avs]
        self.c = np.array([1.0, 0, 0, 0]) if const is None else np.asarray(const, float)

    def interp_timedep(self, t):
        if len(self.t) > 1:
            i = interp_index(self.t, t)
            u = (t - self.t[i]) / (self.t[i + 1] - self.t[i])
            return slerp(self.r[i], self.r[i + 1], u)
        if not self.av:
            return self.r[0]
        dt = t - self.t[0]
        a = self.av[0]
        ang = dt * np.linalg.norm(a)
        return qmul(axis_angle_q(a, ang), self.r[0])

    def interpolate(self, t):
        return qmul(self.c, self.interp_timedep(t))

    def interp_av(self, t):
        if len(self.av) > 1:
            i = interp_index(self.t, t)
            u = (t - self.t[i]) / (self.t[i + 1] - self.t[i])
            return self.av[i] + u * (self.av[i + 1] - self.av[i])
        return self.av[0]

    def rotate_state(self, t, pos, vel):
        """rotateStateAt: p' = R p ; v' = R v + R*S(av)*p, S(av) = skew giving p x av."""
        q = self.interpolate(t)
        R = qmat(q)
        av = self.interp_av(t) if self.av else np.zeros(3)
        S = np.array([[0.0, av[2], -av[1]], [-av[2], 0.0, av[0]], [av[1], -av[0], 0.0]])
        return R @ pos, R @ vel + (R @ S) @ pos

    def inverse(self):
        ci = qinv(self.c)
        rots = [qmul(qinv(q), ci) for q in self.r]
        avs = [-(qmat(qmul(self.c, q)) @ a) for q, a in zip(self.r, self.av)]
        return Orientations(rots, self.t, avs, None)

    def __mul__(self, rhs):
        times = sorted(set(self.t) | set(rhs.t))
        ci = qinv(self.c)
        rots, avs = [], []
        for t in times:
            rr = rhs.interpolate(t)
            rots.append(qmul(qmul(ci, self.interpolate(t)), rr))
            if self.av and rhs.av:
                avs.append(qmat(qinv(rr)) @ self.interp_av(t) + rhs.interp_av(t))
        return Orientations(rots, times, avs, self.c)

# ----------------------------------------------------------------------------
# ISD readers
# ----------------------------------------------------------------------------

QUAT_ORDER = "wxyz"  # ISD storage order, verified against model_state ("xyzw" fails)


def isd_quat(q):
    if QUAT_ORDER == "xyzw":
        return np.array([q[3], q[0], q[1], q[2]], float)
    return np.array(q, float)


def read_orientations(block):
    rots = [isd_quat(q) for q in block["quaternions"]]
    avs = block.get("angular_velocities")
    const = None
    if "constant_rotation" in block:
        const = mat2q(np.array(block["constant_rotation"], float).reshape(3, 3))
    return Orientations(rots, block["ephemeris_times"], avs, const)


def read_states(block):
    return States(block["ephemeris_times"], block["positions"], block.get("velocities"))

# ----------------------------------------------------------------------------
# State construction
# ----------------------------------------------------------------------------

def frame_state(isd):
    ip = read_states(isd["instrument_position"])
    body = read_orientations(isd["body_rotation"])
    ptg = read_orientations(isd["instrument_pointing"])
    # positions at their own times (the reference requires exactly one)
    pos, vel = [], []
    for k, t in enumerate(ip.t):
        p, v = body.rotate_state(t, ip.p[k], ip.v[k] if ip.v is not None else np.zeros(3))
        pos.append(p * 1000.0)
        vel.append(v * 1000.0)
    sun = read_states(isd["sun_position"])
    sunp = []
    for k, t in enumerate(sun.t):
        p, _ = body.rotate_state(t, sun.p[k], sun.v[k] if sun.v is not None else np.zeros(3))
        sunp.append(p * 1000.0)
    s2t = body * ptg.inverse()
    quats = []
    for t in s2t.t:
        q = qnormalized(s2t.interpolate(t))
        quats.append([q[1], q[2], q[3], q[0]])
    return dict(position=np.array(pos).ravel(), velocity=np.array(vel).ravel(),
                quaternions=np.array(quats).ravel(), sun=np.array(sunp).ravel(),
                ephemerisTime=isd["center_ephemeris_time"])


def ls_state(isd):
    ip = read_states(isd["instrument_position"])
    body = read_orientations(isd["body_rotation"])
    ptg = read_orientations(isd["instrument_pointing"])
    tc = isd["center_ephemeris_time"]
    t0, t1 = ip.t[0], ip.t[-1]
    n = max(25, len(ip.t))
    dt = (t1 - t0) / (n - 1)
    times = [t0 + i * dt for i in range(n)]
    pos, vel = [], []
    for t in times:
        p, v = ip.get_state(t)
        p, v = body.rotate_state(t, p, v)
        pos.append(p * 1000.0)
        vel.append(v * 1000.0)
    sun = read_states(isd["sun_position"])
    sunp, sunv = [], []
    for t in times:
        p, v = sun.get_state(t)
        p, v = body.rotate_state(t, p, v)
        sunp.append(p * 1000.0)
        sunv.append(v * 1000.0)
    s2t = body * ptg.inverse()
    qt = s2t.t
    dq = (qt[-1] - qt[0]) / (len(qt) - 1)
    quats = []
    for i in range(len(qt)):
        q = qnormalized(s2t.interpolate(qt[0] + dq * i))
        quats.append([q[1], q[2], q[3], q[0]])
    return dict(positions=np.array(pos).ravel(), velocities=np.array(vel).ravel(),
                quaternions=np.array(quats).ravel(), sun=np.array(sunp).ravel(),
                sunv=np.array(sunv).ravel(),
                t0Ephem=t0 - tc, dtEphem=dt, t0Quat=qt[0] - tc, dtQuat=dq,
                center=tc)


def quat_diff(a, b):
    """max |a-b| over quaternions, allowing a sign flip per quaternion (flat x,y,z,w)."""
    a = np.asarray(a).reshape(-1, 4)
    b = np.asarray(b).reshape(-1, 4)
    d1 = np.abs(a - b).max(axis=1)
    d2 = np.abs(a + b).max(axis=1)
    flips = int(np.sum(d2 < d1))
    return float(np.minimum(d1, d2).max()), flips


def load(name):
    isd = json.load(open(SHARED + "/isds/" + name))
    ref = json.load(open(SHARED + "/reference/sensors/" + name))
    return isd, ref


def check(name):
    isd, ref = load(name)
    model = isd["name_model"]
    ms = ref["results"][model]["model_state"]
    print("==", name, model)
    if model == "USGS_ASTRO_FRAME_SENSOR_MODEL":
        s = frame_state(isd)
        cpv = np.array(ms["m_currentParameterValue"])
        print("  pos  max|d| m     %.3e" % np.abs(s["position"] - cpv[:3]).max())
        print("  quat max|d|       %.3e  flips %d" % quat_diff(s["quaternions"], cpv[3:]))
        print("  vel  max|d| m/s   %.3e" % np.abs(s["velocity"] - np.array(ms["m_spacecraftVelocity"])).max())
        print("  sun  max|d| m     %.3e (rel %.1e)" % (np.abs(s["sun"] - np.array(ms["m_sunPosition"])).max(),
              np.abs(s["sun"] - np.array(ms["m_sunPosition"])).max() / np.linalg.norm(s["sun"])))
        print("  ephemerisTime d   %.3e" % (s["ephemerisTime"] - ms["m_ephemerisTime"]))
    else:
        s = ls_state(isd)
        for k in ["t0Ephem", "dtEphem", "t0Quat", "dtQuat"]:
            print("  %-8s ours %.17g ref %.17g d %.2e" % (k, s[k], ms["m_" + k], s[k] - ms["m_" + k]))
        rp, rv = np.array(ms["m_positions"]), np.array(ms["m_velocities"])
        print("  n pos ours %d ref %d ; n quat ours %d ref %d" % (len(s["positions"]) // 3, len(rp) // 3,
              len(s["quaternions"]) // 4, len(ms["m_quaternions"]) // 4))
        if len(rp) == len(s["positions"]):
            print("  pos  max|d| m     %.3e" % np.abs(s["positions"] - rp).max())
            print("  vel  max|d| m/s   %.3e" % np.abs(s["velocities"] - rv).max())
            sp = np.array(ms["m_sunPosition"])
            if len(sp) == len(s["sun"]):
                print("  sun  max rel d    %.3e" % (np.abs(s["sun"] - sp).max() / np.abs(sp).max()))
                print("  sunv max|d| m/s   %.3e" % np.abs(s["sunv"] - np.array(ms["m_sunVelocity"])).max())
        if len(ms["m_quaternions"]) == len(s["quaternions"]):
            print("  quat max|d|       %.3e  flips %d" % quat_diff(s["quaternions"], ms["m_quaternions"]))
    return s


if __name__ == "__main__":
    import sys
    names = sys.argv[1:] or ["messmdis_isd.json", "ctx_isd.json", "ctxLineScan.json"]
    for nm in names:
        check(nm)
