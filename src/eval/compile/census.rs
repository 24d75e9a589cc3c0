//! Which closure kinds the compiler makes, for tests that ask whether a corpus of programs
//! (the generated programs) reaches every kind. Off unless a test turns it on; then each
//! compiled node notes its kind, by the name in its `made!` (compile time only: running the
//! closures costs nothing more).

use std::cell::RefCell;
use std::collections::BTreeSet;

thread_local! {
    static MADE: RefCell<Option<BTreeSet<&'static str>>> = const { RefCell::new(None) };
}

/// Starts noting the kinds made on this thread (forgetting any noted before).
pub fn start() {
    MADE.with(|m| *m.borrow_mut() = Some(BTreeSet::new()));
}

/// The kinds made on this thread since [`start`], and stops noting.
pub fn take() -> BTreeSet<&'static str> {
    MADE.with(|m| m.borrow_mut().take()).unwrap_or_default()
}

pub(super) fn note(kind: &'static str) {
    MADE.with(|m| {
        if let Some(made) = m.borrow_mut().as_mut() {
            made.insert(kind);
        }
    });
}

/// Notes that the node being compiled is of this kind (see the module's comment).
macro_rules! made {
    ($kind:expr) => {
        $crate::eval::compile::census::note($kind)
    };
}
pub(super) use made;
