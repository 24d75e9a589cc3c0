// 2-D shapes and positions along them; paths2d.out is asy 2.85's output of this file.
// Values rounded to 12 digits: the last of asy's 15 depend on the order of rounding.
real r(real x) { return round(x * 1e12) / 1e12; }
pair r(pair z) { return (r(z.x), r(z.y)); }
write(length(unitcircle));
for (int i = 0; i < 4; ++i) write(r(point(unitcircle, i)));
write(r(point(unitcircle, 0.5)));
write(r(arclength(unitcircle)));
write(r(dir(unitcircle, 0.5)));
write(r(dir((0,0)--(1,0)--(1,1), 1)));
write(r(relpoint(unitcircle, 0.125)));
path a = arc((0,0), 2, 30, -45);
write(length(a));
write(r(point(a, 0)));
write(point(a, length(a)));
write(r(arclength(a)));
write(r(point(arc((1,1), 1, 0, 90), 1)));
write(length(arc((0,0), 1, 45, 315)));
write(r(point(arc((0,0), 1, 45, 315, CW), 1)));
write(r(point(arc((0,0), (2,0), (0,5)), 1)));
write(r(point(circle((1,2), 3), 1)));
write(r(point(ellipse((1,2), 3, 0.5), 2)));
write(r(arclength(polygon(6))));
write(length(polygon(5)));
write(r(point(polygon(4), 1)));
write(r(point(box((1,2), (3,5)), 3)));
write(r(arclength(unitsquare)));
write(cyclic(unitsquare));
write(cyclic(arc((0,0), 1, 0, 90)));

// Crossings, rounded to 9 digits: asy finds them to about 1e-11.
real r9(real x) { return round(x * 1e9) / 1e9; }
void crossings(pair[] zs) {
  write(zs.length);
  for (pair z : zs) write((r9(z.x), r9(z.y)));
}
crossings(intersectionpoints(unitcircle, (-2,0)--(2,0)));
crossings(intersectionpoints((-2,0)--(2,0), unitcircle));
crossings(intersectionpoints(circle((0,0),1), circle((1,0),1)));
crossings(intersectionpoints((0,0)--(1,1), (0,1)--(1,0)));
crossings(intersectionpoints((0,0)--(1,1), (0,2)--(1,3)));
crossings(intersectionpoints(unitsquare, (0.5,-1)--(0.5,2)));
crossings(intersectionpoints((0,0)..(1,1)..(2,0), (0,0.5)--(2,0.5)));
crossings(intersectionpoints(unitcircle, (0,0)--(1,0)));
crossings(intersectionpoints(ellipse((0,0),2,1), (0,-2)--(0,2)));
crossings(intersectionpoints((0,0)--(1,1), (1,1)--(2,0)));
crossings(intersectionpoints(polygon(5), rotate(36)*polygon(5)));
// A one-point path meets a path where it lies on it.
crossings(intersectionpoints((1,0), unitcircle));
crossings(intersectionpoints(unitcircle, (0,1)));
crossings(intersectionpoints((0.5,0), unitcircle));
crossings(intersectionpoints((1,1), (1,1)));
