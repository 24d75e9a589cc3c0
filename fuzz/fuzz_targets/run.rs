//! lex → parse → check → run with tight limits, output captured, diagnostics rendered, and
//! whatever the script drew rendered as PNG and as SVG.
#![no_main]

use dq::{Interpreter, Limits};
use libfuzzer_sys::fuzz_target;
use std::sync::Once;
use std::time::Duration;

// As in the `dq` command, so that the memory budget bounds totals.
#[global_allocator]
static ALLOC: dq::metered::Metered = dq::metered::Metered;

static INIT: Once = Once::new();

fuzz_target!(|data: &[u8]| {
    // Scripts may `shipout("name")`: keep whatever they write out of the source tree.
    INIT.call_once(|| {
        let dir = std::env::temp_dir().join("dq-fuzz-cwd");
        let _ = std::fs::create_dir_all(&dir);
        let _ = std::env::set_current_dir(&dir);
    });
    let Ok(source) = std::str::from_utf8(data) else {
        return;
    };
    let mut dq = Interpreter::new();
    dq.capture_output();
    dq.set_default_output(std::env::temp_dir().join("dq-fuzz-cwd").join("out.png"));
    dq.set_limits(Limits {
        max_steps: Some(20_000),
        max_call_depth: 200,
        max_array_len: 10_000,
        max_output: 1 << 16,
        timeout: Some(Duration::from_secs(2)),
        max_memory: Some(256 << 20),
        max_files: 4, // shipout renders, a few times a run
        max_source: 1 << 20,
    });
    match dq.run("fuzz.dq", source) {
        Ok(()) => {
            let _ = dq.take_output();
            // The renderer too: any picture a script can make must render or fail cleanly.
            if !dq.picture().is_empty() {
                let _ = dq.png();
                let _ = dq.picture().to_svg();
            }
        }
        Err(diags) => {
            let text = dq.render(&diags, false);
            assert!(!text.is_empty() || diags.items.is_empty());
            let _ = diags.to_string();
        }
    }
    // The expression entry point too, on the first line.
    if let Some(line) = source.lines().next() {
        if let Err(diags) = dq.eval(line) {
            let _ = dq.render(&diags, true);
        }
    }
});
