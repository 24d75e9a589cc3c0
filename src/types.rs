//! The static types of DQ and the implicit widenings between them.

use std::fmt;
use std::rc::Rc;

/// A static type. Cheap to clone: compound types share their parts.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Type {
    Void,
    Bool,
    Int,
    Real,
    String,
    Pair,
    Triple,
    Dual,
    Quat,
    DualQuat,
    Pen,
    Path,
    Path3,
    Surface,
    Projection,
    Light,
    /// Asymptote's `arrowbar`: `None`, `Arrow`, `Arrow3(size=6)`, …
    Arrow,
    /// The path terminator `cycle`; only meaningful after a join.
    Cycle,
    /// Asymptote's `Label`: a string with its alignment, position along a path and pen.
    Label,
    /// Asymptote's `position`: `BeginPoint`, `MidPoint`, `EndPoint`, `Relative(t)` or a time.
    Position,
    /// Asymptote's `picture`; DQ has one, `currentpicture`.
    Picture,
    /// Asymptote's `transform3`: an affine map of space.
    Transform3,
    /// Asymptote's `transform`: an affine map of the plane (held as the `transform3` that
    /// does the same at z = 0, see `render::planar`).
    Transform,
    /// Asymptote's axis placement (`YZZero`, `YZEquals(y, z)`, …).
    AxisPlacement,
    /// Asymptote's `ticks3` (`NoTicks3`, …).
    Ticks3,
    /// graph's 2-D `ticks` (`NoTicks`, `Ticks`, `LeftTicks(Step=1)`, …).
    Ticks,
    /// graph's `tickmodifier` (`NoZero`).
    TickModifier,
    /// graph's `interpolate`: how `graph` joins its points (`operator --`, `operator ..`).
    Interpolate,
    /// graph's `scaleT` of an axis (`Linear`, `Log`).
    ScaleT,
    /// A `marker` drawn at the nodes of a path.
    Marker,
    /// A `filltype` (`NoFill`, `Fill`, `UnFill`).
    FillType,
    /// A `frame`: in DQ, the one `legend()` makes.
    Frame,
    /// Asymptote's `animation` (module `animate`): frames for a movie.
    Animation,
    Array(Rc<Type>),
    Function(Rc<FunctionType>),
    /// A user-defined struct: its instances are shared references (as in Asymptote). The
    /// checker keeps the fields; the type itself is its identity.
    Struct(Rc<StructType>),
    /// The type of `null`: it widens to every struct type.
    Null,
    /// Accepts any value: only in the signatures of generic built-ins such as `write`.
    Any,
    /// The type variable `T` of a generic built-in's signature (`T[] reverse(T[] a)`): each
    /// call binds it from its arguments (src/check/generic.rs); no value has this type.
    Var,
    /// The type of an expression that already failed to check: compatible with everything so
    /// that one mistake is reported once.
    Error,
}

/// The type of a function value: what it returns and what it takes.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct FunctionType {
    pub ret: Type,
    pub params: Vec<Type>,
}

/// A struct type's identity: the checker numbers every `struct` declaration it checks, so two
/// structs of one name (in different scopes) are different types.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct StructType {
    pub id: u32,
    pub name: Rc<str>,
}

/// An implicit widening, inserted by the checker.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Conversion {
    IntToReal,
    RealToDual,
    RealToQuat,
    DualToDualQuat,
    QuatToDualQuat,
    TripleToQuat,
    /// The talk's library's cast of a Quaternion to a triple (its point: vec(q)/w, or vec(q)
    /// when |w| < realEpsilon); implicit only after an import of quaternion.asy.
    QuatToPoint,
    PairToPath,
    TripleToPath3,
    StringToLabel,
    RealToPosition,
}

impl Type {
    pub fn array(elem: Type) -> Type {
        Type::Array(Rc::new(elem))
    }
    pub fn function(ret: Type, params: Vec<Type>) -> Type {
        Type::Function(Rc::new(FunctionType { ret, params }))
    }
    /// The element type of an array type.
    pub fn element(&self) -> Option<&Type> {
        match self {
            Type::Array(e) => Some(e),
            _ => None,
        }
    }
    /// Whether the type variable `T` occurs in this type.
    pub fn has_var(&self) -> bool {
        match self {
            Type::Var => true,
            Type::Array(e) => e.has_var(),
            Type::Function(f) => f.ret.has_var() || f.params.iter().any(Type::has_var),
            _ => false,
        }
    }
    /// This type with `T` replaced by `t`.
    pub fn substitute_var(&self, t: &Type) -> Type {
        match self {
            Type::Var => t.clone(),
            Type::Array(e) if e.has_var() => Type::array(e.substitute_var(t)),
            Type::Function(f) if self.has_var() => Type::function(
                f.ret.substitute_var(t),
                f.params.iter().map(|p| p.substitute_var(t)).collect(),
            ),
            other => other.clone(),
        }
    }
    pub fn is_numeric(&self) -> bool {
        matches!(self, Type::Int | Type::Real)
    }
    /// The built-in type with this name, as written in source.
    pub fn from_name(name: &str) -> Option<Type> {
        Some(match name {
            "void" => Type::Void,
            "bool" => Type::Bool,
            "int" => Type::Int,
            "real" => Type::Real,
            "string" => Type::String,
            "pair" => Type::Pair,
            "triple" => Type::Triple,
            "dual" => Type::Dual,
            "quat" => Type::Quat,
            "dualquat" => Type::DualQuat,
            "pen" => Type::Pen,
            "path" => Type::Path,
            "path3" => Type::Path3,
            // Asymptote's guides are paths not yet resolved; DQ resolves a path as it is built,
            // so a guide is a path.
            "guide" => Type::Path,
            "guide3" => Type::Path3,
            "surface" => Type::Surface,
            "projection" => Type::Projection,
            "light" => Type::Light,
            "arrowbar" => Type::Arrow,
            "Label" => Type::Label,
            "position" => Type::Position,
            "picture" => Type::Picture,
            "transform3" => Type::Transform3,
            "transform" => Type::Transform,
            "axis" => Type::AxisPlacement,
            "ticks3" => Type::Ticks3,
            "ticks" => Type::Ticks,
            "tickmodifier" => Type::TickModifier,
            "interpolate" => Type::Interpolate,
            "scaleT" => Type::ScaleT,
            "marker" => Type::Marker,
            "filltype" => Type::FillType,
            "frame" => Type::Frame,
            "animation" => Type::Animation,
            "ScrewMotion" => Type::function(Type::DualQuat, vec![Type::DualQuat]),
            _ => return None,
        })
    }
    /// The names of the built-in types, for completion and "did you mean".
    pub const NAMES: &'static [&'static str] = &[
        "void",
        "bool",
        "int",
        "real",
        "string",
        "pair",
        "triple",
        "dual",
        "quat",
        "dualquat",
        "pen",
        "path",
        "path3",
        "guide",
        "guide3",
        "surface",
        "projection",
        "light",
        "arrowbar",
        "Label",
        "position",
        "picture",
        "transform3",
        "transform",
        "axis",
        "ticks3",
        "ticks",
        "tickmodifier",
        "interpolate",
        "scaleT",
        "marker",
        "filltype",
        "frame",
        "animation",
        "ScrewMotion",
    ];

    /// The implicit widening steps from `self` to `to`, or `None` if it cannot be widened: the
    /// one table behind both the checker's conversions and the overload costs
    /// ([`Type::widening_cost`]). int → real → dual → dualquat, real → quat → dualquat,
    /// dual → dualquat; a triple becomes a pure quaternion only where a quat or dualquat is
    /// expected; a pair is a one-point path and a triple a one-point path3.
    pub fn widening(&self, to: &Type) -> Option<&'static [Conversion]> {
        use Conversion::*;
        use Type::*;
        Some(match (self, to) {
            (a, b) if a == b => &[],
            (Int, Real) => &[IntToReal],
            (Int, Dual) => &[IntToReal, RealToDual],
            (Int, Quat) => &[IntToReal, RealToQuat],
            (Int, DualQuat) => &[IntToReal, RealToDual, DualToDualQuat],
            (Real, Dual) => &[RealToDual],
            (Real, Quat) => &[RealToQuat],
            (Real, DualQuat) => &[RealToDual, DualToDualQuat],
            (Dual, DualQuat) => &[DualToDualQuat],
            (Quat, DualQuat) => &[QuatToDualQuat],
            (Triple, Quat) => &[TripleToQuat],
            (Triple, DualQuat) => &[TripleToQuat, QuatToDualQuat],
            (Pair, Path) => &[PairToPath],
            (Triple, Path3) => &[TripleToPath3],
            // Asymptote's casts: a string is a Label, a number a position (a node time).
            (String, Label) => &[StringToLabel],
            (Real, Position) => &[RealToPosition],
            (Int, Position) => &[IntToReal, RealToPosition],
            // `null` is already every struct's empty reference: no step, and no cost.
            (Null, Struct(_)) => &[],
            _ => return None,
        })
    }

    /// The cost of widening a value of type `self` to `to` implicitly, or `None` if it cannot
    /// be: the number of its steps ([`Type::widening`]), which ranks overloads (an exact match
    /// is 0). `any` (of `write`) takes every value at a cost above any widening.
    pub fn widening_cost(&self, to: &Type) -> Option<u32> {
        if self == to || *self == Type::Error || *to == Type::Error {
            return Some(0);
        }
        if *to == Type::Any {
            return (*self != Type::Void).then_some(8);
        }
        self.widening(to).map(|steps| steps.len() as u32)
    }

    /// The type both operands of an arithmetic operator widen to, if any: the smallest type in
    /// the widening lattice above both (int, real, dual, quat, dualquat; a triple joins only
    /// with quat or dualquat).
    pub fn arithmetic_join(a: &Type, b: &Type) -> Option<Type> {
        use Type::*;
        const ORDER: [Type; 5] = [Int, Real, Dual, Quat, DualQuat];
        if a == b {
            return Some(a.clone());
        }
        let joins_triple = |t: &Type| matches!(t, Quat | DualQuat | Error);
        if (*a == Triple && !joins_triple(b)) || (*b == Triple && !joins_triple(a)) {
            return None;
        }
        for t in ORDER.iter().chain(std::iter::once(&Triple)) {
            if a.widening_cost(t).is_some() && b.widening_cost(t).is_some() {
                // dual and quat are incomparable: they meet in dualquat.
                return Some(t.clone());
            }
        }
        None
    }
}

impl fmt::Display for Type {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Type::Void => f.write_str("void"),
            Type::Bool => f.write_str("bool"),
            Type::Int => f.write_str("int"),
            Type::Real => f.write_str("real"),
            Type::String => f.write_str("string"),
            Type::Pair => f.write_str("pair"),
            Type::Triple => f.write_str("triple"),
            Type::Dual => f.write_str("dual"),
            Type::Quat => f.write_str("quat"),
            Type::DualQuat => f.write_str("dualquat"),
            Type::Pen => f.write_str("pen"),
            Type::Path => f.write_str("path"),
            Type::Path3 => f.write_str("path3"),
            Type::Surface => f.write_str("surface"),
            Type::Projection => f.write_str("projection"),
            Type::Light => f.write_str("light"),
            Type::Arrow => f.write_str("arrowbar"),
            Type::Cycle => f.write_str("cycle"),
            Type::Label => f.write_str("Label"),
            Type::Position => f.write_str("position"),
            Type::Picture => f.write_str("picture"),
            Type::Transform3 => f.write_str("transform3"),
            Type::Transform => f.write_str("transform"),
            Type::AxisPlacement => f.write_str("axis"),
            Type::Ticks3 => f.write_str("ticks3"),
            Type::Ticks => f.write_str("ticks"),
            Type::TickModifier => f.write_str("tickmodifier"),
            Type::Interpolate => f.write_str("interpolate"),
            Type::ScaleT => f.write_str("scaleT"),
            Type::Marker => f.write_str("marker"),
            Type::FillType => f.write_str("filltype"),
            Type::Frame => f.write_str("frame"),
            Type::Animation => f.write_str("animation"),
            Type::Array(e) => write!(f, "{e}[]"),
            Type::Function(ft) => {
                write!(f, "{}(", ft.ret)?;
                for (i, p) in ft.params.iter().enumerate() {
                    if i > 0 {
                        f.write_str(", ")?;
                    }
                    write!(f, "{p}")?;
                }
                f.write_str(")")
            }
            Type::Struct(s) => f.write_str(&s.name),
            Type::Null => f.write_str("null"),
            Type::Any => f.write_str("any"),
            Type::Var => f.write_str("T"),
            Type::Error => f.write_str("<error>"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn widening_follows_the_spec_lattice() {
        assert_eq!(Type::Int.widening_cost(&Type::DualQuat), Some(3));
        assert_eq!(Type::Triple.widening_cost(&Type::Quat), Some(1));
        assert_eq!(Type::Triple.widening_cost(&Type::Real), None);
        assert_eq!(Type::Real.widening_cost(&Type::Int), None);
        assert_eq!(Type::Dual.widening_cost(&Type::Quat), None);
    }

    #[test]
    fn arithmetic_join_meets_dual_and_quat_in_dualquat() {
        use Type::*;
        assert_eq!(Type::arithmetic_join(&Int, &Real), Some(Real));
        assert_eq!(Type::arithmetic_join(&Dual, &Quat), Some(DualQuat));
        assert_eq!(Type::arithmetic_join(&Triple, &Quat), Some(Quat));
        assert_eq!(Type::arithmetic_join(&Triple, &Real), None);
        assert_eq!(Type::arithmetic_join(&Triple, &Triple), Some(Triple));
        assert_eq!(Type::arithmetic_join(&Int, &Dual), Some(Dual));
    }

    #[test]
    fn display_of_function_types() {
        let t = Type::function(Type::DualQuat, vec![Type::DualQuat]);
        assert_eq!(t.to_string(), "dualquat(dualquat)");
        assert_eq!(Type::array(Type::array(Type::Real)).to_string(), "real[][]");
    }
}
