/* 2,000,000 screw motions of a point, P = M*P*Md, in plain C: the twin of screw2m.dq.
   The products are written out as DQ's algebra core (src/algebra) writes them, the same
   operations in the same order; the result is printed so the loop cannot be dropped.
   Built by bench/targets.sh with gcc -O2. */
#include <math.h>
#include <stdio.h>

typedef struct { double w, x, y, z; } quat;
typedef struct { quat q, qo; } dualquat; /* q + qo ε */

static quat quat_mul(quat p, quat q) {
  return (quat){
      p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z,
      p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y,
      p.w * q.y - p.x * q.z + p.y * q.w + p.z * q.x,
      p.w * q.z + p.x * q.y - p.y * q.x + p.z * q.w,
  };
}

static quat quat_add(quat p, quat q) {
  return (quat){p.w + q.w, p.x + q.x, p.y + q.y, p.z + q.z};
}

/* (p + p°ε)(q + q°ε) = pq + (pq° + p°q)ε */
static dualquat dualquat_mul(dualquat a, dualquat b) {
  return (dualquat){quat_mul(a.q, b.q), quat_add(quat_mul(a.q, b.qo), quat_mul(a.qo, b.q))};
}

int main(void) {
  /* M = motor(dual(pi/40, pi/80), A) = sin(Θ/2) A + cos(Θ/2) with A = line((1,0,0), (0,0,1))
     = k - j ε; for Θ/2 = h + h° ε: sin = sin h + h° cos h ε, cos = cos h - h° sin h ε. */
  double h = M_PI / 40 * 0.5, ho = M_PI / 80 * 0.5;
  double s = sin(h), c = cos(h);
  dualquat m = {{c, 0, 0, s}, {ho * -s, 0, -s, ho * c}};
  /* M† = q* - q°* ε */
  dualquat md = {{m.q.w, -m.q.x, -m.q.y, -m.q.z}, {-m.qo.w, m.qo.x, m.qo.y, m.qo.z}};
  dualquat p = {{1, 0, 0, 0}, {0, 2, 0, 0}}; /* point((2, 0, 0)) = 1 + (2i)ε */
  for (long n = 0; n < 2000000; ++n) p = dualquat_mul(dualquat_mul(m, p), md);
  printf("(%.12f,%.12f,%.12f)\n", p.qo.x / p.q.w, p.qo.y / p.q.w, p.qo.z / p.q.w);
  return 0;
}
