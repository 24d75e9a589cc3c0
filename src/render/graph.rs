//! graph.asy's numbers for 2-D axes, ported: the tick spacing `autoscale` and
//! `generateticks` choose (`divisors`, `upscale`, the label coverage test), the label format
//! `autoformat` picks, and `format` as Asymptote writes a number into a label (`%g`/`%f`
//! with trailing zeros dropped, `-0` as `0`, exponents as `\times 10^{k}`). Drawing the axes
//! is `graph_axis.rs`.

use super::Pen;
use std::fmt;

/// graph_settings.asy: `ticksize = 1mm`, `Ticksize = 2 ticksize` (bp).
pub const SMALL_TICK: f64 = 72.0 / 25.4;
pub const BIG_TICK: f64 = 2.0 * SMALL_TICK;
/// The share of an axis that tick labels may cover (`axiscoverage`).
pub const AXIS_COVERAGE: f64 = 0.8;
/// graph_settings.asy's `epsilon`, 10 × the machine epsilon.
pub const EPSILON: f64 = 10.0 * f64::EPSILON;
/// `zerotickfuzz`: a tick this close to 0 (relative to the axis' largest value) is 0.
const ZERO_TICK_FUZZ: f64 = 10.0 * EPSILON;
/// What `defaultformat` is: four significant digits in math mode.
pub const DEFAULT_FORMAT: &str = "$%.4g$";

/// graph's `tickmodifier`: which automatic ticks are left out.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TickModifier {
    /// graph's `None`: keep every tick.
    None,
    /// `NoZero`: no tick (and no label) at 0.
    NoZero,
}

impl fmt::Display for TickModifier {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            TickModifier::None => "<tickmodifier None>",
            TickModifier::NoZero => "NoZero",
        })
    }
}

/// graph's `scaleT` of one axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ScaleKind {
    #[default]
    Linear,
    /// Base-10 logarithmic: a value v is drawn at log10(v).
    Log,
}

impl fmt::Display for ScaleKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            ScaleKind::Linear => "Linear",
            ScaleKind::Log => "Log",
        })
    }
}

impl ScaleKind {
    /// The picture coordinate of a value (`scale.T`), `None` where a log scale has none.
    pub fn to_picture(self, v: f64) -> Option<f64> {
        match self {
            ScaleKind::Linear => Some(v),
            ScaleKind::Log => (v > 0.0).then(|| v.log10()),
        }
    }
    /// The value at a picture coordinate (`scale.Tinv`).
    pub fn from_picture(self, x: f64) -> f64 {
        match self {
            ScaleKind::Linear => x,
            ScaleKind::Log => 10f64.powf(x),
        }
    }
}

/// What graph keeps with a picture: the scales of x and y (`scale(Linear, Log)`) and the
/// limits `xlimits`/`ylimits` gave (in picture coordinates; `None` at an end: what is drawn).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GraphState {
    pub scale: (ScaleKind, ScaleKind),
    pub xlimits: Option<(Option<f64>, Option<f64>)>,
    pub ylimits: Option<(Option<f64>, Option<f64>)>,
    /// The legend entries drawn so far (`draw(…, legend = "…")`).
    pub legend: Vec<super::graph_legend::LegendEntry>,
}

/// graph's `ticks`: `NoTicks`, or `Ticks`/`LeftTicks`/`RightTicks` with their arguments.
#[derive(Clone, Debug, PartialEq)]
pub struct TicksSpec {
    /// False for `NoTicks`.
    pub drawn: bool,
    /// -1 `LeftTicks`, 1 `RightTicks`, 0 `Ticks` (both sides).
    pub sign: i32,
    /// The label format (`""` automatic, `"%"` no labels).
    pub format: String,
    pub begin_label: bool,
    pub end_label: bool,
    /// Major intervals (`N`), minor intervals per major one (`n`); 0 for automatic.
    pub big_n: i64,
    pub small_n: i64,
    /// Major and minor spacing (`Step`, `step`); 0 for automatic.
    pub big_step: f64,
    pub small_step: f64,
    pub begin: bool,
    pub end: bool,
    pub modify: TickModifier,
    /// Tick lengths in bp (`Size`, `size`); 0 for the defaults.
    pub big_size: f64,
    pub small_size: f64,
    pub big_pen: Option<Pen>,
    pub small_pen: Option<Pen>,
    /// `Ticks(real[] Ticks, real[] ticks)`: the major and minor tick values given (in the
    /// axis' values), instead of spaced ones.
    pub given: Option<(Vec<f64>, Vec<f64>)>,
}

impl TicksSpec {
    /// `NoTicks`.
    pub fn none() -> Self {
        TicksSpec {
            drawn: false,
            ..TicksSpec::sided(0)
        }
    }
    /// `Ticks` (0), `LeftTicks` (-1), `RightTicks` (1) with every argument at its default.
    pub fn sided(sign: i32) -> Self {
        TicksSpec {
            drawn: true,
            sign,
            format: String::new(),
            begin_label: true,
            end_label: true,
            big_n: 0,
            small_n: 0,
            big_step: 0.0,
            small_step: 0.0,
            begin: true,
            end: true,
            modify: TickModifier::None,
            big_size: 0.0,
            small_size: 0.0,
            big_pen: None,
            small_pen: None,
            given: None,
        }
    }
}

/// autoscale's result: nice limits around a range and the tick divisions they allow.
#[derive(Clone, Debug, PartialEq)]
pub struct Bounds {
    pub min: f64,
    pub max: f64,
    pub divisor: Vec<i64>,
}

/// graph.asy's `scientific`: sign, mantissa and decimal exponent.
struct Scientific {
    sign: f64,
    mantissa: f64,
    exponent: i64,
}

impl Scientific {
    fn of(x: f64) -> Scientific {
        let sign = if x > 0.0 {
            1.0
        } else if x < 0.0 {
            -1.0
        } else {
            0.0
        };
        let x = x.abs();
        if x == 0.0 {
            return Scientific {
                sign,
                mantissa: 0.0,
                exponent: -i64::from(i32::MAX),
            };
        }
        let exponent = x.log10().floor() as i64;
        Scientific {
            sign,
            mantissa: scale(x, exponent),
            exponent,
        }
    }
    fn ceil(&self, x: f64, exp: i64) -> f64 {
        (self.sign * scale(x.abs(), exp)).ceil()
    }
    fn floor(&self, x: f64, exp: i64) -> f64 {
        (self.sign * scale(x.abs(), exp)).floor()
    }
}

/// x × 10^-exp, as `scientific.scale` (which guards against overflow).
fn scale(x: f64, exp: i64) -> f64 {
    let max = 0.1 * f64::MAX;
    let limit = -max.log10();
    x * if exp as f64 > limit {
        10f64.powi(-(exp.clamp(-400, 400) as i32))
    } else {
        max
    }
}

/// graph.asy's `divisors(a, b)`: the numbers of intervals [a, b] may be cut into.
fn divisors(a: i64, b: i64) -> Vec<i64> {
    let n = b.saturating_sub(a);
    // a·b ≥ 0 in asy, without the product (which may overflow).
    let same_side = a == 0 || b == 0 || (a > 0) == (b > 0);
    if n == 1 {
        return vec![1, 10, 100];
    }
    if n == 2 {
        return vec![1, 2];
    }
    let mut out = vec![1];
    // autoscale's zoom leaves at most a few hundred units; more is a range DQ does not cut.
    if !(0..=100_000).contains(&n) {
        return out;
    }
    let sqrtn = (n as f64).sqrt().floor() as i64;
    for d in 2..=sqrtn {
        if n % d == 0 && (same_side || b % (n / d) == 0) {
            out.push(d);
        }
    }
    for d in (1..=sqrtn).rev() {
        if n % d == 0 && (same_side || b % d == 0) {
            out.push(n / d);
        }
    }
    out
}

fn upscale(b: f64, a: f64) -> f64 {
    if b <= 5.0 {
        5.0
    } else if b > 10.0 && a >= 0.0 && b <= 12.0 {
        12.0
    } else if b > 10.0 && (a >= 0.0 || 15f64.rem_euclid(-a) == 0.0) && b <= 15.0 {
        15.0
    } else {
        (b / 10.0).ceil() * 10.0
    }
}

/// graph.asy's `autoscale(Min, Max)` of a linear scale: limits rounded out to a few
/// significant digits, and the divisions of the range they allow.
pub fn autoscale(min: f64, max: f64) -> Bounds {
    let mut m = Bounds {
        min,
        max,
        divisor: Vec::new(),
    };
    if !(min.is_finite() && max.is_finite()) {
        return m;
    }
    let (mut lo, mut hi) = if min > max { (max, min) } else { (min, max) };
    if lo == hi {
        if lo == 0.0 {
            m.max = 1.0;
            return m;
        }
        if lo > 0.0 {
            lo = 0.0;
            hi *= 2.0;
        } else {
            lo *= 2.0;
            hi = 0.0;
        }
    }
    let negative = lo < 0.0 && hi <= 0.0;
    if negative {
        (lo, hi) = (-hi, -lo);
    }
    let sa = Scientific::of(lo);
    let sb = Scientific::of(hi);
    let mut exp = sa.exponent.max(sb.exponent);
    let mut a = sa.floor(lo, exp);
    let mut b = sb.ceil(hi, exp);
    let zoom = |exp: &mut i64, a: &mut f64, b: &mut f64| {
        *exp -= 1;
        *a = sa.floor(lo, *exp);
        *b = sb.ceil(hi, *exp);
    };
    if sb.mantissa <= 1.5 {
        zoom(&mut exp, &mut a, &mut b);
    }
    for _ in 0..64 {
        if (b - a) * 10f64.powi(exp.clamp(-400, 400) as i32) > 10.0 * (hi - lo) {
            zoom(&mut exp, &mut a, &mut b);
        } else {
            break;
        }
    }
    let bsave = b;
    let wide = |a: f64| if a >= 0.0 { 8.0 } else { 6.0 };
    if b - a > wide(a) {
        b = upscale(b, a);
        if a >= 0.0 {
            a = if a <= 5.0 {
                0.0
            } else {
                (a / 10.0).floor() * 10.0
            };
        } else {
            a = -upscale(-a, -1.0);
        }
    }
    if bsave - a > wide(a) {
        b = upscale(bsave, a);
    }
    if negative {
        (a, b) = (-b, -a);
    }
    let unit = 10f64.powi(exp.clamp(-400, 400) as i32);
    m.min = a * unit;
    m.max = b * unit;
    if m.min > m.max {
        (m.min, m.max) = (m.max, m.min);
    }
    m.divisor = divisors(a.round() as i64, b.round() as i64);
    m
}

/// The tick values of one axis: major ticks, minor ticks, and for a log axis the number of
/// decades between labelled ticks.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TickValues {
    pub major: Vec<f64>,
    pub minor: Vec<f64>,
    pub label_every: usize,
}

/// What `generateticks` is given about the axis: its ends (picture coordinates), the
/// autoscaled tick range and divisions, and a test of whether labels at `count` ticks
/// `start + i·step` fit (`axiscoverage`).
pub struct TickRange<'a> {
    pub a: f64,
    pub b: f64,
    pub tick_min: f64,
    pub tick_max: f64,
    pub divisor: &'a [i64],
    pub fits: &'a dyn Fn(&[f64]) -> bool,
}

/// The ticks `k = 0..=n` at `start + k·step` that lie in [a, b] (with the fuzz asy adds).
fn ticks_within(start: f64, step: f64, n: i64, a: f64, b: f64) -> Vec<f64> {
    (0..=n.clamp(0, MAX_TICKS))
        .map(|i| start + i as f64 * step)
        .filter(|v| *v >= a && *v <= b)
        .collect()
}

/// At most this many major or minor intervals on an axis (asy has no limit; a `Step` of
/// 1e-9 on [0, 1] would draw a billion ticks).
pub const MAX_TICKS: i64 = 10_000;

/// graph.asy's `generateticks` for a linear axis.
pub fn linear_ticks(spec: &TicksSpec, r: &TickRange) -> TickValues {
    let (a, mut b) = if r.a > r.b { (r.b, r.a) } else { (r.a, r.b) };
    let norm = a.abs().max(b.abs());
    if b - a < 100.0 * EPSILON * norm {
        b = a;
    }
    let (mut big_n, mut small_n) = (spec.big_n, spec.small_n);
    let (mut big_step, mut small_step) = (spec.big_step, spec.small_step);
    let autotick = big_step == 0.0 && big_n == 0;
    // DQ's scales never autoscale their ends (`Linear(automin=true)` is not offered).
    let (mut tick_min, tick_max) = if autotick && r.tick_min.is_finite() {
        let (lo, hi) = (r.tick_min, r.tick_max);
        if lo > hi {
            (hi, lo)
        } else {
            (lo, hi)
        }
    } else {
        (a, b)
    };
    let mut calc_step = true;
    let mut len = tick_max - tick_min;
    if autotick {
        big_n = 1;
        let h = 0.5 * (b - a);
        if h > 0.0 {
            for d in (0..r.divisor.len()).rev() {
                let mut n0 = r.divisor[d].max(1);
                big_step = len / n0 as f64;
                let n1 = n0;
                let mut m = 2;
                while big_step > h && n0 < MAX_TICKS {
                    n0 = m * n1;
                    big_step = len / n0 as f64;
                    m *= 2;
                }
                if (r.fits)(&ticks_within(tick_min, big_step, n0, a, b)) {
                    big_n = n0;
                    if n0 == 1 && d + 1 < r.divisor.len() {
                        // Try two ticks (otherwise one).
                        let div = r.divisor[d + 1];
                        big_step = (div / 2) as f64 * len / div as f64;
                        calc_step = false;
                        if (r.fits)(&ticks_within(tick_min, big_step, 2, a, b)) {
                            big_n = 2;
                        } else {
                            big_step = len;
                        }
                    }
                    if small_n == 0 {
                        if small_step != 0.0 {
                            small_n = (big_step / small_step).ceil() as i64;
                        } else {
                            small_n = r.divisor[r.divisor.len() - 1] / big_n;
                            if big_n == 1 {
                                small_n = if a * b >= 0.0 { 2 } else { 1 };
                            }
                            if small_n == 1 {
                                small_n = 2;
                            }
                        }
                    }
                    break;
                }
            }
        }
    }
    if spec.big_step != 0.0 {
        tick_min = (tick_min / big_step).floor() * big_step;
        len = tick_max - tick_min;
    }
    if calc_step {
        if big_n == 1 {
            big_n = 2;
        }
        if big_n == 0 {
            big_n = (len / big_step).min(MAX_TICKS as f64) as i64;
        } else {
            big_step = len / big_n as f64;
        }
    }
    if small_n == 0 {
        if small_step != 0.0 {
            small_n = (big_step / small_step).ceil().min(MAX_TICKS as f64) as i64;
        }
    } else {
        small_step = big_step / small_n as f64;
    }
    // However Step, step, N and n combine, at most MAX_TICKS minor ticks in all (a Step of
    // 10⁴ intervals with n = 10⁴ would be 10⁸): the minor step widens to fit.
    let intervals = big_n.max(1);
    if small_n.saturating_mul(intervals) > MAX_TICKS {
        small_n = (MAX_TICKS / intervals).max(1);
        small_step = big_step / small_n as f64;
    }
    b += EPSILON * norm;
    let mut out = TickValues {
        label_every: 1,
        ..TickValues::default()
    };
    for i in 0..=big_n.clamp(0, MAX_TICKS) {
        let at = i as f64 * big_step;
        let v = tick_min + at;
        if v >= a && v <= b {
            out.major.push(v);
        }
        if small_step > 0.0 {
            let stop = (len - at) / small_step;
            for j in 1..small_n.min(MAX_TICKS) {
                if j as f64 > stop {
                    break;
                }
                let v = tick_min + at + j as f64 * small_step;
                if v >= a && v <= b {
                    out.minor.push(v);
                }
            }
        }
    }
    modify(spec, &mut out);
    out
}

/// graph.asy's `generateticks` for a base-10 logarithmic axis; a and b are the ends'
/// exponents. Ticks are returned as exponents too.
pub fn log_ticks(spec: &TicksSpec, a: f64, b: f64, fits: &dyn Fn(&[f64]) -> bool) -> TickValues {
    let (a, b) = if a > b { (b, a) } else { (a, b) };
    let first = (a - EPSILON).floor() as i64;
    let last = (b + EPSILON).ceil() as i64;
    let labelled = |n: i64| -> Vec<f64> {
        ((first - 1)..=(last + 1))
            .step_by(n.max(1) as usize)
            .map(|i| i as f64)
            .filter(|&i| i >= a && i <= b)
            .collect()
    };
    let mut n_big = spec.big_n;
    if n_big == 0 {
        n_big = 1;
        while n_big <= last - first {
            if fits(&labelled(n_big)) {
                break;
            }
            n_big += 1;
        }
    }
    let mut n_small = spec.small_n;
    if n_big <= 2 && n_small == 0 {
        n_small = 10;
    }
    let mut out = TickValues {
        label_every: n_big.max(1) as usize,
        ..TickValues::default()
    };
    if n_big > 0 && last - first <= MAX_TICKS {
        for i in (first - 1)..=(last + 1) {
            let i = i as f64;
            if i >= a && i <= b {
                out.major.push(i);
            }
            for j in 2..n_small.min(100) {
                let v = i + (j as f64).log10();
                if v >= a && v <= b {
                    out.minor.push(v);
                }
            }
        }
    }
    out
}

/// The tickmodifier: `NoZero` is `OmitTick(0)`, which drops the ticks within the zero fuzz
/// of each list's largest value.
fn modify(spec: &TicksSpec, t: &mut TickValues) {
    if spec.modify == TickModifier::NoZero {
        let omit = |v: &mut Vec<f64>| {
            let fuzz = ZERO_TICK_FUZZ * v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            v.retain(|&x| !(x > -fuzz && x < fuzz) && x != 0.0);
        };
        omit(&mut t.major);
        omit(&mut t.minor);
    }
}

/// The value a tick label shows (labeltick): 0 for a tick within the zero fuzz, ±1e-4 for
/// one within epsilon of it (where `%g` changes form).
pub fn label_value(v: f64, norm: f64) -> f64 {
    if v.abs() < ZERO_TICK_FUZZ * norm {
        0.0
    } else if (v.abs() - 1e-4).abs() < EPSILON {
        1e-4f64.copysign(v)
    } else {
        v
    }
}

/// The label of a log axis' tick at exponent k: `$10^{k}$` for a whole k, else the value
/// in the default format (`DefaultLogFormat(10)`).
pub fn log_label(k: f64) -> String {
    let e = format_number("%.4f", k);
    if e.contains('.') {
        format_number(DEFAULT_FORMAT, 10f64.powf(k))
    } else {
        format!("$10^{{{e}}}$")
    }
}

/// `defaultformat(n, trailingzero, fixed)`.
fn default_format(n: usize, trailing: &str, fixed: bool) -> String {
    format!("$%{trailing}.{n}{}$", if fixed { "f" } else { "g" })
}

/// graph.asy's `autoformat`: the format that tells adjacent ticks apart (given `format`, if
/// not empty and not a trailing-zero request, is kept).
pub fn autoformat(format: &str, norm: f64, values: &[f64]) -> String {
    let trailing_zero = format == "$%#$";
    let signed_zero = format == "$%+#$";
    if !trailing_zero && !signed_zero && !format.is_empty() {
        return format.to_string();
    }
    let mut sorted: Vec<f64> = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let sign_change = sorted.len() > 1 && sorted[0] < 0.0 && sorted[sorted.len() - 1] >= 0.0;
    for v in &mut sorted {
        if v.abs() < ZERO_TICK_FUZZ * norm {
            *v = 0.0;
        }
    }
    let fixed = !sorted
        .iter()
        .any(|v| v.abs() >= 1e4 - EPSILON || (v.abs() > 0.0 && v.abs() <= 1e-4 - EPSILON));
    let four = default_format(4, "", fixed);
    let mut n = 0;
    if fixed {
        for &v in &sorted {
            while n < 16
                && format_number(&default_format(n, "", fixed), v) != format_number(&four, v)
            {
                n += 1;
            }
        }
    }
    let trailing = if trailing_zero {
        if sign_change {
            "# "
        } else {
            "#"
        }
    } else if signed_zero {
        "#+"
    } else {
        ""
    };
    let mut chosen = default_format(n, trailing, fixed);
    for w in sorted.windows(2) {
        let (mut a, mut b) = (w[0], w[1]);
        let digits = format!("%#.{}f", n + 1);
        let (fa, fb) = (format_number(&digits, a), format_number(&digits, b));
        if !fa.ends_with('0') || !fb.ends_with('0') {
            a *= 0.1;
            b *= 0.1;
        }
        if a != b {
            while n < 16 && format_number(&chosen, a) == format_number(&chosen, b) {
                n += 1;
                chosen = default_format(n, trailing, fixed);
            }
        }
    }
    if n == 0 {
        DEFAULT_FORMAT.to_string()
    } else {
        chosen
    }
}

/// One printf conversion: flags, precision and the conversion letter.
struct Conversion {
    alternate: bool,
    plus: bool,
    space: bool,
    precision: Option<usize>,
    letter: char,
}

/// Asymptote's `format(s, x)` for a real: the first `%…f`, `%…e` or `%…g` of `s` replaced
/// by x as C's printf writes it, then (unless the `#` flag is given) with trailing zeros of
/// the fraction dropped, a negative zero as 0, and in math mode (`$…$`) an exponent written
/// `m\!\times\!10^{k}`. `%%` is a percent sign. Text without a conversion is kept.
pub fn format_number(s: &str, x: f64) -> String {
    let mut out = String::new();
    let mut rest = s;
    let mut done = false;
    while let Some(i) = rest.find('%') {
        out.push_str(&rest[..i]);
        rest = &rest[i + 1..];
        if let Some(r) = rest.strip_prefix('%') {
            out.push('%');
            rest = r;
            continue;
        }
        let Some((conv, used)) = parse_conversion(rest) else {
            out.push('%');
            continue;
        };
        rest = &rest[used..];
        if !done {
            let math = out.matches('$').count() % 2 == 1;
            out.push_str(&convert(&conv, x, math));
            done = true;
        }
    }
    out.push_str(rest);
    out
}

fn parse_conversion(s: &str) -> Option<(Conversion, usize)> {
    let bytes = s.as_bytes();
    let mut i = 0;
    let mut c = Conversion {
        alternate: false,
        plus: false,
        space: false,
        precision: None,
        letter: 'g',
    };
    while i < bytes.len() && b"#+- 0".contains(&bytes[i]) {
        match bytes[i] {
            b'#' => c.alternate = true,
            b'+' => c.plus = true,
            b' ' => c.space = true,
            _ => {}
        }
        i += 1;
    }
    while i < bytes.len() && bytes[i].is_ascii_digit() {
        i += 1;
    }
    if i < bytes.len() && bytes[i] == b'.' {
        i += 1;
        let start = i;
        while i < bytes.len() && bytes[i].is_ascii_digit() {
            i += 1;
        }
        c.precision = Some(s[start..i].parse().unwrap_or(0).min(40));
    }
    let letter = *bytes.get(i)? as char;
    if !matches!(letter, 'f' | 'e' | 'g' | 'F' | 'E' | 'G') {
        return None;
    }
    c.letter = letter.to_ascii_lowercase();
    Some((c, i + 1))
}

/// `x` in the conversion's form, as described at [`format_number`].
fn convert(c: &Conversion, x: f64, math: bool) -> String {
    if !x.is_finite() {
        return if x.is_nan() {
            "nan".into()
        } else if x > 0.0 {
            "inf".into()
        } else {
            "-inf".into()
        };
    }
    let p = c.precision.unwrap_or(6);
    let (mut mantissa, exponent) = match c.letter {
        'f' => (format!("{:.*}", p, x.abs()), None),
        'e' => split_exp(x.abs(), p),
        _ => {
            let p = p.max(1);
            let (m, e) = split_exp(x.abs(), p - 1);
            let e = e.unwrap_or(0);
            if e < -4 || e >= p as i32 {
                let m = if c.alternate { m } else { trim_zeros(&m) };
                (m, Some(e))
            } else {
                let digits = (p as i32 - 1 - e).max(0) as usize;
                let f = format!("{:.*}", digits, x.abs());
                (if c.alternate { f } else { trim_zeros(&f) }, None)
            }
        }
    };
    if !c.alternate {
        mantissa = trim_zeros(&mantissa);
    }
    let zero = mantissa.chars().all(|ch| ch == '0' || ch == '.');
    let sign = if x < 0.0 && !(zero && exponent.is_none()) {
        "-"
    } else if c.plus {
        "+"
    } else if c.space {
        " "
    } else {
        ""
    };
    match exponent {
        None => format!("{sign}{mantissa}"),
        Some(e) if math => {
            if mantissa == "1" {
                format!("{sign}1\\!\\times\\!10^{{{e}}}")
            } else {
                format!("{sign}{mantissa}\\!\\times\\!10^{{{e}}}")
            }
        }
        Some(e) => format!(
            "{sign}{mantissa}e{}{:02}",
            if e < 0 { '-' } else { '+' },
            e.abs()
        ),
    }
}

/// x (≥ 0) as `d.ddd` with `digits` decimals and its decimal exponent.
fn split_exp(x: f64, digits: usize) -> (String, Option<i32>) {
    let s = format!("{:.*e}", digits, x);
    let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
    (m.to_string(), Some(e.parse().unwrap_or(0)))
}

fn trim_zeros(s: &str) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_step_and_n_together_make_at_most_max_ticks_minor_ticks() {
        let spec = TicksSpec {
            big_step: 1e-4,
            small_n: 10_000,
            ..TicksSpec::sided(0)
        };
        let fits = |_: &[f64]| true;
        let r = TickRange {
            a: 0.0,
            b: 1.0,
            tick_min: 0.0,
            tick_max: 1.0,
            divisor: &[1],
            fits: &fits,
        };
        let t = linear_ticks(&spec, &r);
        assert_eq!(t.major.len(), 10_001);
        assert!(t.minor.len() <= MAX_TICKS as usize, "{}", t.minor.len());
    }

    #[test]
    fn numbers_format_as_asy_writes_them() {
        // Each right-hand side is what asy 2.85 printed for `write(format(s, x))`.
        let cases = [
            ("$%.1f$", -0.0, "$0$"),
            ("$%.1f$", 0.0, "$0$"),
            ("$%.1f$", -1.5, "$-1.5$"),
            ("$%.1f$", 2.0, "$2$"),
            ("$%.4g$", -1.0, "$-1$"),
            ("$%.4g$", 1e-4, "$0.0001$"),
            ("$%.4g$", 1e-5, "$1\\!\\times\\!10^{-5}$"),
            ("$%.4g$", 25000.0, "$2.5\\!\\times\\!10^{4}$"),
            ("$%.4g$", 123456.0, "$1.235\\!\\times\\!10^{5}$"),
            ("$%.4g$", -2.5e-7, "$-2.5\\!\\times\\!10^{-7}$"),
            ("$%.2f$", 1.5, "$1.5$"),
            ("$%.2f$", -0.25, "$-0.25$"),
            ("$%.3f$", 10.0, "$10$"),
            ("%.2f", 1.5, "1.5"),
            ("$%#.2f$", 1.5, "$1.50$"),
            ("%.1f", 0.0, "0"),
        ];
        for (f, x, want) in cases {
            assert_eq!(format_number(f, x), want, "format({f:?}, {x})");
        }
    }

    #[test]
    fn formats_are_chosen_as_autoformat_chooses_them() {
        // asy 2.85: write(autoformat("", norm, values...)).
        assert_eq!(autoformat("", 2.0, &[0.0, 0.5, 1.0, 1.5, 2.0]), "$%.1f$");
        assert_eq!(autoformat("", 2.0, &[0.0, 1.0, 2.0]), "$%.4g$");
        assert_eq!(autoformat("", 1.0, &[-1.0, -0.5, 0.0, 0.5, 1.0]), "$%.1f$");
        assert_eq!(autoformat("", 0.3, &[0.0, 0.1, 0.2, 0.3]), "$%.1f$");
        let fives = [0.0, 5.0, 10.0, 15.0, 20.0, 25.0];
        assert_eq!(autoformat("", 25.0, &fives), "$%.4g$");
        assert_eq!(autoformat("", 1e5, &[0.0, 2e4, 4e4]), "$%.4g$");
        let twentieths = [0.0, 0.05, 0.1, 0.15, 0.2, 0.25];
        assert_eq!(autoformat("", 0.25, &twentieths), "$%.2f$");
    }

    #[allow(clippy::approx_constant)]
    #[test]
    fn autoscale_rounds_out_as_asy() {
        let b = autoscale(-1.0, 2.0);
        assert_eq!((b.min, b.max), (-1.0, 2.0));
        assert_eq!(divisors(-1, 2), vec![1, 3]);
        let b = autoscale(0.0, 1.0);
        assert_eq!((b.min, b.max), (0.0, 1.0));
        assert_eq!(b.divisor, vec![1, 2, 5, 10]);
        let b = autoscale(0.0, 3.14159);
        assert_eq!((b.min, b.max), (0.0, 4.0));
        // Huge and tiny ranges round out without overflow.
        let b = autoscale(1e15, 1e15 + 1.0);
        assert!(b.min <= 1e15 && b.max >= 1e15 + 1.0, "{b:?}");
        let b = autoscale(-1e300, 1e300);
        assert!(b.min <= -1e300 && b.max >= 1e300, "{b:?}");
        let b = autoscale(1e-300, 2e-300);
        assert!(b.min <= 1e-300 && b.max >= 2e-300, "{b:?}");
    }
}
