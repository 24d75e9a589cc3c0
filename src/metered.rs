//! A global allocator that counts the bytes each thread holds, so that a run's memory can be
//! bounded as a whole (every string, array, closure, picture primitive and output buffer a
//! script causes) rather than value by value.
//!
//! The `dq` command installs it; a host that wants [`Limits::max_memory`](crate::Limits) to
//! bound totals installs it too:
//!
//! ```ignore
//! #[global_allocator]
//! static ALLOC: dq::metered::Metered = dq::metered::Metered;
//! ```
//!
//! Without it, DQ still refuses any single allocation larger than the limit (a string or an
//! array of that size), but cannot see the sum of many small ones.
//!
//! The count is per thread, because the interpreter runs on one thread and a host may run
//! several interpreters on several threads. Memory freed on another thread than the one that
//! allocated it moves the two counts in opposite directions; the interpreter's values never
//! leave its thread.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// The system allocator, counting each thread's net allocated bytes.
pub struct Metered;

thread_local! {
    // `const` and without a destructor: reading it never allocates nor registers anything,
    // which an allocator requires, and it works while the thread is being torn down.
    static HELD: Cell<isize> = const { Cell::new(0) };
    static PEAK: Cell<isize> = const { Cell::new(0) };
    static INSTALLED: Cell<bool> = const { Cell::new(false) };
}

#[inline]
fn add(n: isize) {
    let _ = HELD.try_with(|h| {
        let now = h.get().wrapping_add(n);
        h.set(now);
        if n > 0 {
            let _ = PEAK.try_with(|p| p.set(p.get().max(now)));
        }
    });
}

// SAFETY: every method forwards to `System` with the caller's arguments unchanged, so the
// contract of `GlobalAlloc` holds as it does for `System`; the bookkeeping touches only a
// thread-local `Cell` and never allocates.
unsafe impl GlobalAlloc for Metered {
    #[inline]
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = System.alloc(layout);
        if !p.is_null() {
            add(layout.size() as isize);
        }
        p
    }

    #[inline]
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        let p = System.alloc_zeroed(layout);
        if !p.is_null() {
            add(layout.size() as isize);
        }
        p
    }

    #[inline]
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout);
        add(-(layout.size() as isize));
    }

    #[inline]
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let p = System.realloc(ptr, layout, new_size);
        if !p.is_null() {
            add(new_size as isize - layout.size() as isize);
        }
        p
    }
}

/// The bytes this thread holds now, if [`Metered`] is the global allocator; `None` if it is
/// not (then totals cannot be measured).
pub fn held() -> Option<isize> {
    // Whether allocations go through `Metered`: an allocation moves the count only then.
    // Asked once per thread (the answer is kept), not on every allocation.
    if !INSTALLED.try_with(Cell::get).unwrap_or(false) {
        let before = HELD.try_with(Cell::get).unwrap_or(0);
        let probe = std::hint::black_box(Box::new(0u64));
        let during = HELD.try_with(Cell::get).unwrap_or(0);
        drop(probe);
        let _ = INSTALLED.try_with(|i| i.set(during != before));
    }
    if INSTALLED.try_with(Cell::get).unwrap_or(false) {
        HELD.try_with(Cell::get).ok()
    } else {
        None
    }
}

/// The most bytes this thread has held since the last [`reset_peak`] (or since it started),
/// if [`Metered`] is the global allocator: what a test of the memory budget measures.
pub fn peak() -> Option<isize> {
    held()?;
    PEAK.try_with(Cell::get).ok()
}

/// Starts measuring [`peak`] afresh from what the thread holds now.
pub fn reset_peak() {
    if let Some(now) = held() {
        let _ = PEAK.try_with(|p| p.set(now));
    }
}
