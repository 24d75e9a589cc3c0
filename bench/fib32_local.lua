-- fib(32) with statements and locals: the twin of fib32_local.dq.
local function fib(n)
  if n < 2 then return n end
  local a = fib(n - 1)
  local b = fib(n - 2)
  return a + b
end

print(fib(32))
