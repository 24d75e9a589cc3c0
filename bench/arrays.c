/* Array work on 10^6 ints in plain C: the twin of arrays.dq (a native reference, not a
   target), the array grown by doubling as a push does. Built by bench/targets.sh with gcc -O2. */
#include <stdio.h>
#include <stdlib.h>

int main(void) {
  long n = 1000000, len = 0, cap = 16;
  long long *a = malloc(cap * sizeof *a);
  if (!a) return 1;
  for (long i = 0; i < n; ++i) {
    if (len == cap) {
      long long *grown = realloc(a, 2 * cap * sizeof *a);
      if (!grown) return 1;
      a = grown;
      cap *= 2;
    }
    a[len++] = i % 1000;
  }
  for (long i = 1; i < n; ++i) a[i] = (a[i] + a[i - 1]) % 1000003;
  long long sum = 0;
  for (long i = 0; i < n; ++i) sum += a[i];
  printf("%lld\n", sum);
  free(a);
  return 0;
}
