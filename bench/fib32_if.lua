-- fib(32) written the usual way: the twin of fib32_if.dq.
local function fib(n)
  if n < 2 then return n end
  return fib(n - 1) + fib(n - 2)
end

print(fib(32))
