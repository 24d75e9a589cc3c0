# fib(32) with a body of one `return` of a conditional expression: the twin of fib32.dq.
def fib(n):
    return n if n < 2 else fib(n - 1) + fib(n - 2)


print(fib(32))
