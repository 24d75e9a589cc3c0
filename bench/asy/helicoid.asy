// The helicoid of examples/helicoid.dq, drawn by Asymptote with hand-written dual
// numbers, quaternions and dual quaternions: the line Ox screwed again and again about
// Oz by the dual angle Θ = π/40 + (π/80)ε. For the benchmark in bench/asy only; the
// arithmetic follows DQ's (src/algebra), so both print the same final L, P1 and P2.
import three;
import graph3;

// ---- dual numbers a + bε ---------------------------------------------------------
struct Dual {
  real a, b;
}
Dual dual(real a, real b=0) { Dual z; z.a=a; z.b=b; return z; }
Dual operator +(Dual x, Dual y) { return dual(x.a+y.a, x.b+y.b); }
Dual operator -(Dual x, Dual y) { return dual(x.a-y.a, x.b-y.b); }
Dual operator -(Dual x) { return dual(-x.a, -x.b); }
Dual operator *(Dual x, Dual y) { return dual(x.a*y.a, x.a*y.b+x.b*y.a); }
Dual operator *(Dual x, real s) { return dual(x.a*s, x.b*s); }
Dual conj(Dual z) { return dual(z.a, -z.b); }
Dual sin(Dual z) { return dual(sin(z.a), z.b*cos(z.a)); }   // sin a + b cos a ε
Dual cos(Dual z) { return dual(cos(z.a), -z.b*sin(z.a)); }  // cos a − b sin a ε

// ---- quaternions w + xi + yj + zk -------------------------------------------------
struct Quaternion {
  real w, x, y, z;
}
Quaternion quaternion(real w, real x, real y, real z) {
  Quaternion q; q.w=w; q.x=x; q.y=y; q.z=z; return q;
}
Quaternion quaternion(real w, triple v) { return quaternion(w, v.x, v.y, v.z); }
triple vec(Quaternion q) { return (q.x, q.y, q.z); }
Quaternion operator +(Quaternion p, Quaternion q) {
  return quaternion(p.w+q.w, p.x+q.x, p.y+q.y, p.z+q.z);
}
Quaternion operator -(Quaternion p, Quaternion q) {
  return quaternion(p.w-q.w, p.x-q.x, p.y-q.y, p.z-q.z);
}
Quaternion operator -(Quaternion q) { return quaternion(-q.w, -q.x, -q.y, -q.z); }
Quaternion operator *(Quaternion q, real s) { return quaternion(q.w*s, q.x*s, q.y*s, q.z*s); }
// The Hamilton product pq = (p₀q₀ − (p, q)) + p₀q + q₀p + p × q.
Quaternion operator *(Quaternion p, Quaternion q) {
  return quaternion(p.w*q.w - p.x*q.x - p.y*q.y - p.z*q.z,
                    p.w*q.x + p.x*q.w + p.y*q.z - p.z*q.y,
                    p.w*q.y - p.x*q.z + p.y*q.w + p.z*q.x,
                    p.w*q.z + p.x*q.y - p.y*q.x + p.z*q.w);
}
Quaternion conj(Quaternion q) { return quaternion(q.w, -q.x, -q.y, -q.z); }

// ---- dual quaternions q + q°ε -----------------------------------------------------
struct DualQuaternion {
  Quaternion q, qo;
}
DualQuaternion dualquaternion(Quaternion q, Quaternion qo) {
  DualQuaternion Q; Q.q=q; Q.qo=qo; return Q;
}
DualQuaternion operator +(DualQuaternion P, DualQuaternion Q) {
  return dualquaternion(P.q+Q.q, P.qo+Q.qo);
}
DualQuaternion operator -(DualQuaternion P, DualQuaternion Q) {
  return dualquaternion(P.q-Q.q, P.qo-Q.qo);
}
// PQ = pq + (pq° + p°q)ε.
DualQuaternion operator *(DualQuaternion P, DualQuaternion Q) {
  return dualquaternion(P.q*Q.q, P.q*Q.qo + P.qo*Q.q);
}
// αQ = αq + (αq° + α°q)ε for the dual number α + α°ε.
DualQuaternion operator *(Dual a, DualQuaternion Q) {
  return dualquaternion(Q.q*a.a, Q.qo*a.a + Q.q*a.b);
}
// Q + α: the dual number added to the scalar parts.
DualQuaternion operator +(DualQuaternion Q, Dual a) {
  return dualquaternion(Q.q + quaternion(a.a, 0, 0, 0), Q.qo + quaternion(a.b, 0, 0, 0));
}
DualQuaternion conj(DualQuaternion Q) { return dualquaternion(conj(Q.q), conj(Q.qo)); }  // Q*
DualQuaternion dagger(DualQuaternion Q) { return dualquaternion(conj(Q.q), -conj(Q.qo)); } // Q†

// ---- geometry ---------------------------------------------------------------------
DualQuaternion screw(triple v, triple m) {
  return dualquaternion(quaternion(0, v), quaternion(0, m));
}
// The affine point 1 + pε (DQ's point(); three.asy already has a point(triple)).
DualQuaternion dqpoint(triple p) { return dualquaternion(quaternion(1, O), quaternion(0, p)); }
// (Componentwise division: asy's triple/real multiplies by the reciprocal, DQ divides.)
triple div(triple v, real w) { return (v.x/w, v.y/w, v.z/w); }
triple topoint(DualQuaternion P) { return div(vec(P.qo), P.q.w); }
triple line_dir(DualQuaternion L) { return vec(L.q); }
triple line_point(DualQuaternion L) {
  triple v=vec(L.q);
  return div(cross(v, vec(L.qo)), dot(v, v));
}
// The motor Λ = cos(Θ/2) + sin(Θ/2)A (A a unit line).
DualQuaternion motor(Dual Theta, DualQuaternion A) {
  Dual h=Theta*0.5;
  return sin(h)*A + cos(h);
}
typedef DualQuaternion ScrewMotion(DualQuaternion);
// L ↦ ΛLΛ*.
ScrewMotion LineSandwichFormula(DualQuaternion A, Dual Theta) {
  DualQuaternion M=motor(Theta, A), Mc=conj(M);
  return new DualQuaternion(DualQuaternion L) { return M*L*Mc; };
}
// P ↦ ΛPΛ†.
ScrewMotion PointSandwichFormula(DualQuaternion A, Dual Theta) {
  DualQuaternion M=motor(Theta, A), Md=dagger(M);
  return new DualQuaternion(DualQuaternion P) { return M*P*Md; };
}
// The Cartesian point p moved by Λ: topoint(Λ(1 + pε)Λ†).
triple transform(DualQuaternion M, triple p) {
  DualQuaternion P=dqpoint(p);
  return topoint(M*P*dagger(M));
}

// Full-precision output in DQ's format, so the two programs' lines can be compared.
string str(real x) { return string(x, 17); }
string str(triple p) { return "(" + str(p.x) + "," + str(p.y) + "," + str(p.z) + ")"; }
string term(real x, string unit) { return (x < 0 ? "-" : "+") + str(abs(x)) + unit; }
string str(Quaternion q) {
  return "(" + str(q.w) + term(q.x, "i") + term(q.y, "j") + term(q.z, "k") + ")";
}
string str(DualQuaternion Q) { return str(Q.q) + "+" + str(Q.qo) + "ε"; }

// ---- the figure (as examples/helicoid.dq) -----------------------------------------
size(500, 500);
currentprojection=orthographic(6, 2.5, 4.5);

DualQuaternion L=screw(X, O);              // the line Ox:  v = (1,0,0), m = 0
DualQuaternion A=screw(Z, cross(O, Z));    // the axis Oz
Dual Theta=dual(pi/40, pi/80);             // turn π/40, slide π/80 per step

ScrewMotion LineMotion=LineSandwichFormula(A, Theta);
ScrewMotion PointMotion=PointSandwichFormula(A, Theta);

DualQuaternion P1=dqpoint(X);                // P₁ = 1 + iε
DualQuaternion P2=dqpoint(-X);               // P₂ = 1 − iε
triple[] helix1={topoint(P1)}, helix2={topoint(P2)};

int n=80;                                  // 80 steps: one full turn, rising π
for(int s=0; s <= n; ++s) {
  // The segment P₂P₁ of the current position of L.
  triple p0=line_point(L), v=line_dir(L);
  draw((p0-v)--(p0+v), gray(0.35)+linewidth(0.6));
  if(s == n) break;
  L=LineMotion(L);
  P1=PointMotion(P1);
  P2=PointMotion(P2);
  helix1.push(topoint(P1));
  helix2.push(topoint(P2));
}

// The surface the positions sweep: the point uX screwed by Θ = t + (t/2)ε.
triple helicoid(pair tu) { return transform(motor(dual(tu.x, tu.x/2), A), tu.y*X); }
draw(surface(helicoid, (0, -1), (2pi, 1), 80, 8), paleblue+opacity(0.5));

draw(graph(helix1), blue+linewidth(1.5));
draw(graph(helix2), blue+linewidth(1.5));
draw((0, 0, -0.3)--(0, 0, 3.8), black+linewidth(1), Arrow3);   // the axis A = Oz
label("$A$", (0, 0, 3.8), N);
dot(topoint(P1), red+linewidth(1.2));
dot(topoint(P2), red+linewidth(1.2));
label("$P_1$", X, S);
label("$P_2$", -X, S);
label("$P_1'$", topoint(P1), E);
label("$P_2'$", topoint(P2), W);
dot(X, red+linewidth(1.2));
dot(-X, red+linewidth(1.2));
write("after " + string(n) + " steps: L = " + str(L));
write("P1 at " + str(topoint(P1)) + "  P2 at " + str(topoint(P2)));
