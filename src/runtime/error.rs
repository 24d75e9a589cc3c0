//! Runtime errors: a message, where it happened, and the calls that led there.

use crate::span::Span;

/// A runtime error: where it happened and the call sites that led there.
///
/// Boxed, so that the evaluator's `Result<i64, RtError>` and `Result<f64, RtError>` fit in
/// two registers: errors are rare, results are not.
#[derive(Clone, Debug, PartialEq)]
pub struct RtError(Box<RtErrorData>);

/// The contents of an [`RtError`], reached through `Deref`.
#[derive(Clone, Debug, PartialEq)]
pub struct RtErrorData {
    pub message: String,
    pub span: Option<Span>,
    /// Call sites, innermost first.
    pub trace: Vec<Span>,
}

impl std::ops::Deref for RtError {
    type Target = RtErrorData;
    fn deref(&self) -> &RtErrorData {
        &self.0
    }
}

impl std::ops::DerefMut for RtError {
    fn deref_mut(&mut self) -> &mut RtErrorData {
        &mut self.0
    }
}

impl RtError {
    #[cold]
    pub fn new(message: impl Into<String>) -> Self {
        RtError(Box::new(RtErrorData {
            message: message.into(),
            span: None,
            trace: Vec::new(),
        }))
    }
    pub fn into_data(self) -> RtErrorData {
        *self.0
    }
    pub fn at(mut self, span: Span) -> Self {
        if self.0.span.is_none() {
            self.0.span = Some(span);
        }
        self
    }
}

impl From<crate::algebra::AlgebraError> for RtError {
    fn from(e: crate::algebra::AlgebraError) -> Self {
        RtError::new(e.to_string())
    }
}

impl From<String> for RtError {
    fn from(message: String) -> Self {
        RtError::new(message)
    }
}
