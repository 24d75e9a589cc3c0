# 200,000 screw motions of a point, P = M*P*Md, in CPython: a dual quaternion class with
# operator overloading, as a Python user of the talk's algebra would write it.
import math


class Quat:
    __slots__ = ("w", "x", "y", "z")

    def __init__(self, w, x, y, z):
        self.w, self.x, self.y, self.z = w, x, y, z

    def __add__(self, o):
        return Quat(self.w + o.w, self.x + o.x, self.y + o.y, self.z + o.z)

    def __mul__(self, o):
        a, b = self, o
        return Quat(
            a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
            a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
            a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
            a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
        )

    def scale(self, s):
        return Quat(self.w * s, self.x * s, self.y * s, self.z * s)

    def conj(self):
        return Quat(self.w, -self.x, -self.y, -self.z)


class DualQuat:
    __slots__ = ("q", "qo")

    def __init__(self, q, qo):
        self.q, self.qo = q, qo

    def __mul__(self, o):
        return DualQuat(self.q * o.q, self.q * o.qo + self.qo * o.q)

    def dagger(self):
        return DualQuat(self.q.conj(), self.qo.conj().scale(-1.0))


def motor(theta, theta_o, a, a_o):
    c, s = math.cos(theta / 2), math.sin(theta / 2)
    q = Quat(c, s * a[0], s * a[1], s * a[2])
    h = theta_o / 2
    qo = Quat(-s * h, s * a_o[0] + c * h * a[0], s * a_o[1] + c * h * a[1], s * a_o[2] + c * h * a[2])
    return DualQuat(q, qo)


p0 = (1.0, 0.0, 0.0)
axis = (0.0, 0.0, 1.0)
moment = (p0[1] * axis[2] - p0[2] * axis[1], p0[2] * axis[0] - p0[0] * axis[2], p0[0] * axis[1] - p0[1] * axis[0])
M = motor(math.pi / 40, math.pi / 80, axis, moment)
Md = M.dagger()
P = DualQuat(Quat(1.0, 0.0, 0.0, 0.0), Quat(0.0, 2.0, 0.0, 0.0))
for n in range(200000):
    P = M * P * Md
print("(%r,%r,%r)" % (P.qo.x / P.q.w, P.qo.y / P.q.w, P.qo.z / P.q.w))
