//! The source as the formatter sees it: the lexer's tokens with the comments between them
//! (the lexer drops comments, so the gaps between tokens are scanned again), each piece with
//! how many line breaks came before it.

use crate::syntax::ast::FileId;
use crate::syntax::lexer::{self, Token};

#[derive(Clone, Debug, PartialEq)]
pub enum Kind {
    Token(Token),
    /// `// …` (without the line break that ends it).
    LineComment,
    /// `/* … */`.
    BlockComment,
}

#[derive(Clone, Debug)]
pub struct Piece<'a> {
    pub kind: Kind,
    /// The text as written.
    pub text: &'a str,
    /// Line breaks in the white space just before this piece.
    pub breaks: usize,
    /// A token written directly after a number, making implicit scaling (`2x`, `3(a+b)`):
    /// it must stay glued to it.
    pub glued: bool,
    /// The column (in characters) where a comment started, so that trailing comments
    /// aligned in a column stay so.
    pub column: usize,
}

/// Splits `src` into pieces; `Err` with a byte offset when a gap holds something that is
/// neither white space nor a comment (the caller has already refused sources with lexical
/// errors, so this does not happen for them).
pub fn pieces(src: &str, file: FileId) -> Result<Vec<Piece<'_>>, usize> {
    let (tokens, _) = lexer::lex(src, file);
    let mut out = Vec::with_capacity(tokens.len());
    let mut at = 0usize;
    let mut glue_next = false;
    for (tok, span) in tokens {
        if tok == Token::Juxt {
            glue_next = true;
            continue;
        }
        let (start, end) = (span.start as usize, span.end as usize);
        let breaks = gap(src, at, start, &mut out)?;
        let text = src.get(start..end).ok_or(start)?;
        out.push(Piece {
            kind: Kind::Token(tok),
            text,
            breaks,
            glued: std::mem::take(&mut glue_next),
            column: 0,
        });
        at = end;
    }
    let trailing = gap(src, at, src.len(), &mut out)?;
    // The line breaks after the last piece are not kept; the formatter ends with one.
    let _ = trailing;
    Ok(out)
}

/// Pushes the comments of `src[from..to]` and gives the line breaks after the last of them.
fn gap<'a>(src: &'a str, from: usize, to: usize, out: &mut Vec<Piece<'a>>) -> Result<usize, usize> {
    let text = src.get(from..to).ok_or(from)?;
    let mut breaks = 0;
    let mut i = 0;
    while i < text.len() {
        let rest = &text[i..];
        if rest.starts_with("//") {
            let len = rest.find('\n').unwrap_or(rest.len());
            out.push(comment(
                Kind::LineComment,
                &rest[..len],
                breaks,
                column(src, from + i),
            ));
            breaks = 0;
            i += len;
        } else if rest.starts_with("/*") {
            let len = rest.find("*/").map(|n| n + 2).ok_or(from + i)?;
            out.push(comment(
                Kind::BlockComment,
                &rest[..len],
                breaks,
                column(src, from + i),
            ));
            breaks = 0;
            i += len;
        } else {
            let c = rest.chars().next().ok_or(from + i)?;
            if !c.is_whitespace() && c != '\u{feff}' {
                return Err(from + i);
            }
            if c == '\n' {
                breaks += 1;
            }
            i += c.len_utf8();
        }
    }
    Ok(breaks)
}

fn comment(kind: Kind, text: &str, breaks: usize, column: usize) -> Piece<'_> {
    Piece {
        kind,
        text,
        breaks,
        glued: false,
        column,
    }
}

/// The column of byte `at` of `src`, in characters.
fn column(src: &str, at: usize) -> usize {
    let line = src.get(..at).unwrap_or("");
    let start = line.rfind('\n').map_or(0, |n| n + 1);
    line[start..].chars().count()
}
