//! Lays the pieces out again: a statement a line, indentation by braces and brackets (four
//! spaces), spaces around binary operators and after commas, the line breaks the author put
//! inside an expression kept, blank lines kept (at most one), comments where they were.
//!
//! Only white space changes: the tokens and comments come out in their order, as written.

use super::pieces::{Kind, Piece};
use crate::syntax::ast::FileId;
use crate::syntax::lexer::{self, Token};

const INDENT: &str = "    ";

/// What a piece of code opened.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Frame {
    /// A `{` of statements, and whether it is the body of a `do`.
    Block { do_body: bool },
    /// `(`, `[` or the `{` of an array: the closing token.
    Group(char),
    /// The `(` of a call, where `name=value` is a named argument.
    Call,
}

/// How a token sits among its neighbours.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Role {
    /// A space on each side: `a + b`, `x = 1`.
    Binary,
    /// Tight to what follows: `-x`, `!p`.
    Unary,
    /// Tight on both sides: `x^2`, `a--b`, `p.x`, `a[i:j]`.
    Tight,
    /// The operator after `operator`: `operator *(T a, T b)`.
    OperatorName,
    Other,
}

struct Layout<'a> {
    out: String,
    /// The open frames, each with the indentation level of the line it opened on.
    frames: Vec<(Frame, usize)>,
    /// The level of the line being written.
    level: usize,
    /// Nothing written on the current line yet.
    line_start: bool,
    /// The last token did not end a statement (a line break now continues it).
    mid_statement: bool,
    prev: Option<(&'a Piece<'a>, Role)>,
    /// The frame the last closing token closed.
    closed: Option<Frame>,
    /// The last two tokens, the latest first.
    tokens_back: [Option<&'a Token>; 2],
    /// The frame the closing token being placed closes.
    closing: Option<Frame>,
    file: FileId,
}

/// The formatted text of `pieces`.
pub fn layout(pieces: &[Piece<'_>], file: FileId) -> String {
    let mut l = Layout {
        out: String::new(),
        frames: Vec::new(),
        level: 0,
        line_start: true,
        mid_statement: false,
        prev: None,
        closed: None,
        closing: None,
        tokens_back: [None, None],
        file,
    };
    for p in pieces {
        l.piece(p);
    }
    trim_end_spaces(&mut l.out);
    while l.out.ends_with('\n') {
        l.out.pop();
    }
    if !l.out.is_empty() {
        l.out.push('\n');
    }
    l.out
}

fn trim_end_spaces(s: &mut String) {
    let keep = s.trim_end_matches([' ', '\t']).len();
    s.truncate(keep);
}

/// Whether a value can end with `t`, so that a `-` after it is binary and a `(` after it
/// calls. A word that is not a statement keyword counts (`x`, `true`, and words later
/// versions of the lexer may make keywords, such as `this` or `null`).
fn is_operand_end(t: &Token) -> bool {
    let word = || {
        t.to_string()
            .chars()
            .next()
            .is_some_and(|c| c.is_alphabetic() || c == '_')
            && !is_keyword(t)
    };
    matches!(
        t,
        Token::Number(_)
            | Token::Str(_)
            | Token::RParen
            | Token::RBracket
            | Token::PlusPlus
            | Token::MinusMinus
    ) || word()
}

/// `operator`, whether an identifier or (in a lexer that knows user operators) a keyword.
fn is_operator_keyword(t: &Token) -> bool {
    t.to_string() == "operator"
}

/// A keyword that is not a value: `do ++i`, `return -x` keep their space.
fn is_keyword(t: &Token) -> bool {
    matches!(
        t,
        Token::If
            | Token::Else
            | Token::While
            | Token::Do
            | Token::For
            | Token::Return
            | Token::Typedef
            | Token::Using
            | Token::Import
            | Token::Include
            | Token::New
            | Token::Var
    )
}

fn is_operator(t: &Token) -> bool {
    matches!(
        t,
        Token::Plus
            | Token::Minus
            | Token::Star
            | Token::Slash
            | Token::Hash
            | Token::Percent
            | Token::Caret
            | Token::StarStar
            | Token::Lt
            | Token::Le
            | Token::Gt
            | Token::Ge
            | Token::EqEq
            | Token::Ne
            | Token::AndAnd
            | Token::OrOr
            | Token::Bang
            | Token::Question
            | Token::Colon
            | Token::Assign
            | Token::PlusAssign
            | Token::MinusAssign
            | Token::StarAssign
            | Token::SlashAssign
            | Token::CaretAssign
            | Token::PlusPlus
            | Token::MinusMinus
            | Token::DotDot
    )
}

impl<'a> Layout<'a> {
    fn prev_token(&self) -> Option<(&'a Token, Role)> {
        match self.prev {
            Some((
                Piece {
                    kind: Kind::Token(t),
                    ..
                },
                role,
            )) => Some((t, role)),
            _ => None,
        }
    }

    fn top(&self) -> Option<Frame> {
        self.frames.last().map(|f| f.0)
    }

    fn in_block_context(&self) -> bool {
        !matches!(self.top(), Some(Frame::Group(_) | Frame::Call))
    }

    /// The role `t` takes after the previous token.
    fn role(&self, t: &Token) -> Role {
        let prev = self.prev_token();
        if prev.is_some_and(|(p, _)| is_operator_keyword(p)) && is_operator(t) {
            return Role::OperatorName;
        }
        let after_operand = prev.is_some_and(|(p, r)| {
            is_operand_end(p) || r == Role::Other && *p == Token::RBrace && !self.in_block_closed()
        });
        match t {
            Token::Plus | Token::Minus => {
                if after_operand {
                    Role::Binary
                } else {
                    Role::Unary
                }
            }
            Token::Bang => Role::Unary,
            Token::Caret | Token::StarStar | Token::DotDot | Token::PlusPlus | Token::Dot => {
                Role::Tight
            }
            Token::MinusMinus => Role::Tight,
            Token::Colon if self.top() == Some(Frame::Group(']')) => Role::Tight,
            Token::Assign if self.names_an_argument() => Role::Tight,
            t if is_operator(t) => Role::Binary,
            _ => Role::Other,
        }
    }

    /// Whether the previous token is the name of a named argument: `f(x, digits=4)`.
    fn names_an_argument(&self) -> bool {
        self.top() == Some(Frame::Call)
            && matches!(self.tokens_back[0], Some(Token::Ident(_)))
            && matches!(self.tokens_back[1], Some(Token::LParen | Token::Comma))
    }

    /// Whether the `}` just written closed an array (not a block).
    fn in_block_closed(&self) -> bool {
        matches!(self.closed, Some(Frame::Block { .. }))
    }

    /// Whether a `{` after the previous token opens an array rather than a block.
    fn opens_array(&self) -> bool {
        match self.prev_token() {
            None => false,
            Some((t, role)) => {
                matches!(
                    t,
                    Token::Comma
                        | Token::LParen
                        | Token::LBracket
                        | Token::RBracket
                        | Token::Return
                ) || (*t == Token::LBrace && self.top() == Some(Frame::Group('}')))
                    || (is_operator(t) && role != Role::OperatorName)
            }
        }
    }

    fn newline(&mut self, blank: bool) {
        trim_end_spaces(&mut self.out);
        if self.out.is_empty() {
            self.line_start = true;
            return;
        }
        if !self.out.ends_with('\n') {
            self.out.push('\n');
        }
        if blank && !self.out.ends_with("\n\n") {
            self.out.push('\n');
        }
        self.line_start = true;
    }

    /// Starts the line for `p` (indentation) or separates it from the previous piece.
    fn place(&mut self, p: &Piece<'_>, role: Role, level_if_new: usize) {
        if self.line_start {
            self.level = level_if_new;
            for _ in 0..level_if_new {
                self.out.push_str(INDENT);
            }
            self.line_start = false;
        } else if self.space_before(p, role) {
            self.out.push(' ');
            if p.kind == Kind::LineComment {
                // A trailing comment keeps its column if the code before it still fits.
                let line = self.out.rsplit('\n').next().unwrap_or("");
                let col = line.chars().count();
                for _ in col..p.column {
                    self.out.push(' ');
                }
            }
        }
    }

    fn space_before(&self, p: &Piece<'_>, role: Role) -> bool {
        let Kind::Token(next) = &p.kind else {
            // A comment after code on its line.
            return !matches!(
                self.prev_token(),
                Some((Token::LParen | Token::LBracket, _))
            );
        };
        if p.glued {
            return false;
        }
        let Some((prev_piece, prev_role)) = self.prev else {
            return false;
        };
        let Kind::Token(prev) = &prev_piece.kind else {
            // After a block comment on the same line.
            return !matches!(
                next,
                Token::Comma | Token::Semi | Token::RParen | Token::RBracket
            );
        };
        let wanted = self.wanted_space(prev, prev_role, next, role);
        // `operator ..` as a value is one token, which lexes as one only before `,` or `)`.
        let operator_value = matches!(prev, Token::Ident(n) if n.contains(' '));
        wanted || !(operator_value || self.joins_safely(prev_piece.text, p.text))
    }

    fn wanted_space(&self, prev: &Token, prev_role: Role, next: &Token, role: Role) -> bool {
        if matches!(
            next,
            Token::Comma | Token::Semi | Token::RParen | Token::RBracket
        ) {
            return false;
        }
        if matches!(prev, Token::LParen | Token::LBracket) {
            return false;
        }
        if *prev == Token::LBrace && self.top() == Some(Frame::Group('}')) {
            return false;
        }
        if *next == Token::RBrace {
            // `{1, 2}` and `{}`; a block's `}` starts its own line anyway.
            return self.closing != Some(Frame::Group('}')) && *prev != Token::LBrace;
        }
        if role == Role::Binary || prev_role == Role::Binary || role == Role::OperatorName {
            return true;
        }
        if matches!(prev, Token::Comma | Token::Semi) || is_keyword(prev) {
            return true;
        }
        if matches!(prev_role, Role::Unary | Role::Tight | Role::OperatorName)
            || role == Role::Tight
        {
            return false;
        }
        if matches!(next, Token::LParen | Token::LBracket) {
            return !is_operand_end(prev);
        }
        true
    }

    /// Whether `a` and `b` written without a space lex as the same two tokens (`- -x` must
    /// not become `--x`, nor `2 x` become `2x`).
    fn joins_safely(&self, a: &str, b: &str) -> bool {
        let joined = format!("{a}{b}");
        let (together, d1) = lexer::lex(&joined, self.file);
        let (first, d2) = lexer::lex(a, self.file);
        let (second, d3) = lexer::lex(b, self.file);
        if !(d1.is_empty() && d2.is_empty() && d3.is_empty()) {
            return false;
        }
        let kinds = |v: Vec<(Token, crate::span::Span)>| v.into_iter().map(|(t, _)| t);
        kinds(together).eq(kinds(first).chain(kinds(second)))
    }

    /// The line break (if any) between the previous piece and `p`.
    fn separate(&mut self, p: &Piece<'_>) {
        let Some((prev, _)) = self.prev else {
            return;
        };
        let blank = p.breaks >= 2;
        let next_tok = match &p.kind {
            Kind::Token(t) => Some(t),
            _ => None,
        };
        match &prev.kind {
            Kind::LineComment => return self.newline(blank),
            Kind::BlockComment => {
                if p.breaks > 0 {
                    self.newline(blank);
                }
                return;
            }
            Kind::Token(_) => {}
        }
        let Some(next) = next_tok else {
            // A comment: on its own line if it was.
            if p.breaks > 0 {
                self.newline(blank && !self.just_opened_block());
            }
            return;
        };
        let prev_tok = match &prev.kind {
            Kind::Token(t) => t,
            _ => return,
        };
        let block_brace_next = *next == Token::RBrace && self.in_block_context();
        if block_brace_next {
            if !(*prev_tok == Token::LBrace && self.just_opened_block()) {
                self.newline(false);
            }
            return;
        }
        match prev_tok {
            Token::Semi if self.in_block_context() => self.newline(blank),
            Token::LBrace if self.just_opened_block() => self.newline(false),
            Token::RBrace if self.in_block_closed() => {
                let do_body = self.closed == Some(Frame::Block { do_body: true });
                let same_line = matches!(
                    next,
                    Token::Else | Token::Semi | Token::Comma | Token::RParen | Token::LParen
                ) || (do_body && *next == Token::While);
                if !same_line {
                    self.newline(blank);
                }
            }
            _ => {
                if p.breaks > 0 {
                    self.newline(false);
                }
            }
        }
    }

    /// Whether the last token was the `{` of a block.
    fn just_opened_block(&self) -> bool {
        matches!(self.prev_token(), Some((Token::LBrace, _)))
            && matches!(self.top(), Some(Frame::Block { .. }))
    }

    /// The level a new line starting with `p` gets.
    fn level_for(&self, p: &Piece<'_>) -> usize {
        match self.frames.last() {
            Some(&(Frame::Group(_) | Frame::Call, opened)) => opened + 1,
            Some(&(Frame::Block { .. }, opened)) => opened + 1 + usize::from(self.continues(p)),
            None => usize::from(self.continues(p)),
        }
    }

    /// Whether a line starting with `p` continues a statement.
    fn continues(&self, p: &Piece<'_>) -> bool {
        let _ = p;
        self.mid_statement
    }

    fn piece(&mut self, p: &'a Piece<'a>) {
        self.separate(p);
        let Kind::Token(t) = &p.kind else {
            let level = self.level_for(p);
            self.place(p, Role::Other, level);
            self.push_comment(p);
            self.prev = Some((p, Role::Other));
            return;
        };
        let role = self.role(t);
        match t {
            Token::RParen | Token::RBracket | Token::RBrace => {
                let frame = self.frames.pop();
                let opened = frame.map_or(0, |f| f.1);
                self.closed = frame.map(|f| f.0);
                self.closing = self.closed;
                self.place(p, role, opened);
                self.closing = None;
                self.out.push_str(p.text);
                self.mid_statement = !matches!(self.closed, Some(Frame::Block { .. }));
            }
            Token::LParen | Token::LBracket | Token::LBrace => {
                let frame = match t {
                    Token::LParen if self.prev_token().is_some_and(|(t, _)| is_operand_end(t)) => {
                        Frame::Call
                    }
                    Token::LParen => Frame::Group(')'),
                    Token::LBracket => Frame::Group(']'),
                    _ if self.opens_array() => Frame::Group('}'),
                    _ => Frame::Block {
                        do_body: matches!(self.prev_token(), Some((Token::Do, _))),
                    },
                };
                let level = self.level_for(p);
                self.place(p, role, level);
                self.out.push_str(p.text);
                self.frames.push((frame, self.level));
                self.mid_statement = !matches!(frame, Frame::Block { .. });
            }
            _ => {
                let level = self.level_for(p);
                self.place(p, role, level);
                self.out.push_str(p.text);
                self.mid_statement = !(*t == Token::Semi && self.in_block_context());
            }
        }
        self.prev = Some((p, role));
        self.tokens_back = [Some(t), self.tokens_back[0]];
    }

    fn push_comment(&mut self, p: &Piece<'_>) {
        let mut lines = p.text.split('\n');
        if let Some(first) = lines.next() {
            self.out.push_str(first.trim_end());
        }
        for line in lines {
            self.out.push('\n');
            self.out.push_str(line.trim_end());
        }
    }
}
