//! What rendering and writing a picture can fail with: the message, and whether the picture
//! itself was at fault or the output.

use crate::guard::Stop;
use std::fmt;

/// A rendering or output failure.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RenderError {
    pub message: String,
    pub failure: Failure,
}

/// Which side failed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Failure {
    /// The picture: nothing of it can be seen, it cannot fit, it is too large, or the run's
    /// limits stopped it (a fault of the script).
    Picture,
    /// Writing it out: the file name or the file system.
    Output,
}

impl RenderError {
    /// A failure to write the picture out.
    pub fn new(message: impl Into<String>) -> Self {
        RenderError {
            message: message.into(),
            failure: Failure::Output,
        }
    }
    /// A fault of the picture itself.
    pub fn picture(message: impl Into<String>) -> Self {
        RenderError {
            message: message.into(),
            failure: Failure::Picture,
        }
    }
}

impl fmt::Display for RenderError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for RenderError {}

/// Rendering stopped by the run's guard says why in the guard's words.
impl From<Stop> for RenderError {
    fn from(stop: Stop) -> Self {
        RenderError::picture(stop.to_string())
    }
}
