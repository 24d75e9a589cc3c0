//! Byte offsets (DQ's spans) to the protocol's positions and back. The protocol counts a
//! line's characters in UTF-16 code units by default, so `Θ` is one unit and `𝔸` two.

use lsp_types::{Position, Range};

/// Where each line of a text starts.
pub struct LineIndex<'a> {
    text: &'a str,
    starts: Vec<usize>,
}

impl<'a> LineIndex<'a> {
    pub fn new(text: &'a str) -> Self {
        let starts = std::iter::once(0)
            .chain(text.match_indices('\n').map(|(i, _)| i + 1))
            .collect();
        LineIndex { text, starts }
    }

    /// The position of byte offset `offset` (clamped to the text, and back to a character
    /// boundary).
    pub fn position(&self, offset: usize) -> Position {
        let mut offset = offset.min(self.text.len());
        while !self.text.is_char_boundary(offset) {
            offset -= 1;
        }
        let line = self.starts.partition_point(|&s| s <= offset) - 1;
        let start = self.starts[line];
        let character = self.text[start..offset].encode_utf16().count();
        Position::new(line as u32, character as u32)
    }

    pub fn range(&self, start: usize, end: usize) -> Range {
        Range::new(self.position(start), self.position(end))
    }

    /// The byte offset of a position (the line's end for a character past it, the text's end
    /// for a line past it).
    pub fn offset(&self, p: Position) -> usize {
        let Some(&start) = self.starts.get(p.line as usize) else {
            return self.text.len();
        };
        let end = self
            .starts
            .get(p.line as usize + 1)
            .map_or(self.text.len(), |&e| e);
        let mut units = 0;
        for (i, c) in self.text[start..end].char_indices() {
            if units >= p.character as usize || c == '\n' {
                return start + i;
            }
            units += c.len_utf16();
        }
        end
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn offsets_and_positions_agree_over_utf16() {
        let text = "real x;\ndual Θ = 𝔸 + ε;\n";
        let ix = LineIndex::new(text);
        let theta = text.find('Θ').unwrap();
        assert_eq!(ix.position(theta), Position::new(1, 5));
        let eps = text.find('ε').unwrap();
        // 𝔸 is two UTF-16 units.
        assert_eq!(ix.position(eps), Position::new(1, 14));
        for (i, _) in text.char_indices() {
            assert_eq!(ix.offset(ix.position(i)), i, "{i}");
        }
        assert_eq!(ix.offset(Position::new(0, 99)), 7);
        assert_eq!(ix.offset(Position::new(9, 0)), text.len());
        assert_eq!(ix.position(text.len() + 5), Position::new(2, 0));
    }
}
