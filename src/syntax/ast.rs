//! The abstract syntax tree, as the parser produces it. Every node carries its [`Span`].
//!
//! The tree is untyped: names are plain identifiers and type names are unresolved. The checker
//! (`crate::check`) turns it into the resolved, typed program the evaluator runs.

use std::rc::Rc;

pub use crate::span::{FileId, Span};

/// An identifier with its span.
#[derive(Clone, Debug, PartialEq)]
pub struct Ident {
    pub name: Rc<str>,
    pub span: Span,
}

/// A whole source file.
#[derive(Clone, Debug, PartialEq)]
pub struct Program {
    pub stmts: Vec<Stmt>,
}

/// A type as written: `real`, `dual[][]`, `ScrewMotion`, or (for parameters declared as
/// `real f(real)`) a function type.
#[derive(Clone, Debug, PartialEq)]
pub struct TypeExpr {
    pub kind: TypeExprKind,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum TypeExprKind {
    /// A named type: built-in (`real`, `dualquat`, `pen`, …) or a typedef.
    Named(Ident),
    /// `T[]`.
    Array(Box<TypeExpr>),
    /// `R(T1, T2)`: the type of a function; parameter names, if written, are dropped.
    Function {
        ret: Box<TypeExpr>,
        params: Vec<TypeExpr>,
    },
}

#[derive(Clone, Debug, PartialEq)]
pub struct Stmt {
    pub kind: StmtKind,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum StmtKind {
    /// `;`
    Empty,
    /// `expr;`
    Expr(Expr),
    /// `real x = 1, y;` or `var q = quat(1, 0, 0, 0);` (`ty` is `None` for `var`).
    VarDecl {
        ty: Option<TypeExpr>,
        vars: Vec<VarDeclarator>,
    },
    /// `real f(real x, real y = 2) { … }`
    Function(Rc<FunctionDef>),
    /// `{ … }`
    Block(Vec<Stmt>),
    If {
        cond: Expr,
        then: Box<Stmt>,
        otherwise: Option<Box<Stmt>>,
    },
    While {
        cond: Expr,
        body: Box<Stmt>,
    },
    DoWhile {
        body: Box<Stmt>,
        cond: Expr,
    },
    /// `for (init; cond; step) body`; `init` is a declaration or an expression statement.
    For {
        init: Option<Box<Stmt>>,
        cond: Option<Expr>,
        step: Vec<Expr>,
        body: Box<Stmt>,
    },
    /// `for (T x : array) body` (`ty` is `None` for `var`).
    ForEach {
        ty: Option<TypeExpr>,
        var: Ident,
        iterable: Expr,
        body: Box<Stmt>,
    },
    Break,
    Continue,
    Return(Option<Expr>),
    /// `typedef real F(real);` and `using F = real(real);` both give a name to a type.
    Typedef {
        name: Ident,
        ty: TypeExpr,
    },
    /// `import three;` (a module name, accepted and ignored) or `import "lib.dq";` (a file).
    Import(Import),
    /// `struct Name { … }`: a user-defined type (see [`StructDef`]).
    Struct(Rc<StructDef>),
    /// `static T x = …;` or `static T f(…) {…}` in a struct's body: one variable or function
    /// of the struct, not of each instance, read as `Name.x`.
    Static(Box<Stmt>),
    /// `include "file";`: the file's text, checked as if written here (top level only).
    Include {
        path: Rc<str>,
        span: Span,
    },
}

/// `struct Name { real x = 1; int n; }`: the body's statements, of which the checker accepts
/// field declarations.
#[derive(Clone, Debug, PartialEq)]
pub struct StructDef {
    pub name: Ident,
    pub body: Vec<Stmt>,
    /// The whole definition.
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Import {
    Module(Ident),
    File {
        path: Rc<str>,
        span: Span,
        /// The `as NAME` of `import "lib.asy" as NAME;`.
        alias: Option<Ident>,
    },
}

#[derive(Clone, Debug, PartialEq)]
pub struct VarDeclarator {
    pub name: Ident,
    pub init: Option<Expr>,
}

/// A named function (`name` is `Some`) or an anonymous one (`new T(T1 a) { … }`).
#[derive(Clone, Debug, PartialEq)]
pub struct FunctionDef {
    pub name: Option<Ident>,
    pub ret: TypeExpr,
    pub params: Vec<Param>,
    pub body: Vec<Stmt>,
    /// The whole definition.
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Param {
    pub ty: TypeExpr,
    pub name: Ident,
    pub default: Option<Expr>,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Expr {
    pub kind: ExprKind,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum ExprKind {
    Int(i64),
    Real(f64),
    /// A string literal, escapes already processed.
    Str(Rc<str>),
    Bool(bool),
    /// The path terminator `cycle`.
    Cycle,
    Name(Ident),
    /// `(a, b)` or `(a, b, c)`: a pair or a triple literal (always 2 or 3 elements).
    Tuple(Vec<Expr>),
    /// `{a, b, c}`: an array literal; its element type comes from context.
    ArrayLit(Vec<Expr>),
    /// `new real[] {1, 2}` (`init` is `Some`, `sizes` is empty) or `new real[n]` / `new real[n][m]`
    /// (`sizes` lists the given lengths). `elem` is the element type of the array made (`real`
    /// for `new real[n]`, `real[]` for `new real[][] {…}` and `new real[n][m]`); `dims` is the
    /// number of `[]`/`[n]` written.
    NewArray {
        elem: TypeExpr,
        dims: usize,
        sizes: Vec<Expr>,
        init: Option<Vec<Expr>>,
    },
    /// `new T(T1 a) { … }`
    Lambda(Rc<FunctionDef>),
    /// `new Name`: a new instance of a struct, its fields at their defaults.
    New(TypeExpr),
    Unary(UnaryOp, Box<Expr>),
    Binary(BinaryOp, Box<Expr>, Box<Expr>),
    /// `a = b` (`op` is `None`) or `a += b` etc.
    Assign {
        op: Option<BinaryOp>,
        target: Box<Expr>,
        value: Box<Expr>,
    },
    /// `++a`, `--a`, `a++`, `a--`.
    IncDec {
        increment: bool,
        prefix: bool,
        target: Box<Expr>,
    },
    Ternary {
        cond: Box<Expr>,
        then: Box<Expr>,
        otherwise: Box<Expr>,
    },
    Call {
        callee: Box<Expr>,
        args: Vec<Arg>,
    },
    /// `(T) e` (one argument, `parenthesised` false) or `(T)(args)` (`parenthesised` true): a
    /// cast when `T` names a type; otherwise `(f)(args)` is the call of `f` (the checker
    /// decides, the parser cannot tell type names from others).
    Cast {
        ty: TypeExpr,
        args: Vec<Arg>,
        parenthesised: bool,
    },
    Index {
        target: Box<Expr>,
        index: Box<Expr>,
    },
    /// `a[i:j]`, `a[i:]`, `a[:j]`, `a[:]`: a copy of part of an array.
    Slice {
        target: Box<Expr>,
        start: Option<Box<Expr>>,
        end: Option<Box<Expr>>,
    },
    Field {
        target: Box<Expr>,
        field: Ident,
    },
    /// Stands where the parser recovered from a syntax error (already reported).
    Error,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Arg {
    /// `Some` for a named argument `name = value`.
    pub name: Option<Ident>,
    pub value: Expr,
    pub span: Span,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum UnaryOp {
    Neg,
    Plus,
    Not,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BinaryOp {
    Add,
    Sub,
    Mul,
    Div,
    /// `#`: integer division rounding down.
    IntDiv,
    /// `%`
    Mod,
    /// `^` and `**`
    Pow,
    Lt,
    Le,
    Gt,
    Ge,
    Eq,
    Ne,
    And,
    Or,
    /// `--`: a straight path join.
    Line,
    /// `..`: a smooth path join.
    Curve,
}

impl BinaryOp {
    /// The operator as written.
    pub fn symbol(self) -> &'static str {
        use BinaryOp::*;
        match self {
            Add => "+",
            Sub => "-",
            Mul => "*",
            Div => "/",
            IntDiv => "#",
            Mod => "%",
            Pow => "^",
            Lt => "<",
            Le => "<=",
            Gt => ">",
            Ge => ">=",
            Eq => "==",
            Ne => "!=",
            And => "&&",
            Or => "||",
            Line => "--",
            Curve => "..",
        }
    }
}

impl UnaryOp {
    pub fn symbol(self) -> &'static str {
        match self {
            UnaryOp::Neg => "-",
            UnaryOp::Plus => "+",
            UnaryOp::Not => "!",
        }
    }
}

impl Drop for Expr {
    /// Operator chains (`a + b + …` with thousands of terms) nest as deep as they are long;
    /// see `deep_drop.rs`.
    fn drop(&mut self) {
        crate::deep_drop::drop_operands(self);
    }
}

impl crate::deep_drop::Operands for Expr {
    fn operands(&mut self) -> [Option<&mut Self>; 3] {
        let boxed: [Option<&mut Box<Expr>>; 3] = match &mut self.kind {
            ExprKind::Unary(_, a) => [Some(a), None, None],
            ExprKind::Binary(_, a, b) => [Some(a), Some(b), None],
            ExprKind::Assign { target, value, .. } => [Some(target), Some(value), None],
            ExprKind::IncDec { target, .. } => [Some(target), None, None],
            ExprKind::Ternary {
                cond,
                then,
                otherwise,
            } => [Some(cond), Some(then), Some(otherwise)],
            ExprKind::Call { callee, .. } => [Some(callee), None, None],
            ExprKind::Index { target, index } => [Some(target), Some(index), None],
            ExprKind::Slice { target, start, end } => [Some(target), start.as_mut(), end.as_mut()],
            ExprKind::Field { target, .. } => [Some(target), None, None],
            _ => [None, None, None],
        };
        boxed.map(|b| b.map(|b| &mut **b))
    }

    fn leaf(span_of: &Self) -> Self {
        Expr {
            kind: ExprKind::Error,
            span: span_of.span,
        }
    }
}
