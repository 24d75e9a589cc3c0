# fib(32) written the usual way: the twin of fib32_if.dq.
def fib(n):
    if n < 2:
        return n
    return fib(n - 1) + fib(n - 2)


print(fib(32))
