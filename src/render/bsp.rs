//! An exact back-to-front order of faces, curve segments and points (a binary space
//! partition). Everything is in *screen space*: x and y as projected and a depth `w` made
//! affine (see `screen`), so that the view is along +w, planes stay planes and the order
//! is the painter's order of Fuchs, Kedem and Naylor (1980): at each face's plane, what
//! lies on its far side is painted first, then what lies on the plane, then its near side.
//! Faces and segments that straddle a plane are split there, so faces that cut through
//! each other, and curves that pass through faces, are ordered piece by piece.
//!
//! The partition is built and walked in one pass with an explicit stack (no recursion to
//! overflow), and gives up splitting past a budget of pieces: what is left is painted in
//! the order given (the painter's order of centroids), so a pathological scene costs at
//! most a bounded number of times its input.

use super::screen::{behind, bounds, fan, meets, Grid, Shape};
use crate::algebra::Vec3;
use crate::guard::{Guard, Stop};

/// What is ordered: faces (a warped one is split into its fan's triangles first), straight
/// segments and points, each with an `id` that is its place in the fallback order (ids are
/// small: indices into the caller's table). `opaque` lists the ids of opaque faces, whose
/// order against segments and points does not matter (the caller hides what they hide).
#[derive(Clone, Debug, Default)]
pub(crate) struct Scene {
    pub faces: Vec<(usize, Vec<Vec3>)>,
    pub segments: Vec<(usize, Vec3, Vec3)>,
    pub points: Vec<(usize, Vec3)>,
    pub opaque: Vec<usize>,
}

/// A piece of the input, in painting order.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Fragment {
    /// Face `id` or a piece of it.
    Face {
        id: usize,
        pts: Vec<Vec3>,
    },
    /// Face `id` whole, as given.
    WholeFace {
        id: usize,
    },
    /// The part of segment `id` from parameter `t0` to `t1` (0 and 1 are its ends).
    Segment {
        id: usize,
        t0: f64,
        t1: f64,
    },
    Point {
        id: usize,
    },
}

#[cfg(test)]
impl Fragment {
    /// The id of the item it is (a piece of).
    pub(crate) fn id(&self) -> usize {
        match self {
            Fragment::Face { id, .. }
            | Fragment::WholeFace { id }
            | Fragment::Segment { id, .. }
            | Fragment::Point { id } => *id,
        }
    }
}

/// How close to a plane counts as on it: for faces (to rounding and flatness) and for
/// segments and points (curves drawn on a surface lie on it only to its faces' flatness).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Tolerance {
    pub face: f64,
    pub line: f64,
}

/// Work between questions to the guard.
const STEPS_PER_CHECK: usize = 1024;
/// Faces whose planes are tried as a split, and faces each is scored against.
const CANDIDATES: usize = 5;
const SCORED: usize = 128;

/// A plane n·p = c with a unit normal.
#[derive(Clone, Copy, Debug)]
struct Plane {
    n: Vec3,
    c: f64,
}

impl Plane {
    /// The plane of a polygon by Newell's method (robust for a slightly warped quad),
    /// through its centroid; `None` for a polygon of no area.
    fn of(pts: &[Vec3]) -> Option<Plane> {
        let mut n = Vec3::ZERO;
        let mut centre = Vec3::ZERO;
        for (i, &a) in pts.iter().enumerate() {
            let b = pts[(i + 1) % pts.len()];
            n += Vec3::new(
                (a.y - b.y) * (a.z + b.z),
                (a.z - b.z) * (a.x + b.x),
                (a.x - b.x) * (a.y + b.y),
            );
            centre += a;
        }
        let n = n.try_unit()?;
        let centre = centre * (1.0 / pts.len() as f64);
        let c = n.dot(centre);
        c.is_finite().then_some(Plane { n, c })
    }

    fn distance(&self, p: Vec3) -> f64 {
        self.n.dot(p) - self.c
    }

    /// Whether the viewer (at w = -∞) is on the plane's positive side; `None` for a plane
    /// seen edge on, whose two sides do not overlap on screen.
    fn viewer_in_front(&self) -> Option<bool> {
        if self.n.z.abs() < 1e-12 {
            None
        } else {
            Some(self.n.z < 0.0)
        }
    }
}

/// Where something lies with respect to a plane.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Side {
    On,
    Front,
    Back,
    Both,
}

fn side_of(distances: impl Iterator<Item = f64>, tol: f64) -> Side {
    let (mut front, mut back) = (false, false);
    for d in distances {
        // A distance that is not a number puts the item nowhere in particular: on.
        if d > tol {
            front = true;
        } else if d < -tol {
            back = true;
        }
    }
    match (front, back) {
        (false, false) => Side::On,
        (true, false) => Side::Front,
        (false, true) => Side::Back,
        (true, true) => Side::Both,
    }
}

/// A polygon cut by a plane: its part in front and its part behind (Sutherland–Hodgman
/// against each half-space; vertices within `tol` of the plane go to both).
fn split_polygon(pts: &[Vec3], plane: &Plane, tol: f64) -> (Vec<Vec3>, Vec<Vec3>) {
    let d: Vec<f64> = pts.iter().map(|&p| plane.distance(p)).collect();
    let (mut front, mut back) = (Vec::new(), Vec::new());
    for i in 0..pts.len() {
        let j = (i + 1) % pts.len();
        let (a, b, da, db) = (pts[i], pts[j], d[i], d[j]);
        if da >= -tol {
            front.push(a);
        }
        if da <= tol {
            back.push(a);
        }
        if (da > tol && db < -tol) || (da < -tol && db > tol) {
            let t = da / (da - db);
            let p = a + (b - a) * t;
            front.push(p);
            back.push(p);
        }
    }
    (front, back)
}

/// A segment's part still to place: segment `id` from `t0` to `t1`, with its end points.
#[derive(Clone, Copy, Debug)]
struct SegPart {
    id: usize,
    t0: f64,
    t1: f64,
    a: Vec3,
    b: Vec3,
}

/// Items still to order (one subtree of the partition).
#[derive(Default)]
struct Task {
    faces: Vec<(usize, Vec<Vec3>)>,
    segments: Vec<SegPart>,
    points: Vec<(usize, Vec3)>,
}

enum Work {
    Order(Task),
    Emit(Vec<Fragment>),
}

/// The painting order of a scene, far to near. At most `budget` pieces are made by
/// splitting; past it, what is left is painted by id.
pub(crate) fn order(
    scene: Scene,
    tol: Tolerance,
    budget: usize,
    guard: &Guard,
) -> Result<Vec<Fragment>, Stop> {
    // A face warped beyond the tolerance (a quad of a doubly curved surface) is not in one
    // plane: its two triangles are, and go in its place. Then every item is numbered again
    // 0.., in the order of the ids given, so that each piece has an id of its own (the split
    // avoidance tracks items by id) and the tables are as long as the scene; the ids given
    // come back on the way out.
    let opaque: std::collections::HashSet<usize> = scene.opaque.iter().copied().collect();
    let mut faces: Vec<(usize, Vec<Vec3>)> = Vec::with_capacity(scene.faces.len());
    for (id, pts) in scene.faces {
        let flat =
            Plane::of(&pts).is_none_or(|p| pts.iter().all(|&q| p.distance(q).abs() <= tol.face));
        if flat || pts.len() <= 3 {
            faces.push((id, pts));
        } else {
            faces.extend(fan(&pts).map(|t| (id, t.to_vec())));
        }
    }
    let mut keys: Vec<(usize, u8, usize)> = Vec::new();
    keys.extend(faces.iter().enumerate().map(|(k, f)| (f.0, 0, k)));
    keys.extend(scene.segments.iter().enumerate().map(|(k, s)| (s.0, 1, k)));
    keys.extend(scene.points.iter().enumerate().map(|(k, p)| (p.0, 2, k)));
    keys.sort_unstable();
    let given: Vec<usize> = keys.iter().map(|k| k.0).collect();
    let mut renumbered = Scene::default();
    let mut faces: Vec<Option<(usize, Vec<Vec3>)>> = faces.into_iter().map(Some).collect();
    for (new, &(id, kind, k)) in keys.iter().enumerate() {
        match kind {
            0 => {
                if let Some((_, pts)) = faces[k].take() {
                    renumbered.faces.push((new, pts));
                    if opaque.contains(&id) {
                        renumbered.opaque.push(new);
                    }
                }
            }
            1 => {
                let (_, a, b) = scene.segments[k];
                renumbered.segments.push((new, a, b));
            }
            _ => renumbered.points.push((new, scene.points[k].1)),
        }
    }
    let scene = renumbered;
    let mut overlaps = Overlaps::of(&scene, guard)?;
    let segments = scene
        .segments
        .into_iter()
        .map(|(id, a, b)| SegPart {
            id,
            t0: 0.0,
            t1: 1.0,
            a,
            b,
        })
        .collect();
    let mut stack = vec![Work::Order(Task {
        faces: scene.faces,
        segments,
        points: scene.points,
    })];
    let mut out = Vec::new();
    let mut made = 0usize;
    let mut steps = 0usize;
    while let Some(work) = stack.pop() {
        steps += 1;
        if steps.is_multiple_of(STEPS_PER_CHECK) {
            guard.check()?;
        }
        let task = match work {
            Work::Emit(frags) => {
                out.extend(frags);
                continue;
            }
            Work::Order(task) => task,
        };
        let splitter = if made < budget {
            choose_splitter(&task.faces, tol.face)
        } else {
            None
        };
        let Some((k, plane)) = splitter else {
            out.extend(in_id_order(task));
            continue;
        };
        let (far, on, near, split) = partition(task, k, &plane, tol, &mut overlaps);
        made += split;
        // A stack: the near side is pushed first so that the far side is painted first.
        if !near.is_empty() {
            stack.push(Work::Order(near));
        }
        stack.push(Work::Emit(on));
        if !far.is_empty() {
            stack.push(Work::Order(far));
        }
    }
    Ok(out
        .into_iter()
        .map(|f| match f {
            Fragment::Face { id, pts } => Fragment::Face { id: given[id], pts },
            Fragment::WholeFace { id } => Fragment::WholeFace { id: given[id] },
            Fragment::Segment { id, t0, t1 } => Fragment::Segment {
                id: given[id],
                t0,
                t1,
            },
            Fragment::Point { id } => Fragment::Point { id: given[id] },
        })
        .collect())
}

impl Task {
    fn is_empty(&self) -> bool {
        self.faces.is_empty() && self.segments.is_empty() && self.points.is_empty()
    }
}

/// Everything of a task painted by id, faces before segments and points of the same id.
fn in_id_order(task: Task) -> Vec<Fragment> {
    let mut all: Vec<(usize, u8, Fragment)> = Vec::new();
    for (id, pts) in task.faces {
        all.push((id, 0, Fragment::Face { id, pts }));
    }
    for s in task.segments {
        let f = Fragment::Segment {
            id: s.id,
            t0: s.t0,
            t1: s.t1,
        };
        all.push((s.id, 1, f));
    }
    for (id, _) in task.points {
        all.push((id, 1, Fragment::Point { id }));
    }
    all.sort_by(|a, b| {
        (a.0, a.1)
            .cmp(&(b.0, b.1))
            .then(seg_t0(&a.2).total_cmp(&seg_t0(&b.2)))
    });
    all.into_iter().map(|(_, _, f)| f).collect()
}

fn seg_t0(f: &Fragment) -> f64 {
    match f {
        Fragment::Segment { t0, .. } => *t0,
        _ => 0.0,
    }
}

/// The face whose plane splits the fewest others (of a sample), and its plane; `None` when
/// no face has a plane (all of no area).
fn choose_splitter(faces: &[(usize, Vec<Vec3>)], tol: f64) -> Option<(usize, Plane)> {
    let n = faces.len();
    if n == 0 {
        return None;
    }
    let step_c = (n / CANDIDATES).max(1);
    let step_s = (n / SCORED).max(1);
    let mut best: Option<(usize, Plane, usize)> = None;
    for k in (0..n).step_by(step_c).take(CANDIDATES) {
        let Some(plane) = Plane::of(&faces[k].1) else {
            continue;
        };
        let (mut splits, mut front, mut back) = (0usize, 0usize, 0usize);
        for (_, pts) in faces.iter().step_by(step_s) {
            match side_of(pts.iter().map(|&p| plane.distance(p)), tol) {
                Side::Both => splits += 1,
                Side::Front => front += 1,
                Side::Back => back += 1,
                Side::On => {}
            }
        }
        let score = 4 * splits + front.abs_diff(back);
        if best.as_ref().is_none_or(|b| score < b.2) {
            best = Some((k, plane, score));
        }
    }
    if best.is_none() {
        // The candidates had no area; any face that has one will do.
        return faces
            .iter()
            .enumerate()
            .find_map(|(k, (_, pts))| Plane::of(pts).map(|p| (k, p)));
    }
    best.map(|(k, p, _)| (k, p))
}

/// A task split by the plane of its face `k`: the far side, what is on the plane (faces,
/// then segments and points, each by id: what is drawn on a face is painted over it), the
/// near side, and the number of pieces made. A face that straddles the plane is split only
/// if it overlaps, on screen, something on the plane or on the side it would not go to
/// whole: otherwise the order cannot tell, and a split would only add a seam.
fn partition(
    task: Task,
    k: usize,
    plane: &Plane,
    tol: Tolerance,
    overlaps: &mut Overlaps,
) -> (Task, Vec<Fragment>, Task, usize) {
    let (mut front, mut back) = (Task::default(), Task::default());
    let mut on_faces = Vec::new();
    let mut on_rest: Vec<(usize, Fragment)> = Vec::new();
    let mut straddling = Vec::new();
    let mut made = 0;
    overlaps.next_task();
    for (i, (id, pts)) in task.faces.into_iter().enumerate() {
        let side = if i == k {
            Side::On
        } else {
            side_of(pts.iter().map(|&p| plane.distance(p)), tol.face)
        };
        overlaps.tag(id, side);
        match side {
            Side::On => on_faces.push((id, pts)),
            Side::Front => front.faces.push((id, pts)),
            Side::Back => back.faces.push((id, pts)),
            Side::Both => straddling.push((id, pts)),
        }
    }
    for s in task.segments {
        let (da, db) = (plane.distance(s.a), plane.distance(s.b));
        let side = side_of([da, db].into_iter(), tol.line);
        overlaps.tag(s.id, side);
        match side {
            Side::On => on_rest.push((
                s.id,
                Fragment::Segment {
                    id: s.id,
                    t0: s.t0,
                    t1: s.t1,
                },
            )),
            Side::Front => front.segments.push(s),
            Side::Back => back.segments.push(s),
            Side::Both => {
                let u = da / (da - db);
                let t = s.t0 + (s.t1 - s.t0) * u;
                let p = s.a + (s.b - s.a) * u;
                let (first, second) = (SegPart { t1: t, b: p, ..s }, SegPart { t0: t, a: p, ..s });
                made += 1;
                let (f, b) = if da > 0.0 {
                    (first, second)
                } else {
                    (second, first)
                };
                front.segments.push(f);
                back.segments.push(b);
            }
        }
    }
    for (id, p) in task.points {
        let side = side_of(std::iter::once(plane.distance(p)), tol.line);
        overlaps.tag(id, side);
        match side {
            Side::Front => front.points.push((id, p)),
            Side::Back => back.points.push((id, p)),
            _ => on_rest.push((id, Fragment::Point { id })),
        }
    }
    // The near side is the plane's front when the viewer is in front of it.
    let near_is_front = plane.viewer_in_front() != Some(false);
    let (near_side, far_side) = if near_is_front {
        (Side::Front, Side::Back)
    } else {
        (Side::Back, Side::Front)
    };
    for (id, pts) in straddling {
        let (f, b) = split_polygon(&pts, plane, tol.face);
        let (near_part, far_part) = if near_is_front { (&f, &b) } else { (&b, &f) };
        // Whole on the far side, it is painted before what is on the plane and nearer:
        // wrong if its near part hides any of that. Whole on the near side, after what is
        // on the plane and farther: wrong if its far part is behind any of that.
        let whole_far = !overlaps.any(
            id,
            [near_side, Side::On, Side::Both],
            |g, tol_g| behind(g, Shape::Face(near_part), tol_g),
            tol,
        );
        let whole_near = !whole_far
            && !overlaps.any(
                id,
                [far_side, Side::On, Side::Both],
                |g, tol_g| behind(Shape::Face(far_part), g, tol_g),
                tol,
            );
        if whole_far || whole_near {
            if whole_far != near_is_front {
                front.faces.push((id, pts));
            } else {
                back.faces.push((id, pts));
            }
            continue;
        }
        made += 1;
        if f.len() >= 3 {
            front.faces.push((id, f));
        }
        if b.len() >= 3 {
            back.faces.push((id, b));
        }
    }
    on_faces.sort_by_key(|f| f.0);
    on_rest.sort_by(|a, b| a.0.cmp(&b.0).then(seg_t0(&a.1).total_cmp(&seg_t0(&b.1))));
    let mut on: Vec<Fragment> = on_faces
        .into_iter()
        .map(|(id, pts)| Fragment::Face { id, pts })
        .collect();
    on.extend(on_rest.into_iter().map(|(_, f)| f));
    let (far, near) = if near_is_front {
        (back, front)
    } else {
        (front, back)
    };
    (far, on, near, made)
}

/// The most items a face may overlap on screen and still be placed whole; beyond, it is
/// split wherever it straddles (a huge face overlaps everything: checking gains nothing).
const MAX_OVERLAPS: usize = 256;

/// What each face overlaps on screen (by bounding box), and where each item went in the
/// task being partitioned.
struct Overlaps {
    /// By face id: the ids it overlaps, or `None` when there are too many to check.
    of: Vec<Option<Vec<u32>>>,
    /// By id: the item as given (a piece of it is within it).
    geom: Vec<Geom>,
    /// By id: the task that last placed it and where.
    tags: Vec<(u32, Side)>,
    task: u32,
}

impl Overlaps {
    fn of(scene: &Scene, guard: &Guard) -> Result<Overlaps, Stop> {
        let mut n = 0;
        let mut boxes: Vec<(usize, [f64; 4])> = Vec::new();
        let mut opaque = Vec::new();
        let mut faces = Vec::with_capacity(scene.faces.len());
        for (id, pts) in &scene.faces {
            faces.push(boxes.len());
            boxes.push((*id, bounds(pts.iter().copied())));
        }
        for (id, a, b) in &scene.segments {
            boxes.push((*id, bounds([*a, *b])));
        }
        for (id, p) in &scene.points {
            boxes.push((*id, bounds([*p])));
        }
        for &(id, _) in &boxes {
            n = n.max(id + 1);
        }
        for &id in &scene.opaque {
            n = n.max(id + 1);
        }
        opaque.resize(n, false);
        for &id in &scene.opaque {
            opaque[id] = true;
        }
        let is_face = {
            let mut v = vec![false; n];
            for (id, _) in &scene.faces {
                v[*id] = true;
            }
            v
        };
        let face_points: usize = scene.faces.iter().map(|f| f.1.len()).sum();
        guard.reserve(
            n.saturating_mul(
                std::mem::size_of::<Option<Vec<u32>>>()
                    + std::mem::size_of::<(u32, Side)>()
                    + std::mem::size_of::<Geom>(),
            ) + face_points.saturating_mul(std::mem::size_of::<Vec3>()),
        )?;
        let mut of: Vec<Option<Vec<u32>>> = vec![Some(Vec::new()); n];
        let just_boxes: Vec<[f64; 4]> = boxes.iter().map(|b| b.1).collect();
        let grid = Grid::new(&just_boxes, guard)?;
        let mut seen = vec![u32::MAX; boxes.len()];
        for (q, &f) in faces.iter().enumerate() {
            if q % 1024 == 0 {
                guard.check()?;
            }
            let (id, b) = boxes[f];
            let mut found = Vec::new();
            let mut full = false;
            grid.visit(b, |o| {
                if full || seen[o] == q as u32 || o == f {
                    return;
                }
                seen[o] = q as u32;
                let (other, ob) = boxes[o];
                // An opaque face's order against curves and dots does not matter.
                if opaque[id] && !is_face[other] {
                    return;
                }
                if other != id && meets(b, ob) {
                    found.push(other as u32);
                    full = found.len() > MAX_OVERLAPS;
                }
            });
            guard.reserve(found.len() * 4)?;
            of[id] = (!full).then_some(found);
        }
        let mut geom = vec![Geom::None; n];
        for (id, pts) in &scene.faces {
            geom[*id] = Geom::Face(pts.clone());
        }
        for (id, a, b) in &scene.segments {
            geom[*id] = Geom::Segment(*a, *b);
        }
        for (id, p) in &scene.points {
            geom[*id] = Geom::Point(*p);
        }
        Ok(Overlaps {
            of,
            geom,
            tags: vec![(0, Side::On); n],
            task: 0,
        })
    }

    fn next_task(&mut self) {
        self.task = self.task.wrapping_add(1);
        if self.task == 0 {
            self.tags.fill((0, Side::On));
            self.task = 1;
        }
    }

    /// Notes where an item (or a piece of it) went in this task.
    fn tag(&mut self, id: usize, side: Side) {
        let Some(t) = self.tags.get_mut(id) else {
            return;
        };
        if t.0 == self.task && t.1 != side {
            t.1 = Side::Both;
        } else {
            *t = (self.task, side);
        }
    }

    /// Whether, among what face `id` overlaps on screen and this task placed on one of
    /// `sides`, any item passes `test` (given the item and its tolerance); true when the
    /// face overlaps too much to check.
    fn any(
        &self,
        id: usize,
        sides: [Side; 3],
        test: impl Fn(Shape, f64) -> bool,
        tol: Tolerance,
    ) -> bool {
        let Some(Some(list)) = self.of.get(id) else {
            return true;
        };
        list.iter().any(|&o| {
            let (task, side) = self.tags[o as usize];
            if task != self.task || !sides.contains(&side) {
                return false;
            }
            match &self.geom[o as usize] {
                Geom::Face(pts) => test(Shape::Face(pts), tol.face),
                Geom::Segment(a, b) => test(Shape::Segment(*a, *b), tol.line),
                Geom::Point(p) => test(Shape::Point(*p), tol.line),
                Geom::None => false,
            }
        })
    }
}

/// An item as given.
#[derive(Clone, Debug)]
enum Geom {
    None,
    Face(Vec<Vec3>),
    Segment(Vec3, Vec3),
    Point(Vec3),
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

    fn square(w: f64) -> Vec<Vec3> {
        vec![
            Vec3::new(0.0, 0.0, w),
            Vec3::new(1.0, 0.0, w),
            Vec3::new(1.0, 1.0, w),
            Vec3::new(0.0, 1.0, w),
        ]
    }

    fn ids(frags: &[Fragment]) -> Vec<usize> {
        frags.iter().map(Fragment::id).collect()
    }

    #[test]
    fn parallel_faces_are_painted_far_to_near_whatever_their_ids() {
        // Ids say near first; the partition paints the far one (w = 2) first.
        let scene = Scene {
            faces: vec![(0, square(1.0)), (1, square(2.0))],
            ..Scene::default()
        };
        let out = order(scene, tol(), 100, &guard()).unwrap();
        assert_eq!(ids(&out), vec![1, 0]);
    }

    #[test]
    fn a_segment_through_a_face_is_split_where_it_passes_through() {
        // A face at w = 1; a segment from w = 0 (near) to w = 2 (far) through its middle.
        let scene = Scene {
            faces: vec![(0, square(1.0))],
            segments: vec![(1, Vec3::new(0.2, 0.5, 0.0), Vec3::new(0.8, 0.5, 2.0))],
            ..Scene::default()
        };
        let out = order(scene, tol(), 100, &guard()).unwrap();
        assert_eq!(out.len(), 3);
        // The far half, then the face, then the near half.
        assert_eq!(
            out[0],
            Fragment::Segment {
                id: 1,
                t0: 0.5,
                t1: 1.0
            }
        );
        assert!(matches!(out[1], Fragment::Face { id: 0, .. }));
        assert_eq!(
            out[2],
            Fragment::Segment {
                id: 1,
                t0: 0.0,
                t1: 0.5
            }
        );
    }

    #[test]
    fn what_lies_on_a_face_is_painted_after_it() {
        let scene = Scene {
            faces: vec![(5, square(1.0))],
            segments: vec![(0, Vec3::new(0.2, 0.5, 1.0), Vec3::new(0.8, 0.5, 1.0))],
            points: vec![(1, Vec3::new(0.5, 0.5, 1.0))],
            ..Scene::default()
        };
        let out = order(scene, tol(), 100, &guard()).unwrap();
        assert_eq!(ids(&out), vec![5, 0, 1]);
    }

    #[test]
    fn past_its_budget_the_partition_paints_by_id() {
        // Two faces that cut through each other: with no budget, no split is made.
        let a = vec![
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(1.0, 0.0, 2.0),
            Vec3::new(1.0, 1.0, 2.0),
            Vec3::new(0.0, 1.0, 0.0),
        ];
        let scene = Scene {
            faces: vec![(0, a), (1, square(1.0))],
            ..Scene::default()
        };
        let out = order(scene.clone(), tol(), 0, &guard()).unwrap();
        assert_eq!(ids(&out), vec![0, 1]);
        let split = order(scene, tol(), 100, &guard()).unwrap();
        assert_eq!(split.len(), 3);
    }
}
