/* Kepler's equation by Newton's method over a Lehmer generator, in plain C: the twin of
   kepler.dq, the same operations in the same order (a native reference, not a target).
   Built by bench/targets.sh with gcc -O2. */
#include <math.h>
#include <stdio.h>

int main(void) {
  long long seed = 1;
  double e = 0.3, total = 0;
  for (int n = 0; n < 200000; ++n) {
    seed = 48271 * seed % 2147483647;
    double M = 2 * M_PI * (double)seed / 2147483647;
    double E = M;
    for (int k = 0; k < 5; ++k) E -= (E - e * sin(E) - M) / (1 - e * cos(E));
    total += sqrt(1 + E);
  }
  printf("%.9f\n", total);
  return 0;
}
