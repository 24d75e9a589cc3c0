-- Array work on 10^6 ints: the twin of arrays.dq (Lua's arrays count from 1; it has no sum).
local n = 1000000
local a = {}
for i = 0, n - 1 do a[#a + 1] = i % 1000 end
for i = 2, n do a[i] = (a[i] + a[i - 1]) % 1000003 end
local s = 0
for i = 1, #a do s = s + a[i] end
print(s)
