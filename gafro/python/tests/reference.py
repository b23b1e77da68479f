"""References computed with numpy alone, without gafro: rotations, rigid transformations, the SE(3) exponential,
the Franka Emika Panda's Denavit-Hartenberg chain, and conformal geometric algebra in an orthonormal basis."""

import itertools

import numpy as np


def skew(w):
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def rotation(axis, angle):
    """Rodrigues' formula: the rotation by `angle` about `axis` (right hand)."""
    k = np.asarray(axis, float) / np.linalg.norm(axis)
    K = skew(k)
    return np.eye(3) + np.sin(angle) * K + (1.0 - np.cos(angle)) * K @ K


def transform(R=np.eye(3), t=np.zeros(3)):
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = t
    return T


def quaternion_matrix(w, x, y, z):
    """The rotation matrix of the unit quaternion (w, x, y, z)."""
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def se3_exp(w, v):
    """The matrix exponential of the twist [[w]x, v; 0, 0] in closed form."""
    w = np.asarray(w, float)
    v = np.asarray(v, float)
    theta = np.linalg.norm(w)
    W = skew(w)
    if theta < 1e-12:
        return transform(np.eye(3) + W, v)
    R = np.eye(3) + np.sin(theta) / theta * W + (1 - np.cos(theta)) / theta**2 * W @ W
    V = np.eye(3) + (1 - np.cos(theta)) / theta**2 * W + (theta - np.sin(theta)) / theta**3 * W @ W
    return transform(R, V @ v)


def panda_dh_pose(q):
    """The Panda's tool centre point from its published modified DH parameters (Craig: Rx(alpha) Tx(a) Rz(q) Tz(d)),
    then the flange (0.107 m), the hand turned by -45 degrees about z and the TCP (0.1034 m) along z."""
    # The flange, the hand turned by -45 degrees about z (franka_description's panda_hand_joint), the TCP.
    return panda_dh_frames(q)[-1] @ transform(t=[0, 0, 0.107]) @ transform(rotation([0, 0, 1], -0.25 * np.pi)) @ transform(t=[0, 0, 0.1034])


# --------------------------------------------------------------------------------------------------------------------
# Conformal geometric algebra in the orthonormal basis (e1, e2, e3, e+, e-) with e+^2 = 1, e-^2 = -1, and gafro's
# null basis e0 = (e- - e+) / 2, ei = e- + e+ (e0.ei = -1). A multivector is a dict {bitmask: coefficient}; in the
# orthonormal basis bit k is the k-th vector of (e1, e2, e3, e+, e-), in the null basis gafro's (e0, e1, e2, e3, ei).

METRIC = [1.0, 1.0, 1.0, 1.0, -1.0]


def _reorder_sign(a, b):
    """The sign of bringing the product of the basis blades a and b into canonical order."""
    a >>= 1
    swaps = 0
    while a:
        swaps += bin(a & b).count("1")
        a >>= 1
    return -1.0 if swaps % 2 else 1.0


def orthonormal_product(x, y):
    out = {}
    for a, ca in x.items():
        for b, cb in y.items():
            c = ca * cb * _reorder_sign(a, b)
            common = a & b
            for k in range(5):
                if common & (1 << k):
                    c *= METRIC[k]
            out[a ^ b] = out.get(a ^ b, 0.0) + c
    return out


def _add(x, y, factor=1.0):
    out = dict(x)
    for k, v in y.items():
        out[k] = out.get(k, 0.0) + factor * v
    return out


# The null basis vectors in the orthonormal basis: e0 = (e- - e+) / 2, ei = e- + e+, and e1, e2, e3 as they are.
_NULL_VECTORS = [{16: 0.5, 8: -0.5}, {1: 1.0}, {2: 1.0}, {4: 1.0}, {16: 1.0, 8: 1.0}]
_ORTHONORMAL_VECTORS = [{2: 1.0}, {4: 1.0}, {8: 1.0}, {1: -1.0, 16: 0.5}, {1: 1.0, 16: 0.5}]  # e1, e2, e3, e+, e-


def _grade(x, g):
    return {k: v for k, v in x.items() if bin(k).count("1") == g}


def _outer_of_vectors(vectors):
    """The outer product of vectors, as the antisymmetrised geometric product."""
    n = len(vectors)
    out = {0: 1.0}
    if n == 0:
        return out
    total = {}
    for permutation in itertools.permutations(range(n)):
        sign = 1.0
        p = list(permutation)
        for i in range(n):
            for j in range(i + 1, n):
                if p[i] > p[j]:
                    sign = -sign
        product = {0: 1.0}
        for i in p:
            product = orthonormal_product(product, vectors[i])
        total = _add(total, product, sign)
    factorial = 1
    for i in range(2, n + 1):
        factorial *= i
    return {k: v / factorial for k, v in _grade(total, n).items() if abs(v) > 0}


def _basis_change(coefficients, vectors):
    out = {}
    for blade, c in coefficients.items():
        if c == 0:
            continue
        factors = [vectors[k] for k in range(5) if blade & (1 << k)]
        out = _add(out, _outer_of_vectors(factors), c)
    return out


def to_orthonormal(null_coefficients):
    """A multivector in gafro's null basis (32 coefficients by bitmask) in the orthonormal basis."""
    return _basis_change({b: c for b, c in enumerate(null_coefficients)}, _NULL_VECTORS)


def to_null(orthonormal):
    out = _basis_change(orthonormal, _ORTHONORMAL_VECTORS)
    return np.array([out.get(b, 0.0) for b in range(32)])


def _grades(x):
    return {g: _grade(x, g) for g in range(6)}


def product(kind, a, b):
    """The product of two multivectors given as 32 null-basis coefficients: 'geometric', 'outer', 'inner' (grade |r - s|
    of the product of grade parts r and s), 'left' (s - r, zero for r > s), 'right' (r - s, zero for s > r)."""
    x, y = to_orthonormal(a), to_orthonormal(b)
    if kind == "geometric":
        return to_null(orthonormal_product(x, y))
    out = {}
    for r, xr in _grades(x).items():
        for s, ys in _grades(y).items():
            if not xr or not ys:
                continue
            if kind == "outer":
                g = r + s
            elif kind == "inner":
                g = abs(r - s)
            elif kind == "left":
                if r > s:
                    continue
                g = s - r
            elif kind == "right":
                if s > r:
                    continue
                g = r - s
            else:
                raise ValueError(kind)
            out = _add(out, _grade(orthonormal_product(xr, ys), g))
    return to_null(out)


def panda_dh_frames(q):
    """The frames of the Panda's seven joints (the child link of each), from the same DH chain."""
    h = 0.5 * np.pi
    a = [0.0, 0.0, 0.0, 0.0825, -0.0825, 0.0, 0.088]
    d = [0.333, 0.0, 0.316, 0.0, 0.384, 0.0, 0.0]
    alpha = [0.0, -h, h, h, -h, h, h]
    T = np.eye(4)
    frames = []
    for i in range(7):
        T = T @ transform(rotation([1, 0, 0], alpha[i])) @ transform(t=[a[i], 0, 0])
        T = T @ transform(rotation([0, 0, 1], q[i])) @ transform(t=[0, 0, d[i]])
        frames.append(T.copy())
    return frames


def unskew(W):
    return np.array([W[2, 1], W[0, 2], W[1, 0]])


def world_aligned_jacobian(pose, q, h=1e-6):
    """The velocity of the end-effector origin and the angular velocity in root axes, per joint, by central differences
    of a pose function (rows v, w)."""
    J = np.zeros((6, len(q)))
    for i in range(len(q)):
        e = np.zeros(len(q))
        e[i] = h
        plus, minus = pose(q + e), pose(q - e)
        J[:3, i] = (plus[:3, 3] - minus[:3, 3]) / (2 * h)
        R = pose(q)[:3, :3]
        J[3:, i] = unskew((plus[:3, :3] - minus[:3, :3]) / (2 * h) @ R.T)
    return J


# --------------------------------------------------------------------------------------------------------------------
# A robot with numpy alone: the joints and links of a gafro System as matrices, forward kinematics and RNEA vectorised
# over samples (the benchmark's numpy column too).


def rodrigues(axis, angles):
    """Rotation matrices (n, 3, 3) about a unit axis by n angles."""
    K = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    s, c = np.sin(angles)[:, None, None], np.cos(angles)[:, None, None]
    return np.eye(3) + s * K + (1.0 - c) * (K @ K)


class NumpyRobot:
    """The joints of a gafro System as 4x4 frames and axes, the links as mass, centre of mass and inertia tensor."""

    def __init__(self, system, end_effector_joint):
        self.names = system.getJointNames()
        self.joints = []  # (parent link, child link, frame (4, 4), axis, index in q or None), parents first
        for joint in system.getJoints():
            moving = joint.getName() in self.names
            self.joints.append(
                (
                    joint.getParentLink(),
                    joint.getChildLink(),
                    joint.getFrame().toTransformationMatrix(),
                    joint.getAxis(),
                    self.names.index(joint.getName()) if moving else None,
                )
            )
        self.links = {link.getName(): link.getInertia() for link in system.getLinks()}
        self.root = system.getRootLink()
        # Parents before children.
        ordered, known = [], {self.root}
        while len(ordered) < len(self.joints):
            for joint in self.joints:
                if joint[0] in known and joint[1] not in known:
                    ordered.append(joint)
                    known.add(joint[1])
        self.joints = ordered
        # The joints from the root to the end effector, for forward kinematics.
        system.addKinematicChain("end_effector", end_effector_joint)
        chain = system.getKinematicChain("end_effector").getJoints()
        by_name = {j.getName(): j for j in system.getJoints()}
        self.chain = [
            (by_name[n].getFrame().toTransformationMatrix(), by_name[n].getAxis(), self.names.index(n) if n in self.names else None) for n in chain
        ]

    def forward_kinematics(self, Q):
        """End-effector poses (n, 4, 4) for joint vectors (n, dof)."""
        T = np.broadcast_to(np.eye(4), (len(Q), 4, 4)).copy()
        for frame, axis, index in self.chain:
            T = T @ frame
            if index is not None:
                T[:, :3, :3] = T[:, :3, :3] @ rodrigues(axis, Q[:, index])
        return T

    def inverse_dynamics(self, Q, DQ, DDQ, gravity=(0.0, 0.0, -9.81)):
        """Joint torques (n, dof) by the recursive Newton-Euler algorithm in the link frames (revolute and fixed joints)."""
        n = len(Q)
        zero = np.zeros((n, 3))
        w, dw, a = {self.root: zero}, {self.root: zero}, {self.root: np.broadcast_to(-np.asarray(gravity), (n, 3))}
        placements = []
        for parent, child, frame, axis, index in self.joints:
            R = np.broadcast_to(frame[:3, :3], (n, 3, 3))
            if index is not None:
                R = R @ rodrigues(axis, Q[:, index])
            p = frame[:3, 3]
            Rt = np.swapaxes(R, 1, 2)
            wp, dwp, ap = w[parent], dw[parent], a[parent]
            wi = np.einsum("nij,nj->ni", Rt, wp)
            dwi = np.einsum("nij,nj->ni", Rt, dwp)
            if index is not None:
                qd, qdd = DQ[:, index, None], DDQ[:, index, None]
                dwi = dwi + np.cross(wi, axis * qd) + axis * qdd
                wi = wi + axis * qd
            acc = ap + np.cross(dwp, p) + np.cross(wp, np.cross(wp, p))
            a[child] = np.einsum("nij,nj->ni", Rt, acc)
            w[child], dw[child] = wi, dwi
            placements.append((parent, child, R, p, axis, index))
        force, torque = {}, {}
        for link, inertia in self.links.items():
            m, c, I = inertia.mass(), inertia.centerOfMass(), inertia.tensorAboutCenterOfMass()
            wi, dwi = w[link], dw[link]
            ac = a[link] + np.cross(dwi, c) + np.cross(wi, np.cross(wi, c))
            F = m * ac
            force[link] = F
            torque[link] = dwi @ I.T + np.cross(wi, wi @ I.T) + np.cross(c, F)
        tau = np.zeros((n, len(self.names)))
        for parent, child, R, p, axis, index in reversed(placements):
            f = np.einsum("nij,nj->ni", R, force[child])
            t = np.einsum("nij,nj->ni", R, torque[child]) + np.cross(p, f)
            if index is not None:
                tau[:, index] = torque[child] @ axis
            force[parent] = force[parent] + f
            torque[parent] = torque[parent] + t
        return tau
