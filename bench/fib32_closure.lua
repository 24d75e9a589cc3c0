-- fib(32) as an anonymous function held in a variable: the twin of fib32_closure.dq.
local fib
fib = function(n)
  if n < 2 then return n end
  return fib(n - 1) + fib(n - 2)
end

print(fib(32))
