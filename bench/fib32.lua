-- fib(32) with a body of one `return` of a conditional expression: the twin of fib32.dq
-- (Lua's conditional expression is `c and x or y`; x = n is never false here).
local function fib(n)
  return n < 2 and n or fib(n - 1) + fib(n - 2)
end

print(fib(32))
