# Array work on 10^6 ints: the twin of arrays.dq.
n = 1000000
a = []
for i in range(n):
    a.append(i % 1000)
for i in range(1, n):
    a[i] = (a[i] + a[i - 1]) % 1000003
print(sum(a))
