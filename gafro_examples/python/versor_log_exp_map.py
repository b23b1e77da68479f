"""Tutorial 4: versors as exponentials of bivectors, and their logarithms.

The rigid body motions of CGA are even versors, each the exponential of a bivector, its generator:
  - a rotor       R = exp(-B / 2) = cos(theta / 2) - sin(theta / 2) B / theta, for a Euclidean bivector B
                  of norm theta; B = n_z e12 - n_y e13 + n_x e23 turns by theta about the unit axis n;
  - a translator  T = exp(-t ei / 2) = 1 - 0.5 t ei (the series ends: ei^2 = 0);
  - a motor       M = exp(-(B + t ei) / 2), the screw motion of the twist with angular part B and linear
                  part t. Motor.Generator holds (e12, e13, e23, e1i, e2i, e3i).
The logarithm inverts the exponential, which makes versors usable for interpolation and optimisation:
exp(s log M) moves along the screw of M.
"""

import math

import numpy as np
from gafro import Dilator, Motor, Point, Rotor, Translator

from example_support import fmt

# A rotor: a quarter turn about z (B = theta e12), its logarithm and its angle.
B = Rotor.Generator(0.5 * math.pi, 0, 0)
R = Rotor.exp(B)
print("rotor")
print(f"  B = {fmt(B)}")
print(f"  R = exp(B) = {fmt(R)}   (cos(pi/4) - sin(pi/4) e12)")
print(f"  log(R) = {fmt(R.log())},  angle {fmt(R.angle())}")
print(f"  as a rotation matrix:\n{fmt(R.toRotationMatrix())}")
print(f"  Rotor.fromAxisAngle(e3, pi/2) = {fmt(Rotor.fromAxisAngle([0, 0, 1], 0.5 * math.pi))}")
# A turn by more than pi: the logarithm returns the shorter turn the other way, by 2 pi - 4.
print(f"  log(exp(4 e12)) = {fmt(Rotor.exp(Rotor.Generator(4, 0, 0)).log())}")

# A translator: the series stops after the linear term.
T = Translator.exp(Translator.Generator(1, 2, 3))
print("\ntranslator")
print(f"  T = exp(e1i + 2 e2i + 3 e3i) = {fmt(T)}")
print(f"  log(T) = {fmt(T.log())},  translation {fmt(T.getTranslation())}")
print(f"  T e0 ~T = {fmt(T.apply(Point()))}   (the point (1, 2, 3))")

# A motor: a screw motion, a quarter turn about z combined with a translation along x and z.
g = Motor.Generator(0.5 * math.pi, 0, 0, 1, 0, 2)
M = Motor.exp(g)
print("\nmotor")
print(f"  g = {fmt(g)}")
print(f"  M = exp(g) = {fmt(M)}")
print(f"  log(M) = {fmt(M.log())}")
print(f"  as a 4x4 matrix:\n{fmt(M.toTransformationMatrix())}")
# Motor(T, R) rotates, then translates; its logarithm is the twist of that screw.
print(f"  log(Motor(T, R)) = {fmt(Motor(T, R).log())}")

# The square root of a motor, exp(0.5 log M): applied twice it is M.
H = Motor.exp(0.5 * M.log())
print(f"\nH = exp(0.5 log M) = {fmt(H)}")
print(f"H * H = {fmt(H * H)}")
# exp(s log M) for s from 0 to 1 interpolates along the screw: the identity, then H, then M.
for s in np.linspace(0.0, 1.0, 5):
    Ms = Motor.exp(s * M.log())
    print(f"  s = {fmt(s)}: translation {fmt(Ms.getTranslation())}, angle {fmt(Ms.getRotor().angle())}")

# A dilator scales about the origin: D = exp(0.5 l e0i) = cosh(l / 2) + sinh(l / 2) e0i scales by e^l.
D = Dilator.exp(math.log(2.0))
print(f"\ndilator D = exp(0.5 log(2) e0i) = {fmt(D)},  log {fmt(D.log())},  scale {fmt(D.getScale())}")
