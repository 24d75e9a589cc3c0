//! The renderer: a picture that collects 2-D and 3-D drawing commands and, at output,
//! projects, depth-sorts and rasterises them into an anti-aliased PNG.
//!
//! # Model
//! As in Asymptote, drawing statements add to a [`Picture`]; nothing is rasterised until
//! [`Picture::render`] / [`Picture::write_file`] (PNG or SVG). 3-D primitives stay in 3-D until then.
//! At output, 3-D content is projected with [`Picture::projection`] into 2-D user units
//! (for a perspective projection, one unit at the target's depth is one unit); 2-D content
//! is already in user units and is drawn over the projected 3-D content, in drawing order;
//! the projection's target lands at the 2-D origin, its right/up directions along x/y.
//!
//! # Depth
//! Surface faces (one polygon per grid quad), the faces of arrow heads' cones, curves cut into
//! short polyline chunks and dots are sorted far to near by the depth of their centroids
//! (curves, mesh lines, heads and dots with a small bias towards the viewer). That order is
//! then made exact where it matters (`hidden`, on a binary space partition in `bsp`): in the
//! PNG, where a depth buffer (`depth`) hides what opaque faces hide, for the translucent faces,
//! curves and dots; in SVG and PDF for everything, with the parts of curves and the dots that
//! opaque faces hide cut away. Labels are drawn last, on top, as Asymptote does. The chunks
//! of a curve are joined again into one stroke wherever the order allows (`strokes`), and
//! painted seamlessly where it does not (`seams`), so that a thick or translucent line has one
//! colour all along.
//!
//! # Fitting
//! The scale (bp per user unit) is the largest for which all content — geometry plus
//! the fixed extents of line widths, dots and labels, in bp — fits the requested size less a
//! 2 bp margin. Arrow heads, sized in bp, are built at the scale found without them and the
//! picture fitted again with them (see `prims.rs`). The picture is the fitted bounding box:
//! at most w × h bp, and exactly w wide when the width limits the scale (exactly h high when
//! the height does). With `set_unitsize(u)` the scale is u bp per unit and the picture is as
//! large as the content. The PNG has [`Picture::px_per_bp`] pixels per bp (the SVG and the
//! PDF are in bp). The background is white.

mod along;
pub mod animation;
mod arrowhead;
pub mod axes;
mod axes_ticks;
pub mod bounds;
mod bsp;
mod clip;
mod depth;
mod encode;
mod error;
pub mod graph;
mod graph_axis;
pub mod graph_legend;
mod hidden;
pub mod intersect;
pub mod label;
mod occlusion;
mod output;
pub mod path;
pub mod pathtime;
mod pdf;
pub mod pen;
pub mod planar;
mod prims;
mod quantise;
mod raster;
mod resolution;
mod scene;
mod screen;
mod seams;
mod shading;
pub mod shapes;
mod strokes;
mod svg;
pub mod tex;
pub mod transform;
mod vector;
mod view;

pub use animation::{Animation, Movie};
pub use axes::{AxisPlacement, AxisSpec, Ticks3};
pub use error::{Failure, RenderError};
pub use graph_axis::{AxisAt, AxisItem};
pub use label::{LabelAlign, LabelSpec, Position};
pub use output::exit_removing_partial_files;
pub use path::{Cubic2, Cubic3, Join, Path2, Path3};
pub use pen::{color_names, named_color, LineType, Pen, Rgb};
pub use scene::{Projection, ProjectionKind, Surface};
pub use transform::Transform3;

pub use bounds::MAX_SIDE;
pub use resolution::{DEFAULT_PX_PER_BP, MAX_PX_PER_BP};

use crate::algebra::{Vec2, Vec3};
use crate::dialect::PictureFormat;
use crate::guard::{Guard, Stop};
use crate::progress::{Progress, Stage};
use along::projected_dir;
use scene::{Piece, Prim, Rgba, StrokeStyle};

/// Where arrow heads go.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Arrow {
    #[default]
    None,
    End,
    Begin,
    Both,
    /// `MidArrow`: one head centred at the middle of the arc length.
    Mid,
}

/// An arrow choice as Asymptote's `Arrow(size, angle, position)` and the others. A size of 0
/// is Asymptote's default, `arrowsize(p)` = `arrowfactor` 15 × the line width (for an arc
/// arrow `arcarrowsize(p)`, 7.5 × it); an angle of 0 is `arrowangle` 15° (arc arrows 30°).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct ArrowSpec {
    pub kind: Arrow,
    pub size: f64,
    /// The half-angle of the head at its tip, in degrees.
    pub angle: f64,
    /// Where along the path the head's tip is (`Arrow3(position=Relative(0.5))`); `None` is
    /// the end (`BeginArrow`: the start).
    pub position: Option<Position>,
    /// `ArcArrow` and the others: a smaller, wider head.
    pub arc: bool,
}

impl ArrowSpec {
    pub const NONE: ArrowSpec = ArrowSpec {
        kind: Arrow::None,
        size: 0.0,
        angle: 0.0,
        position: None,
        arc: false,
    };
    pub fn new(kind: Arrow, size: f64) -> Self {
        ArrowSpec {
            kind,
            size,
            ..ArrowSpec::NONE
        }
    }
    /// `Arrow` / `EndArrow` with the default size.
    pub fn end() -> Self {
        ArrowSpec::new(Arrow::End, 0.0)
    }
    pub fn begin() -> Self {
        ArrowSpec::new(Arrow::Begin, 0.0)
    }
    pub fn both() -> Self {
        ArrowSpec::new(Arrow::Both, 0.0)
    }
    /// The head size in bp drawn with `pen` (before Asymptote's limit to a fraction of the
    /// path's length).
    pub fn head_size(&self, pen: &Pen) -> f64 {
        if self.size.is_finite() && self.size > 0.0 {
            self.size.min(bounds::MAX_PEN_SIZE)
        } else {
            let factor = if self.arc {
                arrowhead::ARC_ARROW_FACTOR
            } else {
                arrowhead::ARROW_FACTOR
            };
            (factor * pen.line_width()).min(bounds::MAX_PEN_SIZE)
        }
    }
    /// The half-angle at the tip in degrees.
    pub fn head_angle(&self) -> f64 {
        if self.angle.is_finite() && self.angle > 0.0 && self.angle < 90.0 {
            self.angle
        } else if self.arc {
            arrowhead::ARC_ARROW_ANGLE
        } else {
            arrowhead::ARROW_ANGLE
        }
    }
}

/// A coordinate axis for [`Picture::axis3`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    X,
    Y,
    Z,
}

/// Asymptote's `dotfactor`: a dot drawn with a pen of no explicit width is 6 × the default
/// line width across; a pen's explicit width is the dot's diameter.
pub const DOT_FACTOR: f64 = 6.0;

/// The picture settings a script can change as Asymptote's: `currentpicture.keepAspect`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PictureFlags {
    pub keep_aspect: bool,
    /// Whether this is `currentpicture` (a `picture` a script declares is another one, which
    /// DQ cannot draw on).
    pub current: bool,
}

impl Default for PictureFlags {
    fn default() -> Self {
        PictureFlags {
            keep_aspect: true,
            current: true,
        }
    }
}

/// A dot's pen stores the dot's diameter as its width.
#[derive(Clone, Debug)]
enum Item3 {
    Path(Path3, Pen, ArrowSpec),
    Dot(Vec3, Pen),
    Label(String, Vec3, LabelAlign, Pen),
    Surface(Surface, Pen, Option<Pen>, bool),
    /// graph3's ticks of an axis, placed once the picture's scale is known.
    Axis(Box<axes_ticks::AxisTicks3>),
}

#[derive(Clone, Debug)]
enum Item2 {
    Path(Path2, Pen, ArrowSpec),
    /// A cyclic path filled by the nonzero winding rule (`fill`, `unfill`).
    Fill(Path2, Pen),
    Dot(Vec2, Pen),
    Label(String, Vec2, Vec2, Pen),
    /// `clip(g)`: what is drawn before it kept only inside the cyclic g (see `clip`).
    Clip(Path2),
    /// graph's `xaxis`/`yaxis`, drawn once the picture's bounds and scale are known.
    Axis(Box<AxisItem>),
    /// A legend's frame and a path's markers, sized in bp: drawn with the axes.
    Legend(Box<graph_legend::PlacedFrame>),
    Marks(Box<graph_legend::Marks>),
}

/// A picture: drawing commands collected for output.
#[derive(Clone, Debug)]
pub struct Picture {
    items3: Vec<Item3>,
    items2: Vec<Item2>,
    size: (f64, f64),
    unitsize: Option<f64>,
    pub projection: Projection,
    /// What pens leave unset (`defaultpen(p)`): Asymptote's 0.5 bp black, 12 pt labels.
    default_pen: Pen,
    pub flags: PictureFlags,
    /// Asymptote's `render` setting when the script set it: then a perspective view is
    /// adjusted to the scene as three.asy does ([`Picture::view`]), and a positive value is
    /// the PNG's pixels per bp.
    pub render: Option<i64>,
    /// Pixels per bp set from outside the script (`dq --render N`); wins over `render`.
    resolution: Option<f64>,
    /// Where rendering reports how far it has got.
    progress: Progress,
    /// What stops rendering early (the run's interrupt, deadline and memory budget).
    guard: Guard,
    /// The TeX commands met in labels that are not typeset, each once, not yet taken.
    unsupported_tex: Vec<String>,
    /// graph's `scale(x, y)` and `xlimits`/`ylimits`.
    pub graph: graph::GraphState,
}

impl Default for Picture {
    fn default() -> Self {
        Picture::new()
    }
}

/// Fitting margin in bp.
pub const MARGIN: f64 = 2.0;

impl Picture {
    pub fn new() -> Self {
        Picture {
            items3: Vec::new(),
            items2: Vec::new(),
            size: (400.0, 400.0),
            unitsize: None,
            projection: Projection::default(),
            default_pen: Pen::default(),
            flags: PictureFlags::default(),
            render: None,
            resolution: None,
            progress: Progress::default(),
            guard: Guard::default(),
            unsupported_tex: Vec::new(),
            graph: Default::default(),
        }
    }
    /// The TeX commands met in labels since the last call that labels do not typeset (they
    /// are left out), each once: for the caller to warn about.
    pub fn take_unsupported_tex(&mut self) -> Vec<String> {
        std::mem::take(&mut self.unsupported_tex)
    }
    fn note_unsupported_tex(&mut self, text: &str) {
        if text.contains('\\') {
            for name in tex::unsupported(text) {
                if self.unsupported_tex.len() < tex::MAX_NOTED
                    && !self.unsupported_tex.contains(&name)
                {
                    self.unsupported_tex.push(name);
                }
            }
        }
    }
    /// Report rendering progress (primitives painted) to `progress` from now on.
    pub fn report_to(&mut self, progress: Progress) {
        self.progress = progress;
    }
    /// Let `guard` stop rendering, projecting and encoding from now on: when it says stop
    /// (an interrupt, the deadline, the memory budget), output fails with its message.
    /// Without one, only the largest image ([`MAX_SIDE`]) bounds the work.
    pub fn set_guard(&mut self, guard: Guard) {
        self.guard = guard;
    }
    /// Fit the picture into w × h bp keeping its aspect ratio (`size(w, h)`).
    /// Clears any unit size.
    pub fn set_size(&mut self, w: f64, h: f64) {
        self.size = (w, h);
        self.unitsize = None;
    }
    /// Fix the scale at `u` bp per user unit (`unitsize(u)`).
    pub fn set_unitsize(&mut self, u: f64) {
        self.unitsize = Some(u);
    }
    pub fn size(&self) -> (f64, f64) {
        self.size
    }
    pub fn is_empty(&self) -> bool {
        self.items2.is_empty() && self.items3.is_empty()
    }

    /// About how many things a copy of the picture copies: its items and their path segments
    /// (what `save()` is charged for).
    pub fn weight(&self) -> usize {
        let segments2: usize = self
            .items2
            .iter()
            .map(|i| match i {
                Item2::Path(g, _, _) | Item2::Fill(g, _) | Item2::Clip(g) => g.segment_count(),
                _ => 0,
            })
            .sum();
        let segments3: usize = self
            .items3
            .iter()
            .map(|i| match i {
                Item3::Path(g, _, _) => g.segment_count(),
                _ => 0,
            })
            .sum();
        self.items2.len() + self.items3.len() + segments2 + segments3
    }
    /// Remove all content (size and projection stay).
    pub fn clear(&mut self) {
        // As asy's erase: the scales, limits and legend go too.
        self.graph = Default::default();
        self.items2.clear();
        self.items3.clear();
    }

    /// `defaultpen(p)`: the attributes `p` sets become the defaults of every pen drawn
    /// from now on (`defaultpen(fontsize(10))` makes labels 10 bp tall).
    pub fn set_default_pen(&mut self, p: &Pen) {
        self.default_pen = self.default_pen.combine(p);
    }
    pub fn default_pen(&self) -> &Pen {
        &self.default_pen
    }
    /// A pen with what it leaves unset taken from the default pen.
    fn resolved(&self, pen: &Pen) -> Pen {
        self.default_pen.combine(pen)
    }
    /// A dot's pen: its width is the dot's diameter, Asymptote's `dotsize`: the pen's own
    /// width when it sets one, else `dotfactor` × the default line width.
    fn dot_pen(&self, pen: &Pen) -> Pen {
        let diameter = pen
            .width
            .unwrap_or(DOT_FACTOR * self.default_pen.line_width());
        self.resolved(pen).combine(&Pen::width(diameter))
    }
    pub fn draw_path2(&mut self, path: &Path2, pen: &Pen, arrow: ArrowSpec) {
        if pen.visible() && !path.nodes.is_empty() {
            let pen = self.resolved(pen);
            self.items2.push(Item2::Path(path.clone(), pen, arrow));
        }
    }
    /// `fill(g, p)` of a cyclic path (the caller has checked that it is one).
    pub fn fill_path2(&mut self, path: &Path2, pen: &Pen) {
        if pen.visible() && !path.nodes.is_empty() {
            let pen = self.resolved(pen);
            self.items2.push(Item2::Fill(path.clone(), pen));
        }
    }
    pub fn draw_path3(&mut self, path: &Path3, pen: &Pen, arrow: ArrowSpec) {
        if pen.visible() && !path.nodes.is_empty() {
            let pen = self.resolved(pen);
            self.items3.push(Item3::Path(path.clone(), pen, arrow));
        }
    }
    pub fn dot2(&mut self, at: Vec2, pen: &Pen) {
        if pen.visible() {
            let pen = self.dot_pen(pen);
            self.items2.push(Item2::Dot(at, pen));
        }
    }
    pub fn dot3(&mut self, at: Vec3, pen: &Pen) {
        if pen.visible() {
            let pen = self.dot_pen(pen);
            self.items3.push(Item3::Dot(at, pen));
        }
    }
    pub fn label2(&mut self, text: &str, at: Vec2, align: Vec2, pen: &Pen) {
        if pen.visible() && !text.is_empty() {
            self.note_unsupported_tex(text);
            let pen = self.resolved(pen);
            self.items2
                .push(Item2::Label(text.to_string(), at, align, pen));
        }
    }
    pub fn label3(&mut self, text: &str, at: Vec3, align: Vec2, pen: &Pen) {
        self.label3_aligned(text, at, LabelAlign::Page(align), pen);
    }
    /// A 3-D label whose alignment may depend on the projection (along a path, toward a
    /// direction in space).
    pub fn label3_aligned(&mut self, text: &str, at: Vec3, align: LabelAlign, pen: &Pen) {
        if pen.visible() && !text.is_empty() {
            self.note_unsupported_tex(text);
            let pen = self.resolved(pen);
            self.items3
                .push(Item3::Label(text.to_string(), at, align, pen));
        }
    }
    /// Draw a surface: faces in `surface_pen`'s colour (lightgray if unset), shaded by the
    /// headlamp light when `lit`; mesh lines with `mesh_pen` when given and visible.
    pub fn draw_surface(
        &mut self,
        surface: &Surface,
        surface_pen: &Pen,
        mesh_pen: Option<&Pen>,
        lit: bool,
    ) {
        let mesh = mesh_pen.filter(|p| p.visible()).cloned();
        if surface_pen.visible() || mesh.is_some() {
            self.items3.push(Item3::Surface(
                surface.clone(),
                surface_pen.clone(),
                mesh,
                lit,
            ));
        }
    }
    /// Asymptote's `xaxis3` / `yaxis3` / `zaxis3`: the axis from `min` to `max`, with the
    /// label at the `max` end (placed beyond it, away from the origin).
    pub fn axis3(
        &mut self,
        axis: Axis,
        label: &str,
        min: f64,
        max: f64,
        pen: &Pen,
        arrow: ArrowSpec,
    ) {
        let dir = match axis {
            Axis::X => Vec3::X,
            Axis::Y => Vec3::Y,
            Axis::Z => Vec3::Z,
        };
        let a = dir * min;
        let b = dir * max;
        let path = Path3::from_nodes(vec![a, b], Join::Straight);
        self.draw_path3(&path, pen, arrow);
        if !label.is_empty() {
            // Align the label along the projected axis direction at its end.
            let f = self.projection.frame();
            let align = match (f.project(a), f.project(b)) {
                (Some((pa, _)), Some((pb, _))) => (pb - pa).try_unit().unwrap_or(Vec2::ZERO),
                _ => Vec2::ZERO,
            };
            self.label3(label, b, align, pen);
        }
    }
    /// `axes3`: the three axes from `min` to `max` with `labels` (x, y, z).
    pub fn axes3(&mut self, labels: [&str; 3], min: Vec3, max: Vec3, pen: &Pen, arrow: ArrowSpec) {
        self.axis3(Axis::X, labels[0], min.x, max.x, pen, arrow);
        self.axis3(Axis::Y, labels[1], min.y, max.y, pen, arrow);
        self.axis3(Axis::Z, labels[2], min.z, max.z, pen, arrow);
    }

    /// Where and how the primitives are drawn: the size, the scale, and what to report to.
    fn output(&self) -> raster::Output<'_> {
        raster::Output {
            size: self.size,
            unitsize: self.unitsize,
            px_per_bp: self.px_per_bp(),
            progress: &self.progress,
            guard: &self.guard,
        }
    }

    /// Rasterise the picture.
    pub fn render(&self) -> Result<tiny_skia::Pixmap, RenderError> {
        self.reporting(Stage::Preparing, || {
            let (prims3, prims2) = self.primitives(hidden::Output::Raster)?;
            raster::render(&prims3, &prims2, &self.output())
        })
    }
    /// The rendered picture as PNG bytes.
    pub fn to_png(&self) -> Result<Vec<u8>, RenderError> {
        let pixmap = self.render()?;
        self.reporting(Stage::Writing, || encode::png(&pixmap, &self.guard))
    }
    /// The picture as an SVG document: the same elements, fitted the same way, as vectors
    /// (labels as glyph outlines, so no font is needed to view it).
    pub fn to_svg(&self) -> Result<String, RenderError> {
        self.reporting(Stage::Preparing, || {
            let (prims3, prims2) = self.primitives(hidden::Output::Vector)?;
            svg::render(&prims3, &prims2, &self.output())
        })
    }
    /// The picture as a one-page PDF document: the SVG's shapes as PDF drawing operators, on
    /// a page as many bp wide and high as the SVG is pixels (labels as glyph outlines).
    pub fn to_pdf(&self) -> Result<Vec<u8>, RenderError> {
        self.reporting(Stage::Preparing, || {
            let (prims3, prims2) = self.primitives(hidden::Output::Vector)?;
            pdf::render(&prims3, &prims2, &self.output())
        })
    }

    /// Runs a rendering step as `stage` (the painting inside it moves on to `Drawing`), then
    /// restores the stage before it (a `shipout` renders in the middle of a run).
    fn reporting<T>(&self, stage: Stage, step: impl FnOnce() -> T) -> T {
        let before = self.progress.stage();
        self.progress.set_stage(stage);
        let result = step();
        self.progress.set_stage(before);
        result
    }

    /// Write the picture to `path`, as SVG for a `.svg` name, PDF for a `.pdf` name and PNG
    /// otherwise (a name without an extension, or `.png`), whole or not at all (a regular file is
    /// replaced atomically, a device or FIFO written in place).
    pub fn write_file(&self, path: &std::path::Path) -> Result<(), RenderError> {
        self.write_file_sparing(path, &crate::files::SessionFiles::default())
    }

    /// [`Picture::write_file`], refusing to write over any source that `sources` has read
    /// (the script being run, its imports).
    pub fn write_file_sparing(
        &self,
        path: &std::path::Path,
        sources: &crate::files::SessionFiles,
    ) -> Result<(), RenderError> {
        let format = match path.extension().and_then(|e| e.to_str()) {
            None => PictureFormat::Png,
            Some(ext) => match PictureFormat::from_extension(ext) {
                Some(format) => format,
                // Refuse another extension rather than write PNG bytes under it.
                None => {
                    return Err(RenderError::new(format!(
                        "cannot write {}: DQ writes .png, .svg and .pdf pictures; give the \
                         file one of those names",
                        path.display()
                    )))
                }
            },
        };
        // Opened first, so that a target that cannot be written fails before the drawing.
        let file = output::OutputFile::open(path, sources)?;
        let bytes = match format {
            PictureFormat::Png => self.to_png()?,
            PictureFormat::Svg => self.to_svg()?.into_bytes(),
            PictureFormat::Pdf => self.to_pdf()?,
        };
        self.reporting(Stage::Writing, || file.commit(&bytes))
    }

    /// Everything drawn, checked again at output as the library checks it on entry (a
    /// picture built through the Rust API has not been): the first fault, naming its item.
    fn check_items(&self) -> Result<(), RenderError> {
        bounds::projection(&self.projection).map_err(RenderError::picture)?;
        bounds::projection(&self.view()).map_err(RenderError::picture)?;
        let named = |k: usize, space: &str, what: &str, e: String| {
            RenderError::picture(format!(
                "the {} {space} item drawn ({what}): {e}",
                ordinal(k + 1)
            ))
        };
        for (k, item) in self.items3.iter().enumerate() {
            let (what, checked) = match item {
                Item3::Path(path, pen, _) => ("a path", bounds::path3(path).and(bounds::pen(pen))),
                Item3::Dot(at, pen) => ("a dot", bounds::point3(*at).and(bounds::pen(pen))),
                Item3::Label(_, at, _, pen) => {
                    ("a label", bounds::point3(*at).and(bounds::pen(pen)))
                }
                Item3::Axis(t) => (
                    "an axis' ticks",
                    bounds::point3(t.point(t.range.0))
                        .and(bounds::point3(t.point(t.range.1)))
                        .and(bounds::pen(&t.pen)),
                ),
                Item3::Surface(s, pen, mesh, _) => (
                    "a surface",
                    bounds::surface(s)
                        .and(bounds::pen(pen))
                        .and(mesh.as_ref().map_or(Ok(()), bounds::pen)),
                ),
            };
            checked.map_err(|e| named(k, "3-D", what, e))?;
        }
        for (k, item) in self.items2.iter().enumerate() {
            let (what, checked) = match item {
                Item2::Path(path, pen, _) => ("a path", bounds::path2(path).and(bounds::pen(pen))),
                Item2::Fill(path, pen) => {
                    ("a filled path", bounds::path2(path).and(bounds::pen(pen)))
                }
                Item2::Dot(at, pen) => ("a dot", bounds::point2(*at).and(bounds::pen(pen))),
                Item2::Label(_, at, _, pen) => {
                    ("a label", bounds::point2(*at).and(bounds::pen(pen)))
                }
                Item2::Clip(path) => ("a clip", bounds::path2(path)),
                Item2::Axis(a) => ("an axis", bounds::pen(&a.pen)),
                Item2::Legend(f) => ("a legend", bounds::point2(f.at)),
                Item2::Marks(m) => ("marks", bounds::pen(&m.marker.pen)),
            };
            checked.map_err(|e| named(k, "2-D", what, e))?;
        }
        self.check_clips()
    }
}

/// Items projected, or cubic segments flattened, between two questions to the guard.
const ITEMS_PER_CHECK: usize = 256;
const SEGMENTS_PER_CHECK: usize = 1024;

/// `1st`, `2nd`, `3rd`, `4th`, …, `11th`, `12th`, `13th`, `21st`.
fn ordinal(n: usize) -> String {
    let suffix = match (n % 10, n % 100) {
        (_, 11..=13) => "th",
        (1, _) => "st",
        (2, _) => "nd",
        (3, _) => "rd",
        _ => "th",
    };
    format!("{n}{suffix}")
}

/// The primitives far (large depth) to near, equal depths in drawing order. Sorts small
/// (depth, index) keys and then moves each primitive once: a surface has a million faces.
fn far_to_near(prims: Vec<(f64, Prim)>, guard: &Guard) -> Result<Vec<Prim>, RenderError> {
    // The keys, the slots and the result, beside the primitives themselves.
    let n = prims.len();
    guard.reserve(n.saturating_mul(
        std::mem::size_of::<(f64, usize)>() + 2 * std::mem::size_of::<Option<Prim>>(),
    ))?;
    let mut order: Vec<(f64, usize)> = prims.iter().map(|(z, _)| *z).zip(0..).collect();
    order.sort_unstable_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
    guard.check()?;
    let mut slots: Vec<Option<Prim>> = prims.into_iter().map(|(_, p)| Some(p)).collect();
    Ok(order.iter().filter_map(|&(_, i)| slots[i].take()).collect())
}

fn rgba(pen: &Pen) -> Rgba {
    Rgba {
        c: pen.rgb(),
        a: pen.alpha(),
    }
}

/// A dot of the pen's width across (see [`Picture::dot3`]'s pens).
fn dot_prim(at: Vec2, pen: &Pen, z: Option<f64>) -> Prim {
    Prim::Dot {
        at,
        radius: pen.line_width() / 2.0,
        color: rgba(pen),
        z,
    }
}

/// A label laid out, its glyphs (at most two a character) asked of the memory budget first.
fn label_prim(s: &str, at: Vec2, align: Vec2, pen: &Pen, guard: &Guard) -> Result<Prim, Stop> {
    guard.reserve(
        s.len()
            .saturating_mul(2 * std::mem::size_of::<tex::PlacedGlyph>()),
    )?;
    Ok(Prim::Label {
        at,
        align,
        layout: tex::layout(s, pen.size()),
        color: rgba(pen),
    })
}

fn finite3(p: Vec3) -> bool {
    p.x.is_finite() && p.y.is_finite() && p.z.is_finite()
}

/// The diagonal of the 3-D content's bounding box (1 if there is none).
fn scene_diagonal(items: &[Item3]) -> f64 {
    let mut lo = Vec3::new(f64::INFINITY, f64::INFINITY, f64::INFINITY);
    let mut hi = -lo;
    let mut add = |p: Vec3| {
        if finite3(p) {
            lo = Vec3::new(lo.x.min(p.x), lo.y.min(p.y), lo.z.min(p.z));
            hi = Vec3::new(hi.x.max(p.x), hi.y.max(p.y), hi.z.max(p.z));
        }
    };
    for it in items {
        match it {
            Item3::Path(p, _, _) => p.nodes.iter().for_each(|&q| add(q)),
            Item3::Dot(q, _) | Item3::Label(_, q, _, _) => add(*q),
            Item3::Surface(s, _, _, _) => s.points.iter().for_each(|&q| add(q)),
            Item3::Axis(t) => {
                add(t.point(t.range.0));
                add(t.point(t.range.1));
            }
        }
    }
    let d = (hi - lo).norm();
    if d.is_finite() && d > 0.0 {
        d
    } else {
        1.0
    }
}

/// Sample a 3-D path finely enough for depth sorting.
fn flatten3(path: &Path3, diag: f64, guard: &Guard) -> Result<Vec<Vec3>, Stop> {
    if path.nodes.len() == 1 {
        return Ok(path.nodes.clone());
    }
    let mut out = Vec::new();
    for (k, c) in path.to_cubics().into_iter().enumerate() {
        if k % SEGMENTS_PER_CHECK == 0 {
            guard.check()?;
        }
        if !c.iter().all(|&p| finite3(p)) {
            // Keep the break: a NaN point splits the polyline.
            out.push(Vec3::new(f64::NAN, f64::NAN, f64::NAN));
            continue;
        }
        let poly = (c[1] - c[0]).norm() + (c[2] - c[1]).norm() + (c[3] - c[2]).norm();
        let chord = (c[3] - c[0]).norm();
        let straightish = poly - chord <= 1e-9 * poly.max(1e-300);
        let n = if straightish {
            (chord / (diag / 60.0)).ceil().clamp(1.0, 64.0)
        } else {
            (poly / (diag / 150.0)).ceil().clamp(1.0, 64.0)
        } as usize;
        if out.is_empty() {
            out.push(c[0]);
        }
        for i in 1..=n {
            out.push(path::bezier3(&c, i as f64 / n as f64));
        }
    }
    Ok(decimate(out, diag / 1000.0))
}

/// The samples without those nearer than `gap` to the last one kept (the last sample and
/// the NaN breaks always stay): a path of many tiny segments (an arc of 400) would otherwise
/// be cut into many more pieces to sort and join again.
fn decimate(pts: Vec<Vec3>, gap: f64) -> Vec<Vec3> {
    let n = pts.len();
    let mut out: Vec<Vec3> = Vec::with_capacity(n);
    for (i, p) in pts.into_iter().enumerate() {
        let keep = match out.last() {
            None => true,
            Some(&q) => i + 1 == n || !finite3(p) || !finite3(q) || (p - q).norm() >= gap,
        };
        if keep {
            out.push(p);
        }
    }
    out
}

fn flatten2(path: &Path2, guard: &Guard) -> Result<Vec<Vec2>, Stop> {
    if path.nodes.len() == 1 {
        return Ok(path.nodes.clone());
    }
    let mut out = Vec::new();
    for (k, c) in path.to_cubics().into_iter().enumerate() {
        if k % SEGMENTS_PER_CHECK == 0 {
            guard.check()?;
        }
        let c3 = c.map(|v| Vec3::new(v.x, v.y, 0.0));
        let straight = (c[1] - c[0]).cross(c[3] - c[0]).abs() < 1e-12
            && (c[2] - c[0]).cross(c[3] - c[0]).abs() < 1e-12;
        let n = if straight { 1 } else { 32 };
        if out.is_empty() {
            out.push(c[0]);
        }
        for i in 1..=n {
            let p = path::bezier3(&c3, i as f64 / n as f64);
            out.push(Vec2::new(p.x, p.y));
        }
    }
    Ok(out)
}

/// The first of `n` new curve numbers (`curves` counts those taken so far).
fn next_curve(curves: &std::cell::Cell<usize>, n: usize) -> usize {
    let first = curves.get() + 1;
    curves.set(curves.get() + n);
    first
}

/// Cut projected samples into chunks of a few pieces with depth, and one-point dots.
/// `pts` entries that are `None` (not projectable) split the curve. The chunks are pieces of
/// curve number `curve` (see [`scene::Piece`]): the stroke pass joins again those the depth
/// order leaves together, and those of a run only.
fn line_prims(
    proj: &[Option<(Vec2, f64)>],
    curve: usize,
    pen: &Pen,
    bias: f64,
    out: &mut Vec<(f64, Prim)>,
) {
    let style = StrokeStyle::from_pen(pen);
    let color = rgba(pen);
    if proj.len() == 1 {
        if let Some((q, z)) = proj[0] {
            out.push((
                z - bias,
                Prim::Dot {
                    at: q,
                    radius: pen.line_width() / 2.0,
                    color,
                    z: Some(z),
                },
            ));
        }
        return;
    }
    // Runs of projectable points.
    let mut runs: Vec<Vec<(Vec2, f64)>> = vec![Vec::new()];
    for p in proj {
        match p {
            Some(q) if q.0.x.is_finite() && q.0.y.is_finite() => runs.last_mut().unwrap().push(*q),
            _ => {
                if !runs.last().unwrap().is_empty() {
                    runs.push(Vec::new());
                }
            }
        }
    }
    runs.retain(|r| r.len() >= 2);
    const CHUNK: usize = 3;
    // Piece numbers along the curve, with a gap between runs (they do not meet).
    let mut index = 0;
    for run in &runs {
        index += 1;
        let pts: Vec<Vec2> = run.iter().map(|q| q.0).collect();
        let mut phase = 0.0;
        let mut i = 0;
        let last = pts.len() - 1;
        while i < last {
            let j = (i + CHUNK).min(last);
            let chunk: Vec<Vec2> = pts[i..=j].to_vec();
            let depth = run[i..=j].iter().map(|q| q.1).sum::<f64>() / (j - i + 1) as f64;
            let len: f64 = chunk.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
            out.push((
                depth - bias,
                Prim::Line {
                    pts: chunk,
                    style: style.clone(),
                    phase,
                    piece: Some(Piece { curve, index }),
                    z: run[i..=j].iter().map(|q| q.1).collect(),
                },
            ));
            index += 1;
            phase += len;
            i = j;
        }
    }
}

/// How a surface is drawn: its faces' pen, its mesh pen, whether it is lit.
struct SurfaceStyle<'a> {
    pen: &'a Pen,
    mesh: Option<&'a Pen>,
    lit: bool,
}

/// The faces and mesh lines of a surface; whether any of its points is in front of the
/// camera.
fn surface_prims(
    s: &Surface,
    style: &SurfaceStyle,
    frame: &scene::Frame,
    bias: f64,
    guard: &Guard,
    curves: &mut usize,
    out: &mut Vec<(f64, Prim)>,
) -> Result<bool, Stop> {
    if s.points.len() < (s.nu + 1) * (s.nv + 1) {
        return Ok(false);
    }
    let pen = style.pen;
    let base = pen.color.unwrap_or(Rgb::gray(0.9)).clamped();
    let alpha = pen.alpha();
    let light = frame.light();
    let proj: Vec<Option<(Vec2, f64)>> = s
        .points
        .iter()
        .map(|&p| if finite3(p) { frame.project(p) } else { None })
        .collect();
    let seen = proj.iter().any(Option::is_some);
    let idx = |i: usize, j: usize| i * (s.nv + 1) + j;
    let colors = s.colors.borrow();
    let colored = !colors.is_empty() && colors.len() == s.nu * s.nv;
    let split = shading::split_for(s.nu * s.nv);
    if pen.visible() {
        for i in 0..s.nu {
            guard.check()?;
            for j in 0..s.nv {
                let ids = [idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)];
                let Some(q): Option<Vec<(Vec2, f64)>> = ids.iter().map(|&k| proj[k]).collect()
                else {
                    continue;
                };
                let w: Vec<Vec3> = ids.iter().map(|&k| s.points[k]).collect();
                let shade = if style.lit {
                    let n = (w[2] - w[0]).cross(w[3] - w[1]);
                    let k = match n.try_unit() {
                        Some(n) => n.dot(light).abs(),
                        None => 1.0,
                    };
                    0.2 + 0.8 * k
                } else {
                    1.0
                };
                if colored {
                    let corners = [q[0], q[1], q[2], q[3]];
                    let c = colors[i * s.nv + j].map(Rgb::clamped);
                    shading::blended_face(&corners, c, shade, alpha, split, out);
                    continue;
                }
                let c = if style.lit { base.scaled(shade) } else { base };
                let depth = q.iter().map(|p| p.1).sum::<f64>() / 4.0;
                out.push((
                    depth,
                    Prim::Face {
                        pts: q.iter().map(|p| p.0).collect(),
                        fill: Rgba { c, a: alpha },
                        z: q.iter().map(|p| p.1).collect(),
                    },
                ));
            }
        }
    }
    if let Some(m) = style.mesh {
        let line = StrokeStyle::from_pen(m);
        // Each grid line is a curve (its edges pieces along it): curves `first` to
        // `first + nv` run along u, the next `nu + 1` along v; numbers after those taken.
        let first = *curves + 1;
        *curves += s.nu + s.nv + 2;
        let mut edge = |a: usize, b: usize, piece: Piece| {
            if let (Some(p), Some(q)) = (proj[a], proj[b]) {
                out.push((
                    (p.1 + q.1) / 2.0 - bias,
                    Prim::Line {
                        pts: vec![p.0, q.0],
                        style: line.clone(),
                        phase: 0.0,
                        piece: Some(piece),
                        z: vec![p.1, q.1],
                    },
                ));
            }
        };
        for i in 0..=s.nu {
            guard.check()?;
            for j in 0..=s.nv {
                if i < s.nu {
                    let along_u = Piece {
                        curve: first + j,
                        index: i,
                    };
                    edge(idx(i, j), idx(i + 1, j), along_u);
                }
                if j < s.nv {
                    let along_v = Piece {
                        curve: first + s.nv + 1 + i,
                        index: j,
                    };
                    edge(idx(i, j), idx(i, j + 1), along_v);
                }
            }
        }
    }
    Ok(seen)
}
