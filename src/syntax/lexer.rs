//! The lexer: source text to tokens with byte spans (logos), plus the fix-ups logos cannot do
//! alone: numbers (so that `2eps` is `2` then `eps` and `1..x` is `1`, `..`, `x`), the two kinds
//! of string literal, block comments, and the synthetic [`Token::Juxt`] that marks implicit
//! scaling (`2x`, `3sin(t)`, `2(a+b)`).

use crate::diagnostic::{Diagnostic, Phase};
use crate::syntax::ast::{FileId, Span};
use logos::{FilterResult, Logos};
use std::fmt;
use std::rc::Rc;

/// A numeric literal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Num {
    Int(i64),
    Real(f64),
}

/// What went wrong while lexing; turned into a [`Diagnostic`] by [`lex`].
#[derive(Clone, Debug, Default, PartialEq)]
pub enum LexError {
    #[default]
    UnexpectedChar,
    IntOverflow,
    UnterminatedString,
    UnterminatedComment,
    /// An unknown escape in a `'...'` string: its byte offset from the token start, and the
    /// character after the backslash.
    BadEscape(usize, char),
}

/// A token. `Juxt` never comes from the source text: [`lex`] inserts it between a numeric
/// literal and an identifier or `(` that directly follows it.
#[derive(Logos, Clone, Debug, PartialEq)]
#[logos(error = LexError)]
#[logos(skip r"[ \t\r\n\f\u{feff}]+")]
#[logos(skip(r"//[^\n]*", allow_greedy = true))]
pub enum Token {
    #[token("/*", block_comment)]
    BlockComment,

    // Keywords.
    #[token("if")]
    If,
    #[token("else")]
    Else,
    #[token("while")]
    While,
    #[token("do")]
    Do,
    #[token("for")]
    For,
    #[token("break")]
    Break,
    #[token("continue")]
    Continue,
    #[token("return")]
    Return,
    #[token("typedef")]
    Typedef,
    #[token("using")]
    Using,
    #[token("import")]
    Import,
    #[token("include")]
    Include,
    #[token("new")]
    New,
    #[token("var")]
    Var,
    #[token("true")]
    True,
    #[token("false")]
    False,
    #[token("cycle")]
    Cycle,

    #[regex(r"[\p{L}_][\p{L}\p{N}_]*", |lex| Rc::<str>::from(lex.slice()))]
    Ident(Rc<str>),

    #[regex(r"[0-9]+", int_or_real)]
    #[regex(r"\.[0-9]+", leading_dot_real)]
    Number(Num),

    #[token("\"", double_quoted)]
    #[token("'", single_quoted)]
    Str(Rc<str>),

    // Operators and punctuation.
    #[token("+")]
    Plus,
    #[token("-")]
    Minus,
    #[token("*")]
    Star,
    #[token("/")]
    Slash,
    #[token("#")]
    Hash,
    #[token("%")]
    Percent,
    #[token("^")]
    Caret,
    #[token("**")]
    StarStar,
    #[token("<")]
    Lt,
    #[token("<=")]
    Le,
    #[token(">")]
    Gt,
    #[token(">=")]
    Ge,
    #[token("==")]
    EqEq,
    #[token("!=")]
    Ne,
    #[token("&&")]
    AndAnd,
    #[token("||")]
    OrOr,
    #[token("!")]
    Bang,
    #[token("?")]
    Question,
    #[token(":")]
    Colon,
    #[token("=")]
    Assign,
    #[token("+=")]
    PlusAssign,
    #[token("-=")]
    MinusAssign,
    #[token("*=")]
    StarAssign,
    #[token("/=")]
    SlashAssign,
    #[token("^=")]
    CaretAssign,
    #[token("++")]
    PlusPlus,
    #[token("--")]
    MinusMinus,
    #[token("..")]
    DotDot,
    #[token(".")]
    Dot,
    #[token(",")]
    Comma,
    #[token(";")]
    Semi,
    #[token("(")]
    LParen,
    #[token(")")]
    RParen,
    #[token("[")]
    LBracket,
    #[token("]")]
    RBracket,
    #[token("{")]
    LBrace,
    #[token("}")]
    RBrace,

    /// Implicit multiplication (inserted by [`lex`], never matched by logos).
    Juxt,
}

/// Every keyword, for completion.
pub const KEYWORDS: &[&str] = &[
    "if", "else", "while", "do", "for", "break", "continue", "return", "typedef", "using",
    "import", "include", "new", "var", "true", "false", "cycle",
];

fn block_comment(lex: &mut logos::Lexer<Token>) -> FilterResult<(), LexError> {
    match lex.remainder().find("*/") {
        Some(n) => {
            lex.bump(n + 2);
            FilterResult::Skip
        }
        None => {
            lex.bump(lex.remainder().len());
            FilterResult::Error(LexError::UnterminatedComment)
        }
    }
}

/// `"..."`: only `\"` and `\\` are escapes; any other backslash stays.
fn double_quoted(lex: &mut logos::Lexer<Token>) -> Result<Rc<str>, LexError> {
    let rest = lex.remainder();
    let mut out = String::new();
    let mut chars = rest.char_indices();
    while let Some((i, c)) = chars.next() {
        match c {
            '"' => {
                lex.bump(i + 1);
                return Ok(out.into());
            }
            '\\' => match rest.get(i + 1..).and_then(|s| s.chars().next()) {
                Some(e @ ('"' | '\\')) => {
                    out.push(e);
                    chars.next();
                }
                _ => out.push('\\'),
            },
            c => out.push(c),
        }
    }
    lex.bump(rest.len());
    Err(LexError::UnterminatedString)
}

/// `'...'`: the C escapes.
fn single_quoted(lex: &mut logos::Lexer<Token>) -> Result<Rc<str>, LexError> {
    let rest = lex.remainder();
    let mut out = String::new();
    let mut chars = rest.char_indices();
    let mut bad = None;
    while let Some((i, c)) = chars.next() {
        match c {
            '\'' => {
                lex.bump(i + 1);
                return match bad {
                    Some(e) => Err(e),
                    None => Ok(out.into()),
                };
            }
            '\\' => match chars.next() {
                Some((_, e)) => {
                    let decoded = match e {
                        'n' => '\n',
                        't' => '\t',
                        'r' => '\r',
                        '0' => '\0',
                        'a' => '\u{7}',
                        'b' => '\u{8}',
                        'f' => '\u{c}',
                        'v' => '\u{b}',
                        '\\' | '\'' | '"' | '?' => e,
                        other => {
                            if bad.is_none() {
                                // +1 for the opening quote.
                                bad = Some(LexError::BadEscape(i + 1, other));
                            }
                            other
                        }
                    };
                    out.push(decoded);
                }
                None => break,
            },
            c => out.push(c),
        }
    }
    lex.bump(rest.len());
    Err(LexError::UnterminatedString)
}

/// The digits are matched; take a fraction (`1.5`, `1.`, but not the `.` of `1..2`) and an
/// exponent (`1e-3`, but not the `e` of `2eps`) by hand.
fn int_or_real(lex: &mut logos::Lexer<Token>) -> Result<Num, LexError> {
    let rest = lex.remainder().as_bytes();
    let mut n = 0;
    let mut real = false;
    if rest.first() == Some(&b'.') && rest.get(1) != Some(&b'.') {
        real = true;
        n = 1;
        while rest.get(n).is_some_and(u8::is_ascii_digit) {
            n += 1;
        }
    }
    let e = exponent_len(rest.get(n..).unwrap_or(&[]));
    if e > 0 {
        real = true;
        n += e;
    }
    lex.bump(n);
    let text = lex.slice();
    if real {
        text.parse::<f64>()
            .map(Num::Real)
            .map_err(|_| LexError::UnexpectedChar)
    } else {
        text.parse::<i64>()
            .map(Num::Int)
            .map_err(|_| LexError::IntOverflow)
    }
}

fn leading_dot_real(lex: &mut logos::Lexer<Token>) -> Result<Num, LexError> {
    let e = exponent_len(lex.remainder().as_bytes());
    lex.bump(e);
    lex.slice()
        .parse::<f64>()
        .map(Num::Real)
        .map_err(|_| LexError::UnexpectedChar)
}

/// The length of an exponent `e12`, `E+4`, `e-3` at the start of `s`, or 0.
fn exponent_len(s: &[u8]) -> usize {
    if !matches!(s.first(), Some(b'e' | b'E')) {
        return 0;
    }
    let sign = usize::from(matches!(s.get(1), Some(b'+' | b'-')));
    let digits = s
        .get(1 + sign..)
        .unwrap_or(&[])
        .iter()
        .take_while(|b| b.is_ascii_digit())
        .count();
    if digits == 0 {
        0
    } else {
        1 + sign + digits
    }
}

impl Token {
    /// How the token is named in messages.
    pub fn describe(&self) -> String {
        match self {
            Token::Ident(name) => format!("identifier `{name}`"),
            Token::Number(Num::Int(i)) => format!("number `{i}`"),
            Token::Number(Num::Real(r)) => format!("number `{r:?}`"),
            Token::Str(_) => "a string".to_string(),
            Token::Juxt => "implicit multiplication".to_string(),
            t => format!("`{t}`"),
        }
    }
}

impl fmt::Display for Token {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = match self {
            Token::BlockComment => "/*",
            Token::If => "if",
            Token::Else => "else",
            Token::While => "while",
            Token::Do => "do",
            Token::For => "for",
            Token::Break => "break",
            Token::Continue => "continue",
            Token::Return => "return",
            Token::Typedef => "typedef",
            Token::Using => "using",
            Token::Import => "import",
            Token::Include => "include",
            Token::New => "new",
            Token::Var => "var",
            Token::True => "true",
            Token::False => "false",
            Token::Cycle => "cycle",
            Token::Ident(name) => return write!(f, "{name}"),
            Token::Number(Num::Int(i)) => return write!(f, "{i}"),
            Token::Number(Num::Real(r)) => return write!(f, "{r:?}"),
            Token::Str(s) => return write!(f, "{s:?}"),
            Token::Plus => "+",
            Token::Minus => "-",
            Token::Star => "*",
            Token::Slash => "/",
            Token::Hash => "#",
            Token::Percent => "%",
            Token::Caret => "^",
            Token::StarStar => "**",
            Token::Lt => "<",
            Token::Le => "<=",
            Token::Gt => ">",
            Token::Ge => ">=",
            Token::EqEq => "==",
            Token::Ne => "!=",
            Token::AndAnd => "&&",
            Token::OrOr => "||",
            Token::Bang => "!",
            Token::Question => "?",
            Token::Colon => ":",
            Token::Assign => "=",
            Token::PlusAssign => "+=",
            Token::MinusAssign => "-=",
            Token::StarAssign => "*=",
            Token::SlashAssign => "/=",
            Token::CaretAssign => "^=",
            Token::PlusPlus => "++",
            Token::MinusMinus => "--",
            Token::DotDot => "..",
            Token::Dot => ".",
            Token::Comma => ",",
            Token::Semi => ";",
            Token::LParen => "(",
            Token::RParen => ")",
            Token::LBracket => "[",
            Token::RBracket => "]",
            Token::LBrace => "{",
            Token::RBrace => "}",
            Token::Juxt => "*",
        };
        f.write_str(s)
    }
}

/// Lexes the whole source: the tokens that lexed (with byte spans) and a diagnostic for every
/// stretch that did not. Inserts [`Token::Juxt`] for implicit scaling.
pub fn lex(src: &str, file: FileId) -> (Vec<(Token, Span)>, Vec<Diagnostic>) {
    let mut tokens: Vec<(Token, Span)> = Vec::new();
    let mut diags = Vec::new();
    let mut lexer = Token::lexer(src);
    // Consecutive unexpected characters are reported once.
    let mut bad_run: Option<(usize, usize)> = None;
    let flush = |run: &mut Option<(usize, usize)>, diags: &mut Vec<Diagnostic>| {
        if let Some((s, e)) = run.take() {
            let text = src.get(s..e).unwrap_or("");
            let what = if text.chars().count() == 1 {
                format!("unexpected character `{}`", text.escape_debug())
            } else {
                format!("unexpected characters `{}`", text.escape_debug())
            };
            diags.push(
                Diagnostic::new(Phase::Lexical, Span::new(file, s, e), what)
                    .with_label("not part of any token"),
            );
        }
    };
    while let Some(result) = lexer.next() {
        let r = lexer.span();
        match result {
            Ok(tok) => {
                flush(&mut bad_run, &mut diags);
                let span = Span::new(file, r.start, r.end);
                if let Some((Token::Number(_), prev)) = tokens.last() {
                    if prev.end == span.start && matches!(tok, Token::Ident(_) | Token::LParen) {
                        let at = Span::new(file, r.start, r.start);
                        tokens.push((Token::Juxt, at));
                    }
                }
                tokens.push((tok, span));
            }
            Err(LexError::UnexpectedChar) => match &mut bad_run {
                Some((_, e)) if *e == r.start => *e = r.end,
                _ => {
                    flush(&mut bad_run, &mut diags);
                    bad_run = Some((r.start, r.end));
                }
            },
            Err(e) => {
                flush(&mut bad_run, &mut diags);
                let d = match e {
                    LexError::IntOverflow => Diagnostic::new(
                        Phase::Lexical,
                        Span::new(file, r.start, r.end),
                        "integer literal too large for a 64-bit int",
                    )
                    .with_label(format!("larger than {}", i64::MAX))
                    .with_note("write it as a real, e.g. `1e20`"),
                    LexError::UnterminatedString => Diagnostic::new(
                        Phase::Lexical,
                        Span::new(file, r.start, r.start + 1),
                        "unterminated string literal",
                    )
                    .with_label("this string is never closed"),
                    LexError::UnterminatedComment => Diagnostic::new(
                        Phase::Lexical,
                        Span::new(file, r.start, (r.start + 2).min(src.len())),
                        "unterminated block comment",
                    )
                    .with_label("this `/*` has no matching `*/`"),
                    LexError::BadEscape(off, c) => {
                        let s = r.start + off;
                        let end = s + 1 + c.len_utf8();
                        Diagnostic::new(
                            Phase::Lexical,
                            Span::new(file, s, end.min(r.end)),
                            format!("unknown escape `\\{c}` in a '...' string"),
                        )
                        .with_label("unknown escape")
                        .with_note("'...' strings take \\n \\t \\r \\0 \\\\ \\' \\\"; \"...\" strings keep backslashes")
                    }
                    LexError::UnexpectedChar => continue,
                };
                diags.push(d);
            }
        }
    }
    flush(&mut bad_run, &mut diags);
    join_operator_values(&mut tokens);
    (tokens, diags)
}

/// Asymptote's `operator --` and `operator ..` as values (graph's `join` argument,
/// `graph(f, a, b, operator ..)`): the two tokens before a `,` or `)` become one identifier,
/// `operator --`, which no source can spell otherwise, bound by the library.
fn join_operator_values(tokens: &mut Vec<(Token, Span)>) {
    let mut i = 0;
    while i + 2 < tokens.len() {
        let is_operator = matches!(&tokens[i].0, Token::Ident(n) if &**n == "operator");
        let op = match tokens[i + 1].0 {
            Token::DotDot => Some("operator .."),
            Token::MinusMinus => Some("operator --"),
            _ => None,
        };
        let closes = matches!(tokens[i + 2].0, Token::Comma | Token::RParen);
        if let (true, Some(name), true) = (is_operator, op, closes) {
            let span = Span {
                end: tokens[i + 1].1.end,
                ..tokens[i].1
            };
            tokens[i] = (Token::Ident(name.into()), span);
            tokens.remove(i + 1);
        }
        i += 1;
    }
}
