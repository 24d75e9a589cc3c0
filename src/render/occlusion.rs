//! The exact painting order, as the order of what occludes what: a graph with an edge from
//! each item to each one in front of it where their projections overlap, painted in
//! topological order (ties in the order given, the painter's order of centroids). Only where
//! the graph has cycles (faces that cut through each other, a curve through a face, three
//! faces overlapping in a ring) is a binary space partition (`bsp`) needed, and it is made of
//! those items alone. A surface's faces mostly occlude nothing or only the faces of its far
//! side, so building the graph costs a few tests a face, and the order no more than a
//! sort, where one partition of all the faces of a convex surface would take a number of
//! levels proportional to their number. Layers over one another cost a test for each
//! overlapping pair, within a budget (`TESTS_PER_ITEM`) past which the order given stands.

use super::bsp::{self, Fragment, Scene, Tolerance};
use super::screen::{behind, bounds, fan, Grid, Shape};
use crate::algebra::Vec3;
use crate::guard::{Guard, Stop};
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// One item of the scene.
#[derive(Clone, Copy)]
enum Item<'a> {
    Face(usize, &'a [Vec3], bool),
    Segment(usize, Vec3, Vec3),
    Point(usize, Vec3),
}

impl Item<'_> {
    fn id(&self) -> usize {
        match *self {
            Item::Face(id, ..) | Item::Segment(id, ..) | Item::Point(id, _) => id,
        }
    }
    fn shape(&self) -> Shape<'_> {
        match *self {
            Item::Face(_, pts, _) => Shape::Face(pts),
            Item::Segment(_, a, b) => Shape::Segment(a, b),
            Item::Point(_, p) => Shape::Point(p),
        }
    }
    /// The nearest and farthest depths.
    fn depths(&self) -> (f64, f64) {
        let range = |it: &mut dyn Iterator<Item = f64>| {
            it.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), w| {
                (lo.min(w), hi.max(w))
            })
        };
        match *self {
            Item::Face(_, pts, _) => range(&mut pts.iter().map(|p| p.z)),
            Item::Segment(_, a, b) => (a.z.min(b.z), a.z.max(b.z)),
            Item::Point(_, p) => (p.z, p.z),
        }
    }
    fn is_face(&self) -> bool {
        matches!(self, Item::Face(..))
    }
    fn opaque(&self) -> bool {
        matches!(self, Item::Face(_, _, true))
    }
}

/// Work between questions to the guard.
const ITEMS_PER_CHECK: usize = 1024;
/// Pairs of overlapping items tested, on average, for each item (a surface's face overlaps
/// its neighbours and the faces of its far side; a stack of layers, every layer).
const TESTS_PER_ITEM: usize = 256;

/// The painting order of a scene, far to near (see the module's comment). `budget` bounds
/// the pieces the partitions of cycles may make.
pub(crate) fn order(
    scene: Scene,
    tol: Tolerance,
    budget: usize,
    guard: &Guard,
) -> Result<Vec<Fragment>, Stop> {
    let max_id = scene
        .faces
        .iter()
        .map(|f| f.0)
        .chain(scene.segments.iter().map(|s| s.0))
        .chain(scene.points.iter().map(|p| p.0))
        .chain(scene.opaque.iter().copied())
        .max();
    let Some(max_id) = max_id else {
        return Ok(Vec::new());
    };
    let mut opaque = vec![false; max_id + 1];
    for &id in &scene.opaque {
        opaque[id] = true;
    }
    let mut items: Vec<Item> = Vec::new();
    items.extend(
        scene
            .faces
            .iter()
            .map(|(id, pts)| Item::Face(*id, pts, opaque[*id])),
    );
    items.extend(
        scene
            .segments
            .iter()
            .map(|&(id, a, b)| Item::Segment(id, a, b)),
    );
    items.extend(scene.points.iter().map(|&(id, p)| Item::Point(id, p)));
    let edges = occlusions(&items, tol, guard)?;
    let components = strongly_connected(&edges, guard)?;
    let order = topological(&edges, &components, &items);
    let mut out = Vec::with_capacity(items.len());
    let mut budget = budget;
    for (n, c) in order.into_iter().enumerate() {
        if n % ITEMS_PER_CHECK == 0 {
            guard.check()?;
        }
        let members = components.members.get(c);
        if let [only] = members[..] {
            out.push(match items[only as usize] {
                Item::Face(id, ..) => Fragment::WholeFace { id },
                Item::Segment(id, ..) => Fragment::Segment {
                    id,
                    t0: 0.0,
                    t1: 1.0,
                },
                Item::Point(id, _) => Fragment::Point { id },
            });
            continue;
        }
        // A cycle: partitioned, its pieces in front of and behind one another.
        let mut part = Scene::default();
        for &k in members {
            match items[k as usize] {
                Item::Face(id, pts, o) => {
                    part.faces.push((id, pts.to_vec()));
                    if o {
                        part.opaque.push(id);
                    }
                }
                Item::Segment(id, a, b) => part.segments.push((id, a, b)),
                Item::Point(id, p) => part.points.push((id, p)),
            }
        }
        let pieces = bsp::order(part, tol, budget, guard)?;
        budget = budget.saturating_sub(pieces.len().saturating_sub(members.len()));
        out.extend(pieces);
    }
    Ok(out)
}

/// For each item, the items that must be painted after it: those in front of it where their
/// projections overlap. Curves and dots are ordered against translucent faces only (what
/// opaque faces hide is cut away, and curves do not hide one another).
fn occlusions(items: &[Item], tol: Tolerance, guard: &Guard) -> Result<Lists, Stop> {
    let boxes: Vec<[f64; 4]> = items
        .iter()
        .map(|it| match *it {
            Item::Face(_, pts, _) => bounds(pts.iter().copied()),
            Item::Segment(_, a, b) => bounds([a, b]),
            Item::Point(_, p) => bounds([p]),
        })
        .collect();
    let depths: Vec<(f64, f64)> = items.iter().map(Item::depths).collect();
    let grid = Grid::new(&boxes, guard)?;
    guard.reserve(items.len().saturating_mul(8))?;
    let mut pairs: Vec<(u32, u32)> = Vec::new();
    let mut seen = vec![u32::MAX; items.len()];
    let mut added = 0usize;
    // Pairs looked at between questions to the guard, and pairs tested in all: past the
    // budget (many layers over one another), the rest keep the order given.
    let mut visits = 0usize;
    let mut stopped: Option<Stop> = None;
    let mut tests_left = items
        .len()
        .saturating_mul(TESTS_PER_ITEM)
        .saturating_add(1 << 20);
    for (a, item) in items.iter().enumerate() {
        if a % ITEMS_PER_CHECK == 0 {
            guard.check()?;
            guard.reserve(added * 16)?;
            added = 0;
        }
        grid.visit(boxes[a], |b| {
            visits += 1;
            if visits.is_multiple_of(4096) && stopped.is_none() {
                stopped = guard.check().err();
            }
            // Each pair once, from its first item.
            if stopped.is_some() || tests_left == 0 || b <= a || seen[b] == a as u32 {
                return;
            }
            seen[b] = a as u32;
            let other = &items[b];
            let relevant = match (item.is_face(), other.is_face()) {
                (true, true) => true,
                (true, false) => !item.opaque(),
                (false, true) => !other.opaque(),
                (false, false) => false,
            };
            if !relevant || !super::screen::meets(boxes[a], boxes[b]) {
                return;
            }
            tests_left -= 1;
            let both_faces = item.is_face() && other.is_face();
            let t = if both_faces { tol.face } else { tol.line };
            let (ia, ib) = (depths[a], depths[b]);
            // Faces that meet only along an edge (a surface's neighbours, unless folded at
            // its outline) are settled by the separating axis alone.
            if both_faces && !overlap(item, other) {
                return;
            }
            let (a_behind, b_behind) = if ia.0 > ib.1 + t {
                // All of a is farther: it can only be behind b, where they overlap.
                (both_faces || overlap(item, other), false)
            } else if ib.0 > ia.1 + t {
                (false, both_faces || overlap(item, other))
            } else {
                (
                    behind(item.shape(), other.shape(), t),
                    behind(other.shape(), item.shape(), t),
                )
            };
            if a_behind {
                pairs.push((a as u32, b as u32));
                added += 1;
            }
            if b_behind {
                pairs.push((b as u32, a as u32));
                added += 1;
            }
        });
        if let Some(stop) = stopped {
            return Err(stop);
        }
    }
    Ok(Lists::of(items.len(), &pairs))
}

/// Lists of node numbers for nodes 0..n, one after another in one vector.
struct Lists {
    start: Vec<usize>,
    items: Vec<u32>,
}

impl Lists {
    /// The lists of successors of a graph's edges (from, to).
    fn of(n: usize, pairs: &[(u32, u32)]) -> Lists {
        let mut start = vec![0usize; n + 1];
        for &(a, _) in pairs {
            start[a as usize + 1] += 1;
        }
        for k in 0..n {
            start[k + 1] += start[k];
        }
        let mut fill = start.clone();
        let mut items = vec![0u32; pairs.len()];
        for &(a, b) in pairs {
            items[fill[a as usize]] = b;
            fill[a as usize] += 1;
        }
        Lists { start, items }
    }

    fn len(&self) -> usize {
        self.start.len() - 1
    }

    fn get(&self, k: usize) -> &[u32] {
        &self.items[self.start[k]..self.start[k + 1]]
    }
}

/// Whether two items' projections overlap in more than an edge or a point (for a face and a
/// curve or a dot: whether the curve or dot crosses the face's inside).
fn overlap(x: &Item, y: &Item) -> bool {
    // With depths far apart, "behind" of the one against the other at any depth difference
    // is the overlap itself: a test of the farther one behind the nearer with no tolerance
    // would do, but a separating axis is cheaper for two faces.
    match (x, y) {
        (Item::Face(_, p, _), Item::Face(_, q, _)) => {
            if convex(p) && convex(q) {
                polygons_overlap(p, q)
            } else {
                fan(p).any(|s| fan(q).any(|t| polygons_overlap(&s, &t)))
            }
        }
        _ => {
            let (near, far) = if x.depths().0 <= y.depths().0 {
                (x, y)
            } else {
                (y, x)
            };
            behind(far.shape(), near.shape(), 0.0)
        }
    }
}

/// Whether a polygon's projection is convex (every turn the same way, or none).
fn convex(p: &[Vec3]) -> bool {
    let n = p.len();
    let (mut left, mut right) = (false, false);
    for i in 0..n {
        let (a, b, c) = (p[i], p[(i + 1) % n], p[(i + 2) % n]);
        let turn = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
        left |= turn > 0.0;
        right |= turn < 0.0;
    }
    !(left && right)
}

/// Whether two convex polygons' projections share interior points (the separating axis
/// test: no edge of either separates them; touching along an edge does not count).
fn polygons_overlap(s: &[Vec3], t: &[Vec3]) -> bool {
    let scale = s
        .iter()
        .chain(t)
        .map(|p| p.x.abs().max(p.y.abs()))
        .fold(0.0, f64::max);
    let eps = 1e-9 * scale.max(1e-300);
    for poly in [s, t] {
        for e in 0..poly.len() {
            let (a, b) = (poly[e], poly[(e + 1) % poly.len()]);
            let n = (a.y - b.y, b.x - a.x);
            let len = (n.0 * n.0 + n.1 * n.1).sqrt();
            if len == 0.0 {
                continue;
            }
            let project = |q: &[Vec3]| {
                q.iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                        let v = n.0 * p.x + n.1 * p.y;
                        (lo.min(v), hi.max(v))
                    })
            };
            let (ps, pt) = (project(s), project(t));
            if ps.1 <= pt.0 + eps * len || pt.1 <= ps.0 + eps * len {
                return false;
            }
        }
    }
    true
}

/// The strongly connected components of a graph (Tarjan's algorithm, with an explicit
/// stack), and each node's component.
struct Components {
    members: Lists,
    of: Vec<usize>,
}

fn strongly_connected(edges: &Lists, guard: &Guard) -> Result<Components, Stop> {
    let n = edges.len();
    const NONE: usize = usize::MAX;
    let (mut index, mut low) = (vec![NONE; n], vec![0usize; n]);
    let mut on_stack = vec![false; n];
    let mut stack: Vec<usize> = Vec::new();
    let mut of = vec![NONE; n];
    let mut members = Lists {
        start: vec![0],
        items: Vec::with_capacity(n),
    };
    let mut next = 0;
    // The depth-first walk: (node, the next of its edges to follow).
    let mut walk: Vec<(usize, usize)> = Vec::new();
    for root in 0..n {
        if index[root] != NONE {
            continue;
        }
        if root % ITEMS_PER_CHECK == 0 {
            guard.check()?;
        }
        walk.push((root, 0));
        index[root] = next;
        low[root] = next;
        next += 1;
        stack.push(root);
        on_stack[root] = true;
        while let Some(&mut (v, ref mut e)) = walk.last_mut() {
            if let Some(&w) = edges.get(v).get(*e) {
                *e += 1;
                let w = w as usize;
                if index[w] == NONE {
                    index[w] = next;
                    low[w] = next;
                    next += 1;
                    stack.push(w);
                    on_stack[w] = true;
                    walk.push((w, 0));
                } else if on_stack[w] {
                    low[v] = low[v].min(index[w]);
                }
                continue;
            }
            walk.pop();
            if let Some(&(parent, _)) = walk.last() {
                low[parent] = low[parent].min(low[v]);
            }
            if low[v] == index[v] {
                let c = members.len();
                while let Some(w) = stack.pop() {
                    on_stack[w] = false;
                    of[w] = c;
                    members.items.push(w as u32);
                    if w == v {
                        break;
                    }
                }
                members.start.push(members.items.len());
            }
        }
    }
    Ok(Components { members, of })
}

/// The components in an order that keeps every edge (Kahn's algorithm), among those free to
/// go next the one with the first id.
fn topological(edges: &Lists, c: &Components, items: &[Item]) -> Vec<usize> {
    let m = c.members.len();
    let mut first_id = vec![usize::MAX; m];
    let mut incoming = vec![0usize; m];
    for v in 0..edges.len() {
        first_id[c.of[v]] = first_id[c.of[v]].min(items[v].id());
        for &w in edges.get(v) {
            if c.of[w as usize] != c.of[v] {
                incoming[c.of[w as usize]] += 1;
            }
        }
    }
    let mut ready: BinaryHeap<Reverse<(usize, usize)>> = (0..m)
        .filter(|&k| incoming[k] == 0)
        .map(|k| Reverse((first_id[k], k)))
        .collect();
    let mut order = Vec::with_capacity(m);
    while let Some(Reverse((_, k))) = ready.pop() {
        order.push(k);
        for &v in c.members.get(k) {
            for &w in edges.get(v as usize) {
                let cw = c.of[w as usize];
                if cw != k {
                    incoming[cw] -= 1;
                    if incoming[cw] == 0 {
                        ready.push(Reverse((first_id[cw], cw)));
                    }
                }
            }
        }
    }
    order
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::guard::InterruptHandle;

    fn guard() -> Guard {
        Guard::unbounded(InterruptHandle::default())
    }

    fn tol() -> Tolerance {
        Tolerance {
            face: 1e-9,
            line: 1e-9,
        }
    }

    fn square(x: f64, w: f64) -> Vec<Vec3> {
        vec![
            Vec3::new(x, 0.0, w),
            Vec3::new(x + 1.0, 0.0, w),
            Vec3::new(x + 1.0, 1.0, w),
            Vec3::new(x, 1.0, w),
        ]
    }

    fn ids(frags: &[Fragment]) -> Vec<usize> {
        frags.iter().map(Fragment::id).collect()
    }

    #[test]
    fn what_is_behind_is_painted_first_and_the_rest_in_the_order_given() {
        // 0 and 2 overlap, 2 behind 0; 1 is beside them.
        let scene = Scene {
            faces: vec![
                (0, square(0.0, 1.0)),
                (1, square(5.0, 9.0)),
                (2, square(0.5, 2.0)),
            ],
            ..Scene::default()
        };
        let out = order(scene, tol(), 100, &guard()).unwrap();
        assert_eq!(ids(&out), vec![1, 2, 0]);
    }

    #[test]
    fn faces_sharing_an_edge_do_not_occlude_each_other() {
        let (s, t) = (square(0.0, 1.0), square(1.0, 5.0));
        assert!(!polygons_overlap(&s, &t));
        assert!(!polygons_overlap(&[s[0], s[1], s[2]], &[t[0], t[1], t[2]]));
        assert!(polygons_overlap(
            &[s[0], s[1], s[2]],
            &[s[0], Vec3::new(0.5, 0.0, 0.0), s[2]]
        ));
        // A bow tie (a folded quad) is not convex.
        assert!(convex(&s));
        assert!(!convex(&[s[0], s[2], s[1], s[3]]));
    }

    #[test]
    fn a_cycle_is_partitioned() {
        // Two faces cutting through each other, and a segment through one.
        let a = vec![
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(1.0, 0.0, 2.0),
            Vec3::new(1.0, 1.0, 2.0),
            Vec3::new(0.0, 1.0, 0.0),
        ];
        let scene = Scene {
            faces: vec![(0, a), (1, square(0.0, 1.0))],
            segments: vec![(2, Vec3::new(0.1, 0.5, 0.5), Vec3::new(0.9, 0.5, 1.5))],
            ..Scene::default()
        };
        let out = order(scene, tol(), 100, &guard()).unwrap();
        // Each face split once, the segment once (or more) where it passes through them.
        let faces = out
            .iter()
            .filter(|f| matches!(f, Fragment::Face { .. } | Fragment::WholeFace { .. }))
            .count();
        let segments = out
            .iter()
            .filter(|f| matches!(f, Fragment::Segment { .. }))
            .count();
        assert!(faces >= 3, "{out:?}");
        assert!(segments >= 2, "{out:?}");
    }

    /// The depth at (x, y) of a face (a fan of triangles), if it covers the point.
    fn depth_at(pts: &[Vec3], x: f64, y: f64) -> Option<f64> {
        for i in 1..pts.len() - 1 {
            let (a, b, c) = (pts[0], pts[i], pts[i + 1]);
            let area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
            if area.abs() < 1e-12 {
                continue;
            }
            let wa = ((b.x - x) * (c.y - y) - (b.y - y) * (c.x - x)) / area;
            let wb = ((c.x - x) * (a.y - y) - (c.y - y) * (a.x - x)) / area;
            let wc = 1.0 - wa - wb;
            if wa > 1e-9 && wb > 1e-9 && wc > 1e-9 {
                return Some(wa * a.z + wb * b.z + wc * c.z);
            }
        }
        None
    }

    /// A small deterministic generator (the test needs no crate).
    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// Sample points where the fragments covering them are not painted far to near (each
    /// later one nearer or equal), or where the last painted is not the nearest input face.
    fn misordered(out: &[Fragment], faces: &[(usize, Vec<Vec3>)]) -> usize {
        let mut bad = 0;
        for sx in 0..40 {
            for sy in 0..40 {
                let (x, y) = ((sx as f64 + 0.37) / 40.0, (sy as f64 + 0.61) / 40.0);
                let depths: Vec<f64> = out
                    .iter()
                    .filter_map(|f| match f {
                        Fragment::Face { pts, .. } => depth_at(pts, x, y),
                        Fragment::WholeFace { id } => depth_at(&faces[*id].1, x, y),
                        _ => None,
                    })
                    .collect();
                let truth = faces
                    .iter()
                    .filter_map(|(_, p)| depth_at(p, x, y))
                    .fold(f64::INFINITY, f64::min);
                let ordered = depths.windows(2).all(|w| w[1] <= w[0] + 1e-9);
                let nearest_last = depths.last().is_none_or(|&d| (d - truth).abs() < 1e-6);
                if !(ordered && nearest_last) {
                    bad += 1;
                }
            }
        }
        bad
    }

    #[test]
    fn random_triangles_that_cut_through_each_other_are_painted_in_a_true_order() {
        let mut rng = Lcg(7);
        let mut wrong_by_id = 0;
        for _ in 0..20 {
            let faces: Vec<(usize, Vec<Vec3>)> = (0..12)
                .map(|id| {
                    let tri = (0..3)
                        .map(|_| Vec3::new(rng.next(), rng.next(), rng.next() * 2.0))
                        .collect();
                    (id, tri)
                })
                .collect();
            let scene = Scene {
                faces: faces.clone(),
                ..Scene::default()
            };
            let out = order(scene.clone(), tol(), 10_000, &guard()).unwrap();
            assert_eq!(misordered(&out, &faces), 0);
            // The oracle can tell: painted in the order given, the same faces are wrong.
            wrong_by_id += misordered(&bsp::order(scene, tol(), 0, &guard()).unwrap(), &faces);
        }
        assert!(wrong_by_id > 0);
    }

    #[test]
    fn a_warped_quad_crossing_a_flat_one_is_painted_in_a_true_order() {
        // A saddle quad (corners up and down by 0.3) over a flat square at depth 0.
        let flat = vec![
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(1.0, 1.0, 0.0),
            Vec3::new(0.0, 1.0, 0.0),
        ];
        let saddle = vec![
            Vec3::new(0.0, 0.0, 0.3),
            Vec3::new(1.0, 0.0, -0.3),
            Vec3::new(1.0, 1.0, 0.3),
            Vec3::new(0.0, 1.0, -0.3),
        ];
        for faces in [
            vec![(0, flat.clone()), (1, saddle.clone())],
            vec![(0, saddle), (1, flat)],
        ] {
            let scene = Scene {
                faces: faces.clone(),
                ..Scene::default()
            };
            let out = order(scene, tol(), 100, &guard()).unwrap();
            assert_eq!(misordered(&out, &faces), 0, "{out:?}");
        }
    }

    #[test]
    fn tarjan_finds_the_cycles() {
        // 0 → 1 → 2 → 0, 2 → 3.
        let edges = Lists::of(4, &[(0, 1), (1, 2), (2, 0), (2, 3)]);
        let c = strongly_connected(&edges, &guard()).unwrap();
        assert_eq!(c.members.len(), 2);
        assert_eq!(c.of[0], c.of[1]);
        assert_eq!(c.of[1], c.of[2]);
        assert_ne!(c.of[2], c.of[3]);
    }
}
