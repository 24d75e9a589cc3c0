# Kepler's equation by Newton's method over a Lehmer generator: the twin of kepler.dq.
import math

seed = 1
e = 0.3
total = 0.0
for n in range(200000):
    seed = 48271 * seed % 2147483647
    M = 2 * math.pi * seed / 2147483647
    E = M
    for k in range(5):
        E -= (E - e * math.sin(E) - M) / (1 - e * math.cos(E))
    total += math.sqrt(1 + E)
print("%.9f" % total)
