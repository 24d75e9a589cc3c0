# fib(32) as an anonymous function held in a variable: the twin of fib32_closure.dq (a Python
# lambda holds one expression, so the body is a conditional expression here).
fib = lambda n: n if n < 2 else fib(n - 1) + fib(n - 2)

print(fib(32))
