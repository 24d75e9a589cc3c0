//! graph3's ticked axes (`InTicks`, `OutTicks`, `InOutTicks`, `Ticks3`): the ticks are
//! sized in bp, so they are placed once the picture's scale is known, like arrow heads
//! (`prims.rs` draws an [`AxisTicks3`] again at each scale it tries). The numbers (tick
//! spacing, label format) are `graph.rs`'s, as in 2-D; what is 3-D is graph3's: a tick
//! runs along the axis' tick direction from its point, the label sits `Size` beyond it,
//! and the coverage test measures the labels along the projected axis.

use super::graph::{
    autoformat, autoscale, format_number, label_value, linear_ticks, TickRange, TicksSpec,
    AXIS_COVERAGE, BIG_TICK, SMALL_TICK,
};
use super::label::LabelAlign;
use super::scene::{label_box, Frame};
use super::{projected_dir, tex, ArrowSpec, Axis, Item3, Join, Path3, Pen};
use crate::algebra::{Vec2, Vec3};
use std::rc::Rc;

/// What asy's label frames add around the text (3 bp, as in 2-D).
const LABEL_PAD: f64 = 3.0;

/// graph.asy's `baselinetemplate`.
const BASELINE_TEMPLATE: &str = "$10^4$";

/// One axis' ticks, waiting for the picture's scale.
#[derive(Clone, Debug)]
pub struct AxisTicks3 {
    pub axis: Axis,
    /// The axis' point at value 0 (the placement's two other coordinates).
    pub base: Vec3,
    /// The axis' ends (values along it).
    pub range: (f64, f64),
    /// graph3's tick direction (`defaultdir`): a unit vector across the axis.
    pub dir: Vec3,
    pub spec: Rc<TicksSpec>,
    /// The axis' pen (ticks and labels default to it), already resolved.
    pub pen: Pen,
    /// The axis label, when it goes past the tick labels.
    pub label: Option<AxisLabel3>,
}

impl AxisTicks3 {
    fn unit(&self) -> Vec3 {
        match self.axis {
            Axis::X => Vec3::X,
            Axis::Y => Vec3::Y,
            Axis::Z => Vec3::Z,
        }
    }
    /// The axis' point at value v.
    pub fn point(&self, v: f64) -> Vec3 {
        self.base + self.unit() * v
    }

    /// The tick values (major, minor) and the label texts of the major ones, as
    /// generateticks chooses them for an axis `length_bp` long whose projection runs along
    /// the unit page direction `page_dir`.
    pub fn values(&self, length_bp: f64, page_dir: Vec2) -> (Vec<f64>, Vec<f64>, Vec<String>) {
        let spec = &self.spec;
        let (from, to) = self.range;
        let norm = from.abs().max(to.abs());
        let text_of = |v: f64, format: &str| -> String {
            if format == "%" {
                String::new()
            } else {
                format_number(format, label_value(v, norm))
            }
        };
        let size = self.pen.size();
        // axiscoverage: |size(label frame) · the projected direction| at most
        // axiscoverage × the axis' length in 3-D / the number of labels.
        // Tick labels are set on graph's `baseline(s, "$10^4$")`: at least that tall and deep.
        let strut = tex::layout(BASELINE_TEMPLATE, size);
        let coarse = autoformat(&spec.format, norm, &[from, to]);
        let fits = |vals: &[f64]| -> bool {
            if vals.is_empty() {
                return true;
            }
            let limit = AXIS_COVERAGE * length_bp / vals.len() as f64;
            vals.iter().all(|&v| {
                let l = tex::layout(&text_of(v, &coarse), size);
                let height = l.ascent.max(strut.ascent) + l.descent.max(strut.descent);
                let (w, h) = (l.width + LABEL_PAD, height + LABEL_PAD);
                (w * page_dir.x + h * page_dir.y).abs() <= limit
            })
        };
        let (major, minor) = if let Some((big, small)) = &spec.given {
            let (lo, hi) = (from.min(to), from.max(to));
            let within = |v: &Vec<f64>| -> Vec<f64> {
                let mut out: Vec<f64> = v.iter().copied().filter(|&x| x >= lo && x <= hi).collect();
                out.sort_by(f64::total_cmp);
                out
            };
            (within(big), within(small))
        } else {
            let bounds = autoscale(from, to);
            let t = linear_ticks(
                spec,
                &TickRange {
                    a: from,
                    b: to,
                    // xaxis3 with both ends autoscales them for the ticks (in asy once
                    // the picture has something drawn; without, asy draws one tick).
                    tick_min: bounds.min,
                    tick_max: bounds.max,
                    divisor: &bounds.divisor,
                    fits: &fits,
                },
            );
            (t.major, t.minor)
        };
        let format = autoformat(&spec.format, norm, &major);
        let texts = major.iter().map(|&v| text_of(v, &format)).collect();
        (major, minor, texts)
    }

    /// The ticks, their labels and the axis label as 3-D items at `bp` bp to a user unit
    /// (without it, before the scale is known, only the axis label where it would be
    /// without ticks).
    pub(super) fn items(&self, bp: Option<f64>, frame: &Frame, diag: f64) -> Vec<Item3> {
        let Some(bp) = bp else {
            return self.axis_label(self.label.as_ref().map(|l| l.at));
        };
        let spec = &self.spec;
        let page = |p: Vec3| frame.project(p).map(|(q, _)| q * bp);
        let (a, b) = (self.point(self.range.0), self.point(self.range.1));
        let page_dir = match (page(a), page(b)) {
            (Some(pa), Some(pb)) => (pb - pa).try_unit().unwrap_or(Vec2::ZERO),
            _ => Vec2::ZERO,
        };
        let length_bp = (self.range.1 - self.range.0).abs() * bp;
        let (major, minor, texts) = self.values(length_bp, page_dir);
        let big = if spec.big_size > 0.0 {
            spec.big_size
        } else {
            BIG_TICK
        };
        let small = if spec.small_size > 0.0 {
            spec.small_size
        } else {
            SMALL_TICK
        };
        let big_pen = spec.big_pen.clone().unwrap_or_else(|| self.pen.clone());
        let small_pen = spec.small_pen.clone().unwrap_or_else(|| big_pen.clone());
        // graph3's sign: -1 InTicks, 1 OutTicks (along the tick direction), 0 both.
        let sign = f64::from(spec.sign);
        let mut out = Vec::with_capacity(major.len() * 2 + minor.len() + 1);
        let tick = |v: f64, size_bp: f64, pen: &Pen, out: &mut Vec<Item3>| {
            let at = self.point(v);
            let d = self.dir * (size_bp / bp);
            let (s, e) = if sign == 0.0 {
                (at - d, at + d)
            } else {
                (at, at + d * sign)
            };
            out.push(Item3::Path(
                Path3::from_nodes(vec![s, e], Join::Straight),
                pen.clone(),
                ArrowSpec::NONE,
            ));
        };
        let n = major.len();
        for (i, &v) in major.iter().enumerate() {
            if (i == 0 && !spec.begin) || (i + 1 == n && !spec.end) {
                continue;
            }
            tick(v, big, &big_pen, &mut out);
        }
        for &v in &minor {
            tick(v, small, &small_pen, &mut out);
        }
        // labeltick: `Size` beyond the tick's point along the tick direction, aligned
        // along it (whatever side the ticks are on).
        let align = LabelAlign::Toward(self.dir);
        let label_align = projected_dir(frame, self.point(0.0), self.dir, diag)
            .map_or(Vec2::ZERO, |d| align.resolve(Some(d)));
        // How far (bp) the labels reach from the axis across it, on the labels' side.
        let across = Vec2::new(-page_dir.y, page_dir.x);
        let side = if label_align.dot(across) >= 0.0 {
            1.0
        } else {
            -1.0
        };
        let mut reach: Option<f64> = None;
        for (i, (&v, text)) in major.iter().zip(texts).enumerate() {
            if text.is_empty() || (i == 0 && !spec.begin_label) || (i + 1 == n && !spec.end_label) {
                continue;
            }
            let at = self.point(v) + self.dir * (big / bp);
            if let (Some(q), Some(on_axis)) = (page(at), page(self.point(v))) {
                let (x0, y0, x1, y1) =
                    label_box(&tex::layout(&text, self.pen.size()), label_align, 0.0);
                for corner in [
                    Vec2::new(x0, y0),
                    Vec2::new(x0, y1),
                    Vec2::new(x1, y0),
                    Vec2::new(x1, y1),
                ] {
                    let d = (q + corner - on_axis).dot(across) * side;
                    reach = Some(reach.map_or(d, |r: f64| r.max(d)));
                }
            }
            out.push(Item3::Label(text, at, align, self.pen.clone()));
        }
        // labelaxis with tick labels: the axis label moved along its alignment out to the
        // edge of what the axis drew (its tick labels), across the axis.
        let moved = self
            .label
            .as_ref()
            .map(|l| match (reach, page(l.at), page(l.at + self.dir)) {
                (Some(r), Some(z), Some(w)) if r > 0.0 => {
                    let per_unit = (w - z).dot(across).abs();
                    if per_unit > 1e-12 {
                        l.at + self.dir * (r / per_unit)
                    } else {
                        l.at
                    }
                }
                _ => l.at,
            });
        out.extend(self.axis_label(moved));
        out
    }

    /// The axis label at `at`, aligned along the tick direction.
    fn axis_label(&self, at: Option<Vec3>) -> Vec<Item3> {
        match (&self.label, at) {
            (Some(l), Some(at)) => vec![Item3::Label(
                l.text.clone(),
                at,
                LabelAlign::Toward(self.dir),
                l.pen.clone(),
            )],
            _ => Vec::new(),
        }
    }
}

/// An axis label graph3 places past the tick labels (one with the default alignment).
#[derive(Clone, Debug)]
pub struct AxisLabel3 {
    pub text: String,
    pub at: Vec3,
    pub pen: Pen,
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 1 cm in bp (asy's `unitsize(1cm)`).
    const CM: f64 = 72.0 / 2.54;

    fn axis(axis: Axis, range: (f64, f64), spec: TicksSpec) -> AxisTicks3 {
        AxisTicks3 {
            axis,
            base: Vec3::ZERO,
            range,
            dir: -Vec3::Z,
            spec: Rc::new(spec),
            pen: Pen::default(),
            label: None,
        }
    }

    /// An axis' projected unit direction for `orthographic(5, 4, 2)` (up Z): the page's
    /// right is −n × Z ∝ (−4, 5, 0), its up (−4, 5, 0) × −n ∝ (−10, −8, 41).
    fn page_dir(v: Vec3) -> Vec2 {
        let right = Vec3::new(-4.0, 5.0, 0.0);
        let up = Vec3::new(-10.0, -8.0, 41.0);
        Vec2::new(v.dot(right) / right.norm(), v.dot(up) / up.norm())
            .try_unit()
            .unwrap()
    }

    fn labels(a: &AxisTicks3, length_bp: f64, dir: Vec2) -> Vec<String> {
        a.values(length_bp, dir).2
    }

    fn texts(v: &[&str]) -> Vec<String> {
        v.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn tick_labels_are_asys_for_axes_of_one_centimetre_a_unit() {
        // asy 2.85, unitsize(1cm), orthographic(5, 4, 2), each axis alone after an invisible
        // (-3,-2,-2)--(10,3,3) (without something drawn asy draws one tick).
        let x = axis(Axis::X, (0.0, 10.0), TicksSpec::sided(1));
        let want: Vec<String> = (0..=10).map(|i| format!("${i}$")).collect();
        assert_eq!(labels(&x, 10.0 * CM, page_dir(Vec3::X)), want);
        let y = axis(Axis::Y, (0.0, 1.0), TicksSpec::sided(1));
        assert_eq!(
            labels(&y, CM, page_dir(Vec3::Y)),
            texts(&["$0$", "$0.5$", "$1$"])
        );
        let z = axis(Axis::Z, (-2.0, 3.0), TicksSpec::sided(-1));
        let want: Vec<String> = (-2..=3).map(|i| format!("${i}$")).collect();
        assert_eq!(labels(&z, 5.0 * CM, Vec2::new(0.0, 1.0)), want);
        // InOutTicks(NoZero) on [-3, 7]: the ends autoscaled to [-5, 10], major ticks 5
        // apart, so only 5 is left (0 is omitted), minor ones a unit apart.
        let spec = TicksSpec {
            modify: super::super::graph::TickModifier::NoZero,
            ..TicksSpec::sided(0)
        };
        let x = axis(Axis::X, (-3.0, 7.0), spec);
        let (major, minor, texts_) = x.values(10.0 * CM, page_dir(Vec3::X));
        assert_eq!(major, vec![5.0]);
        assert_eq!(texts_, texts(&["$5$"]));
        assert_eq!(minor, vec![-3.0, -2.0, -1.0, 1.0, 2.0, 3.0, 4.0, 6.0, 7.0]);
    }

    #[test]
    fn a_longer_axis_gets_finer_ticks_where_asy_switches() {
        // asy 2.85, size(300) and size(350), orthographic(5, 4, 2): the z axis on [-1, 1]
        // measured 154 and 181 px on the page (1 px a bp), foreshortened by
        // √(1 − (2/√45)²), so 161 and 190 bp long; asy labels it every 0.5, then every 0.2.
        let z = axis(Axis::Z, (-1.0, 1.0), TicksSpec::sided(0));
        let up = Vec2::new(0.0, 1.0);
        assert_eq!(
            labels(&z, 161.0, up),
            texts(&["$-1$", "$-0.5$", "$0$", "$0.5$", "$1$"])
        );
        let fine = labels(&z, 190.0, up);
        assert_eq!(fine.len(), 11, "{fine:?}");
        assert_eq!(fine[1], "$-0.8$");
    }

    #[test]
    fn given_steps_and_formats_are_kept() {
        // OutTicks(Step=0.0005, "$%.4f$") on [0, 0.001]: the format given, which asy's
        // `format` writes without trailing zeros (as graph's 2-D labels, tested there).
        let spec = TicksSpec {
            big_step: 0.0005,
            format: "$%.4f$".into(),
            ..TicksSpec::sided(1)
        };
        let y = axis(Axis::Y, (0.0, 0.001), spec);
        assert_eq!(
            labels(&y, CM, page_dir(Vec3::Y)),
            texts(&["$0$", "$0.0005$", "$0.001$"])
        );
        // Values given: those on the axis, in order; minor ones unlabelled.
        let spec = TicksSpec {
            given: Some((vec![2.0, 0.0, 5.0, 0.5], vec![1.0, -1.0])),
            ..TicksSpec::sided(1)
        };
        let x = axis(Axis::X, (0.0, 2.0), spec);
        let (major, minor, texts_) = x.values(5.0 * CM, page_dir(Vec3::X));
        assert_eq!((major, minor), (vec![0.0, 0.5, 2.0], vec![1.0]));
        assert_eq!(texts_, texts(&["$0$", "$0.5$", "$2$"]));
        // "%": ticks without labels.
        let spec = TicksSpec {
            format: "%".into(),
            ..TicksSpec::sided(1)
        };
        let x = axis(Axis::X, (0.0, 2.0), spec);
        assert!(labels(&x, 5.0 * CM, page_dir(Vec3::X))
            .iter()
            .all(String::is_empty));
    }
}
