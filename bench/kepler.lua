-- Kepler's equation by Newton's method over a Lehmer generator: the twin of kepler.dq.
local sin, cos, sqrt = math.sin, math.cos, math.sqrt
local seed = 1
local e = 0.3
local total = 0.0
for n = 0, 200000 - 1 do
  seed = 48271 * seed % 2147483647
  local M = 2 * math.pi * seed / 2147483647
  local E = M
  for k = 0, 4 do
    E = E - (E - e * sin(E) - M) / (1 - e * cos(E))
  end
  total = total + sqrt(1 + E)
end
print(string.format("%.9f", total))
