# fib(32) with statements and locals: the twin of fib32_local.dq.
def fib(n):
    if n < 2:
        return n
    a = fib(n - 1)
    b = fib(n - 2)
    return a + b


print(fib(32))
