// TEMPORARY stub (not committed): replaced by the render branch.
use crate::algebra::{Vec2, Vec3};
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rgb {
    pub r: f64,
    pub g: f64,
    pub b: f64,
}
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LineType {
    Solid,
    Dashed,
    Dotted,
    LongDashed,
    DashDotted,
}
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Pen {
    pub color: Option<Rgb>,
    pub width: Option<f64>,
    pub opacity: Option<f64>,
    pub line: Option<LineType>,
    pub font_size: Option<f64>,
    pub invisible: bool,
}
impl Pen {
    pub fn combine(&self, o: &Pen) -> Pen {
        o.clone()
    }
    pub fn color(c: Rgb) -> Pen {
        Pen {
            color: Some(c),
            ..Default::default()
        }
    }
    pub fn width(w: f64) -> Pen {
        Pen {
            width: Some(w),
            ..Default::default()
        }
    }
    pub fn opacity(w: f64) -> Pen {
        Pen {
            opacity: Some(w),
            ..Default::default()
        }
    }
    pub fn line(l: LineType) -> Pen {
        Pen {
            line: Some(l),
            ..Default::default()
        }
    }
    pub fn font_size(w: f64) -> Pen {
        Pen {
            font_size: Some(w),
            ..Default::default()
        }
    }
    pub fn null() -> Pen {
        Pen {
            invisible: true,
            ..Default::default()
        }
    }
}
pub fn named_color(_n: &str) -> Option<Rgb> {
    None
}
pub fn color_names() -> &'static [&'static str] {
    &[]
}
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Join {
    Straight,
    Smooth,
}
#[derive(Clone, Debug, PartialEq)]
pub struct Path2 {
    pub nodes: Vec<Vec2>,
    pub joins: Vec<Join>,
    pub cyclic: bool,
}
#[derive(Clone, Debug, PartialEq)]
pub struct Path3 {
    pub nodes: Vec<Vec3>,
    pub joins: Vec<Join>,
    pub cyclic: bool,
}
impl Path2 {
    pub fn point(p: Vec2) -> Self {
        Path2 {
            nodes: vec![p],
            joins: vec![],
            cyclic: false,
        }
    }
    pub fn concat_join(self, _o: Path2, _j: Join) -> Path2 {
        self
    }
    pub fn close(self, _j: Join) -> Path2 {
        self
    }
}
impl Path3 {
    pub fn point(p: Vec3) -> Self {
        Path3 {
            nodes: vec![p],
            joins: vec![],
            cyclic: false,
        }
    }
    pub fn concat_join(self, _o: Path3, _j: Join) -> Path3 {
        self
    }
    pub fn close(self, _j: Join) -> Path3 {
        self
    }
}
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Arrow {
    None,
    End,
    Begin,
    Both,
}
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArrowSpec {
    pub kind: Arrow,
    pub size: f64,
}
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ProjectionKind {
    Orthographic,
    Perspective,
}
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projection {
    pub kind: ProjectionKind,
    pub camera: Vec3,
    pub up: Vec3,
    pub target: Vec3,
}
#[derive(Clone, Debug, PartialEq)]
pub struct Surface {
    pub nu: usize,
    pub nv: usize,
    pub points: Vec<Vec3>,
}
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Axis {
    X,
    Y,
    Z,
}
#[derive(Clone, Debug)]
pub struct RenderError {
    pub message: String,
}
#[derive(Clone, Debug)]
pub struct Picture {
    pub projection: Projection,
}
impl Picture {
    pub fn new() -> Self {
        Picture {
            projection: Projection {
                kind: ProjectionKind::Perspective,
                camera: Vec3::new(5., 4., 2.),
                up: Vec3::Z,
                target: Vec3::ZERO,
            },
        }
    }
    pub fn is_empty(&self) -> bool {
        true
    }
    pub fn clear(&mut self) {}
    pub fn to_png(&self) -> Result<Vec<u8>, RenderError> {
        Ok(vec![])
    }
    pub fn write_png(&self, _p: &std::path::Path) -> Result<(), RenderError> {
        Ok(())
    }
    pub fn set_size(&mut self, _w: f64, _h: f64) {}
    pub fn set_unitsize(&mut self, _u: f64) {}
    pub fn draw_path2(&mut self, _p: &Path2, _pen: &Pen, _a: ArrowSpec) {}
    pub fn draw_path3(&mut self, _p: &Path3, _pen: &Pen, _a: ArrowSpec) {}
    pub fn dot2(&mut self, _p: Vec2, _pen: &Pen) {}
    pub fn dot3(&mut self, _p: Vec3, _pen: &Pen) {}
    pub fn label2(&mut self, _s: &str, _p: Vec2, _a: Vec2, _pen: &Pen) {}
    pub fn label3(&mut self, _s: &str, _p: Vec3, _a: Vec2, _pen: &Pen) {}
    pub fn draw_surface(&mut self, _s: &Surface, _p: &Pen, _m: Option<&Pen>, _l: bool) {}
    pub fn axis3(&mut self, _a: Axis, _l: &str, _min: f64, _max: f64, _p: &Pen, _ar: ArrowSpec) {}
}
