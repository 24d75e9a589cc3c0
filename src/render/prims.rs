//! The picture's items turned into projected primitives: each item drawn once, and the
//! paths with arrow heads drawn again once the picture's scale, which the heads' sizes in bp
//! need, is known.

use super::{
    arrowhead, bounds, dot_prim, far_to_near, flatten2, flatten3, hidden, label_prim, line_prims,
    next_curve, projected_dir, raster, rgba, scene, scene_diagonal, surface_prims, view, Arrow,
    Item2, Item3, Picture, Prim, RenderError, SurfaceStyle, ITEMS_PER_CHECK,
};
use crate::algebra::{Vec2, Vec3};
use std::cell::Cell;

impl Picture {
    /// Projected, depth-sorted 3-D primitives (far to near) and the 2-D ones in order.
    /// Arrow heads are sized in bp: the picture is first fitted without them, the paths with
    /// heads are then drawn again with them at the scale found, and once more if the heads
    /// change that scale by more than 1%.
    pub(super) fn primitives(
        &self,
        output: hidden::Output,
    ) -> Result<(Vec<Prim>, Vec<Prim>), RenderError> {
        self.check_items()?;
        if let Some(resolved) = self.resolve_axes()? {
            return resolved.primitives(output);
        }
        let guard = &self.guard;
        let frame = self.view().frame();
        let diag = scene_diagonal(&self.items3);
        let scene = Scene {
            frame: &frame,
            diag,
            bias: diag * 0.004,
            curves: Cell::new(0),
        };
        let mut built3 = Vec::with_capacity(self.items3.len());
        for (k, item) in self.items3.iter().enumerate() {
            if k % ITEMS_PER_CHECK == 0 {
                guard.check()?;
            }
            built3.push(self.item_prims3(item, &scene, None)?);
        }
        let mut built2 = Vec::with_capacity(self.items2.len());
        for (k, item) in self.items2.iter().enumerate() {
            if k % ITEMS_PER_CHECK == 0 {
                guard.check()?;
            }
            built2.push(self.item_prims2(item, None, &scene.curves)?);
        }
        let heads3: Vec<usize> = (0..self.items3.len())
            .filter(|&i| has_heads3(&self.items3[i]))
            .collect();
        let heads2: Vec<usize> = (0..self.items2.len())
            .filter(|&i| has_heads2(&self.items2[i]))
            .collect();
        // keepAspect = false: the stretch of the drawing without its heads, which 2-D heads
        // are built to keep their shape under.
        let stretch = self.stretch_factor(
            built3
                .iter()
                .flat_map(Built3::all)
                .chain(built2.iter().flatten()),
        );
        if !heads3.is_empty() || !heads2.is_empty() {
            let out = self.output();
            let k = stretch.unwrap_or(1.0);
            // What the heads do not change is measured once.
            let mut fixed = raster::Extents::default();
            let without3 = (0..built3.len()).filter(|&i| !has_heads3(&self.items3[i]));
            fixed.add(without3.flat_map(|i| built3[i].all()), k, guard)?;
            let without2 = (0..built2.len()).filter(|&i| !has_heads2(&self.items2[i]));
            fixed.add(without2.flat_map(|i| built2[i].iter()), k, guard)?;
            let mut scale: Option<f64> = None;
            for _ in 0..2 {
                let heads = heads3
                    .iter()
                    .flat_map(|&k| built3[k].all())
                    .chain(heads2.iter().flat_map(|&k| built2[k].iter()));
                let s = arrowhead::bp_per_unit(&fixed, heads, k, &out)?;
                if scale.is_some_and(|old| (s / old - 1.0).abs() <= 0.01) {
                    break;
                }
                scale = Some(s);
                for (n, &k) in heads3.iter().enumerate() {
                    if n % ITEMS_PER_CHECK == 0 {
                        guard.check()?;
                    }
                    built3[k] = self.item_prims3(&self.items3[k], &scene, scale)?;
                }
                let heads2_at = scale.map(|bp| (bp, k));
                for (n, &k) in heads2.iter().enumerate() {
                    if n % ITEMS_PER_CHECK == 0 {
                        guard.check()?;
                    }
                    built2[k] = self.item_prims2(&self.items2[k], heads2_at, &scene.curves)?;
                }
            }
        }
        if !self.items3.is_empty() && !built3.iter().any(|b| b.seen) {
            let p = &self.projection;
            return Err(RenderError::picture(format!(
                "nothing drawn in 3-D can be seen: every point of it is behind the camera at \
                 {} (looking toward {}); move the camera or the target",
                bounds::show3(p.camera),
                bounds::show3(p.target)
            )));
        }
        let mut p3: Vec<(f64, Prim)> =
            Vec::with_capacity(built3.iter().map(|b| b.prims.len()).sum());
        let mut labels3: Vec<(f64, Prim)> = Vec::new();
        for b in built3 {
            p3.extend(b.prims);
            labels3.extend(b.labels);
        }
        let depth = hidden::DepthMap {
            perspective: frame.perspective,
            dist: frame.dist,
        };
        let mut prims3 = hidden::order(far_to_near(p3, guard)?, depth, diag, output, guard)?;
        prims3.extend(far_to_near(labels3, guard)?);
        let mut prims2: Vec<Prim> = built2.into_iter().flatten().collect();
        if let Some(k) = stretch {
            view::stretch(prims3.iter_mut().chain(prims2.iter_mut()), k);
        }
        Ok((prims3, prims2))
    }

    /// One 3-D item's primitives, its arrow heads built at `heads_bp` bp to a user unit or,
    /// without it, left out (to fit the picture before the scale is known).
    fn item_prims3(
        &self,
        item: &Item3,
        scene: &Scene,
        heads_bp: Option<f64>,
    ) -> Result<Built3, RenderError> {
        let guard = &self.guard;
        let (frame, diag, bias) = (scene.frame, scene.diag, scene.bias);
        let mut b = Built3::default();
        match item {
            Item3::Path(path, pen, arrow) => {
                let pts: Vec<Vec3> = flatten3(path, diag, guard)?;
                match heads_bp.filter(|_| arrow.kind != Arrow::None) {
                    Some(bp) => {
                        let drawn = arrowhead::Drawn3 {
                            frame,
                            bp,
                            bias,
                            guard,
                            curves: &scene.curves,
                        };
                        b.seen = arrowhead::path3(path, pts, pen, arrow, &drawn, &mut b.prims)?;
                    }
                    None => {
                        let proj: Vec<Option<(Vec2, f64)>> =
                            pts.iter().map(|&p| frame.project(p)).collect();
                        b.seen = proj.iter().any(Option::is_some);
                        line_prims(&proj, next_curve(&scene.curves, 1), pen, bias, &mut b.prims);
                    }
                }
            }
            Item3::Dot(at, pen) => {
                if let Some((q, z)) = frame.project(*at) {
                    b.seen = true;
                    b.prims.push((z - bias, dot_prim(q, pen, Some(z))));
                }
            }
            Item3::Label(s, at, align, pen) => {
                if let Some((q, z)) = frame.project(*at) {
                    b.seen = true;
                    let projected = align
                        .space_dir()
                        .and_then(|d| projected_dir(frame, *at, d, diag));
                    let align = align.resolve(projected);
                    b.labels.push((z, label_prim(s, q, align, pen, guard)?));
                }
            }
            Item3::Axis(t) => {
                // The ticks need the scale: without it (the first fit) only the label.
                for item in t.items(heads_bp, frame, diag) {
                    let built = self.item_prims3(&item, scene, heads_bp)?;
                    b.seen |= built.seen;
                    b.prims.extend(built.prims);
                    b.labels.extend(built.labels);
                }
            }
            Item3::Surface(s, pen, mesh, lit) => {
                let faces = SurfaceStyle {
                    pen,
                    mesh: mesh.as_ref(),
                    lit: *lit,
                };
                let mut curves = scene.curves.get();
                b.seen = surface_prims(s, &faces, frame, bias, guard, &mut curves, &mut b.prims)?;
                scene.curves.set(curves);
            }
        }
        Ok(b)
    }

    /// One 2-D item's primitives, in drawing order (heads as for [`Picture::item_prims3`]:
    /// `heads` is bp to a user unit and the stretch the picture will get).
    fn item_prims2(
        &self,
        item: &Item2,
        heads: Option<(f64, f64)>,
        curves: &Cell<usize>,
    ) -> Result<Vec<Prim>, RenderError> {
        let guard = &self.guard;
        let mut prims2 = Vec::new();
        match item {
            Item2::Path(path, pen, arrow) => match heads.filter(|_| arrow.kind != Arrow::None) {
                Some((bp, k)) => {
                    arrowhead::path2(path, pen, arrow, (bp, k), guard, curves, &mut prims2)?
                }
                None => {
                    let pts = flatten2(path, guard)?;
                    let proj: Vec<Option<(Vec2, f64)>> = pts
                        .iter()
                        .map(|&p| (p.x.is_finite() && p.y.is_finite()).then_some((p, 0.0)))
                        .collect();
                    let mut v = Vec::new();
                    line_prims(&proj, next_curve(curves, 1), pen, 0.0, &mut v);
                    prims2.extend(v.into_iter().map(|(_, p)| p.flat()));
                }
            },
            Item2::Fill(path, pen) => {
                let pts = flatten2(path, guard)?;
                if pts.iter().all(|p| p.x.is_finite() && p.y.is_finite()) {
                    prims2.push(Prim::Face {
                        pts,
                        fill: rgba(pen),
                        z: Vec::new(),
                    });
                }
            }
            Item2::Dot(at, pen) => {
                if at.x.is_finite() && at.y.is_finite() {
                    prims2.push(dot_prim(*at, pen, None));
                }
            }
            Item2::Label(s, at, align, pen) => {
                if at.x.is_finite() && at.y.is_finite() {
                    prims2.push(label_prim(s, *at, *align, pen, guard)?);
                }
            }
            Item2::Clip(path) => {
                let pts = flatten2(path, guard)?;
                if pts.iter().all(|p| p.x.is_finite() && p.y.is_finite()) {
                    prims2.push(Prim::Clip { pts });
                }
            }
            // Replaced by what it draws before the items are built (`resolve_axes`).
            Item2::Axis(_) | Item2::Legend(_) | Item2::Marks(_) => {}
        }
        Ok(prims2)
    }
}

/// Whether an item is a path with arrow heads (drawn again once the scale is known).
fn has_heads3(item: &Item3) -> bool {
    matches!(item, Item3::Path(_, _, a) if a.kind != Arrow::None) || matches!(item, Item3::Axis(_))
}

fn has_heads2(item: &Item2) -> bool {
    matches!(item, Item2::Path(_, _, a) if a.kind != Arrow::None)
}

/// What 3-D items are drawn in: the camera frame, the scene's diagonal and the depth bias
/// towards the viewer that curves, dots and heads get; and the count of curves numbered so
/// far (each curve's pieces carry its number, for the stroke pass to join them again; a path
/// drawn again with its heads takes a new one).
struct Scene<'a> {
    frame: &'a scene::Frame,
    diag: f64,
    bias: f64,
    curves: Cell<usize>,
}

/// What one 3-D item adds: its primitives with their depths, its labels (drawn over the
/// rest), and whether any of it is in front of the camera.
#[derive(Default)]
struct Built3 {
    prims: Vec<(f64, Prim)>,
    labels: Vec<(f64, Prim)>,
    seen: bool,
}

impl Built3 {
    fn all(&self) -> impl Iterator<Item = &Prim> {
        self.prims.iter().chain(&self.labels).map(|(_, p)| p)
    }
}
