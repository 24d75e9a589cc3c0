//! What TeX's math commands and characters stand for: Greek letters, symbols with their
//! spacing class, operator names, accents, and the math alphabets (`\mathbf`, `\mathbb`, …)
//! as Unicode's Mathematical Alphanumeric Symbols, which the math font carries.

/// TeX's atom classes, which decide the spacing between neighbours.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Class {
    Ord,
    Op,
    Bin,
    Rel,
    Open,
    Close,
    Punct,
    Inner,
}

/// TeX's Greek letter commands and the letters they name (`\epsilon` is TeX's lunate ϵ,
/// `\varepsilon` the ε DQ writes for the dual unit).
pub(crate) const GREEK: [(&str, char); 55] = [
    ("alpha", 'α'),
    ("beta", 'β'),
    ("gamma", 'γ'),
    ("delta", 'δ'),
    ("epsilon", 'ϵ'),
    ("varepsilon", 'ε'),
    ("zeta", 'ζ'),
    ("eta", 'η'),
    ("theta", 'θ'),
    ("vartheta", 'ϑ'),
    ("iota", 'ι'),
    ("kappa", 'κ'),
    ("varkappa", 'ϰ'),
    ("lambda", 'λ'),
    ("mu", 'μ'),
    ("nu", 'ν'),
    ("xi", 'ξ'),
    ("omicron", 'ο'),
    ("pi", 'π'),
    ("varpi", 'ϖ'),
    ("rho", 'ρ'),
    ("varrho", 'ϱ'),
    ("sigma", 'σ'),
    ("varsigma", 'ς'),
    ("tau", 'τ'),
    ("upsilon", 'υ'),
    ("phi", 'ϕ'),
    ("varphi", 'φ'),
    ("chi", 'χ'),
    ("psi", 'ψ'),
    ("omega", 'ω'),
    ("Alpha", 'Α'),
    ("Beta", 'Β'),
    ("Gamma", 'Γ'),
    ("Delta", 'Δ'),
    ("Epsilon", 'Ε'),
    ("Zeta", 'Ζ'),
    ("Eta", 'Η'),
    ("Theta", 'Θ'),
    ("Iota", 'Ι'),
    ("Kappa", 'Κ'),
    ("Lambda", 'Λ'),
    ("Mu", 'Μ'),
    ("Nu", 'Ν'),
    ("Xi", 'Ξ'),
    ("Omicron", 'Ο'),
    ("Pi", 'Π'),
    ("Rho", 'Ρ'),
    ("Sigma", 'Σ'),
    ("Tau", 'Τ'),
    ("Upsilon", 'Υ'),
    ("Phi", 'Φ'),
    ("Chi", 'Χ'),
    ("Psi", 'Ψ'),
    ("Omega", 'Ω'),
];

/// The letter a Greek command names.
pub(crate) fn greek(name: &str) -> Option<char> {
    GREEK.iter().find(|(n, _)| *n == name).map(|&(_, c)| c)
}

/// Symbol commands: the character and its class.
pub(crate) fn symbol(name: &str) -> Option<(char, Class)> {
    use Class::*;
    Some(match name {
        "circ" => ('∘', Bin),
        "degree" => ('°', Ord),
        "times" | "cross" => ('×', Bin),
        "cdot" => ('⋅', Bin),
        "pm" => ('±', Bin),
        "mp" => ('∓', Bin),
        "ast" => ('∗', Bin),
        "star" => ('⋆', Bin),
        "bullet" => ('∙', Bin),
        "dagger" => ('†', Bin),
        "ddagger" => ('‡', Bin),
        "wedge" | "land" => ('∧', Bin),
        "vee" | "lor" => ('∨', Bin),
        "div" => ('÷', Bin),
        "oplus" => ('⊕', Bin),
        "ominus" => ('⊖', Bin),
        "otimes" => ('⊗', Bin),
        "odot" => ('⊙', Bin),
        "cup" => ('∪', Bin),
        "cap" => ('∩', Bin),
        "setminus" => ('∖', Bin),
        "infty" => ('∞', Ord),
        "partial" => ('∂', Ord),
        "nabla" => ('∇', Ord),
        "ell" => ('ℓ', Ord),
        "hbar" => ('ℏ', Ord),
        "Re" => ('ℜ', Ord),
        "Im" => ('ℑ', Ord),
        "forall" => ('∀', Ord),
        "exists" => ('∃', Ord),
        "neg" | "lnot" => ('¬', Ord),
        "emptyset" | "varnothing" => ('∅', Ord),
        "angle" => ('∠', Ord),
        "triangle" => ('△', Ord),
        "prime" => ('′', Ord),
        "cdots" => ('⋯', Inner),
        "ldots" | "dots" => ('…', Inner),
        "vdots" => ('⋮', Ord),
        "sum" => ('∑', Op),
        "prod" => ('∏', Op),
        "int" => ('∫', Op),
        "oint" => ('∮', Op),
        "to" | "rightarrow" => ('→', Rel),
        "leftarrow" | "gets" => ('←', Rel),
        "leftrightarrow" => ('↔', Rel),
        "Rightarrow" | "implies" => ('⇒', Rel),
        "Leftarrow" => ('⇐', Rel),
        "Leftrightarrow" | "iff" => ('⇔', Rel),
        "uparrow" => ('↑', Rel),
        "downarrow" => ('↓', Rel),
        "mapsto" => ('↦', Rel),
        "leq" | "le" => ('≤', Rel),
        "geq" | "ge" => ('≥', Rel),
        "ll" => ('≪', Rel),
        "gg" => ('≫', Rel),
        "neq" | "ne" => ('≠', Rel),
        "approx" => ('≈', Rel),
        "equiv" => ('≡', Rel),
        "sim" => ('∼', Rel),
        "simeq" => ('≃', Rel),
        "cong" => ('≅', Rel),
        "propto" => ('∝', Rel),
        "perp" => ('⊥', Rel),
        "parallel" => ('∥', Rel),
        "mid" => ('∣', Rel),
        "in" => ('∈', Rel),
        "notin" => ('∉', Rel),
        "ni" => ('∋', Rel),
        "subset" => ('⊂', Rel),
        "supset" => ('⊃', Rel),
        "subseteq" => ('⊆', Rel),
        "supseteq" => ('⊇', Rel),
        "langle" => ('⟨', Open),
        "rangle" => ('⟩', Close),
        "lbrack" => ('[', Open),
        "rbrack" => (']', Close),
        "{" | "lbrace" => ('{', Open),
        "}" | "rbrace" => ('}', Close),
        "lvert" => ('|', Open),
        "rvert" => ('|', Close),
        "lVert" => ('‖', Open),
        "rVert" => ('‖', Close),
        "vert" => ('|', Ord),
        "|" | "Vert" => ('‖', Ord),
        "lfloor" => ('⌊', Open),
        "rfloor" => ('⌋', Close),
        "lceil" => ('⌈', Open),
        "rceil" => ('⌉', Close),
        "$" => ('$', Ord),
        "%" => ('%', Ord),
        "&" => ('&', Ord),
        "#" => ('#', Ord),
        "_" => ('_', Ord),
        "backslash" => ('\\', Ord),
        _ => return None,
    })
}

/// The class of a character typed as itself in math.
pub(crate) fn char_class(c: char) -> Class {
    match c {
        '+' | '−' | '∗' => Class::Bin,
        '=' | '<' | '>' | ':' => Class::Rel,
        ',' | ';' => Class::Punct,
        '(' | '[' => Class::Open,
        ')' | ']' | '!' | '?' => Class::Close,
        _ => Class::Ord,
    }
}

/// Operators set upright, as TeX's `\sin`.
pub(crate) const OPERATOR_NAMES: &[&str] = &[
    "sin", "cos", "tan", "cot", "sec", "csc", "arcsin", "arccos", "arctan", "sinh", "cosh", "tanh",
    "coth", "exp", "log", "ln", "lg", "det", "dim", "ker", "deg", "arg", "max", "min", "sup",
    "inf", "lim", "gcd", "tr", "Tr", "sgn", "Pr", "hom",
];

/// Accent commands: the combining character set above the base, and whether it grows with
/// the base (`\widehat`).
pub(crate) fn accent(name: &str) -> Option<(char, bool)> {
    Some(match name {
        "hat" => ('\u{302}', false),
        "widehat" => ('\u{302}', true),
        "tilde" => ('\u{303}', false),
        "widetilde" => ('\u{303}', true),
        "bar" => ('\u{304}', false),
        "vec" => ('\u{20D7}', false),
        "dot" => ('\u{307}', false),
        "ddot" => ('\u{308}', false),
        "acute" => ('\u{301}', false),
        "grave" => ('\u{300}', false),
        "check" => ('\u{30C}', false),
        "breve" => ('\u{306}', false),
        "mathring" => ('\u{30A}', false),
        _ => return None,
    })
}

/// A math alphabet: how letters (and digits) in its scope are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Alphabet {
    /// Math's default: Latin and lower-case Greek italic, digits and capital Greek upright.
    Math,
    Roman,
    Italic,
    Bold,
    BoldItalic,
    /// `\boldsymbol`: the default's shapes, bold.
    BoldMath,
    /// The physics package's `\vb`: Latin bold upright, Greek as `\boldsymbol`.
    BoldVector,
    DoubleStruck,
    Script,
    Fraktur,
    Sans,
    Mono,
}

fn shift(c: char, base: u32) -> char {
    char::from_u32(base).unwrap_or(c)
}

/// `c` in alphabet `a`, as the character the math font has for it.
pub(crate) fn styled(c: char, a: Alphabet) -> char {
    use Alphabet::*;
    let upper_greek = ('\u{391}'..='\u{3A9}').contains(&c) && c != '\u{3A2}';
    let lower_greek = ('\u{3B1}'..='\u{3C9}').contains(&c) || "ϵϑϰϕϱϖ∂".contains(c);
    let a = match a {
        Math if c.is_ascii_alphabetic() || lower_greek => Italic,
        Math => Roman,
        BoldMath if c.is_ascii_alphabetic() || lower_greek => BoldItalic,
        BoldMath => Bold,
        BoldVector if c.is_ascii_alphabetic() || c.is_ascii_digit() => Bold,
        BoldVector => return styled(c, BoldMath),
        other => other,
    };
    if a == Roman {
        return c;
    }
    if c.is_ascii_alphabetic() {
        let (upper, offset) = if c.is_ascii_uppercase() {
            (true, c as u32 - 'A' as u32)
        } else {
            (false, c as u32 - 'a' as u32)
        };
        // The letters Unicode had before the math alphabets stay where they were.
        let old = match (a, c) {
            (Italic, 'h') => Some('ℎ'),
            (Script, 'B') => Some('ℬ'),
            (Script, 'E') => Some('ℰ'),
            (Script, 'F') => Some('ℱ'),
            (Script, 'H') => Some('ℋ'),
            (Script, 'I') => Some('ℐ'),
            (Script, 'L') => Some('ℒ'),
            (Script, 'M') => Some('ℳ'),
            (Script, 'R') => Some('ℛ'),
            (Script, 'e') => Some('ℯ'),
            (Script, 'g') => Some('ℊ'),
            (Script, 'o') => Some('ℴ'),
            (Fraktur, 'C') => Some('ℭ'),
            (Fraktur, 'H') => Some('ℌ'),
            (Fraktur, 'I') => Some('ℑ'),
            (Fraktur, 'R') => Some('ℜ'),
            (Fraktur, 'Z') => Some('ℨ'),
            (DoubleStruck, 'C') => Some('ℂ'),
            (DoubleStruck, 'H') => Some('ℍ'),
            (DoubleStruck, 'N') => Some('ℕ'),
            (DoubleStruck, 'P') => Some('ℙ'),
            (DoubleStruck, 'Q') => Some('ℚ'),
            (DoubleStruck, 'R') => Some('ℝ'),
            (DoubleStruck, 'Z') => Some('ℤ'),
            _ => None,
        };
        if let Some(o) = old {
            return o;
        }
        let start = match a {
            Bold => 0x1D400,
            Italic => 0x1D434,
            BoldItalic => 0x1D468,
            Script => 0x1D49C,
            Fraktur => 0x1D504,
            DoubleStruck => 0x1D538,
            Sans => 0x1D5A0,
            Mono => 0x1D670,
            _ => return c,
        };
        return shift(c, start + if upper { 0 } else { 26 } + offset);
    }
    if c.is_ascii_digit() {
        let start = match a {
            Bold => 0x1D7CE,
            DoubleStruck => 0x1D7D8,
            Sans => 0x1D7E2,
            Mono => 0x1D7F6,
            _ => return c,
        };
        return shift(c, start + (c as u32 - '0' as u32));
    }
    if upper_greek || lower_greek {
        let (capitals, small) = match a {
            Bold => (0x1D6A8, 0x1D6C2),
            Italic => (0x1D6E2, 0x1D6FC),
            BoldItalic => (0x1D71C, 0x1D736),
            _ => return c,
        };
        if upper_greek {
            return shift(c, capitals + (c as u32 - 0x391));
        }
        let offset = match c {
            '∂' => 25,
            'ϵ' => 26,
            'ϑ' => 27,
            'ϰ' => 28,
            'ϕ' => 29,
            'ϱ' => 30,
            'ϖ' => 31,
            _ => c as u32 - 0x3B1,
        };
        return shift(c, small + offset);
    }
    c
}
