// graph.asy's graph(): the nodes asy 2.85 writes for each form (graphs.out is its output).
import graph;
real f(real x) {return x^2;}
path g = graph(f, 0, 1, 4);
for (int i = 0; i <= length(g); ++i) write(point(g, i));
write(length(graph(f, 0, 1)));
path h = graph(f, 0, 1, 4, operator ..);
write(point(h, 0.5));
write(point(h, 2.25));
write(point(graph(f, 0, 1, 4, join=operator --), 0.5));
pair z(real t) {return (cos(t), sin(t));}
path c = graph(z, 0, pi, 2);
write(point(c, 1), point(c, 2));
real X(real t) {return 2t;}
real Y(real t) {return t^3;}
write(point(graph(X, Y, -1, 1, 2), 0));
path d = graph(new real[] {1, 2, 3}, new real[] {4, 5, 7});
write(length(d));
write(point(d, 2));
path e = graph(new pair[] {(0, 0), (1, 1), (2, 0)}, operator ..);
write(point(e, 1), point(e, 1.25));
scale(Linear, Log);
path l = graph(f, 1, 10, 3);
write(point(l, 0), point(l, 3));
scale(Log, Log);
path ll = graph(f, 1, 100, 2);
write(point(ll, 1));
write(point(graph(new real[] {10, 1000}, new real[] {0.1, 10}), 1));
// erase() forgets the scales, as asy's does.
erase();
write(point(graph(new real[] {10, 1000}, new real[] {0.1, 10}), 1));
