//! Docs that cannot drift: every DQ snippet of README.md and docs/*.md is a complete script
//! that `dq` checks, and one followed by the output it prints (a `text` block right after it)
//! is run and its output compared. A snippet meant as a fragment, which does not stand alone,
//! says so in its fence: ```` ```asy fragment ````. A snippet whose output is an error shows
//! the diagnostics `dq` prints; their file name is not compared (`╭─[ NAME:line:col ]`).

use std::path::{Path, PathBuf};
use std::process::Command;

/// A DQ snippet and what follows it.
struct Snippet {
    file: String,
    /// The line of the snippet's opening fence (1-based).
    line: usize,
    code: String,
    fragment: bool,
    expected: Option<String>,
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn doc_files() -> Vec<PathBuf> {
    let mut files = vec![root().join("README.md")];
    let mut docs: Vec<PathBuf> = std::fs::read_dir(root().join("docs"))
        .expect("docs/ is readable")
        .filter_map(|e| e.ok().map(|e| e.path()))
        // library.md is generated from the built-in table, which has tests of its own.
        .filter(|p| p.extension().is_some_and(|x| x == "md") && !p.ends_with("library.md"))
        .collect();
    docs.sort();
    files.extend(docs);
    files
}

/// The fenced blocks of a Markdown text: (line of the fence, info string, body).
fn fences(text: &str) -> Vec<(usize, String, String)> {
    let mut out = Vec::new();
    let mut lines = text.lines().enumerate();
    while let Some((n, line)) = lines.next() {
        let trimmed = line.trim_start();
        let Some(info) = trimmed.strip_prefix("```") else {
            continue;
        };
        let indent = line.len() - trimmed.len();
        let mut body = String::new();
        for (_, l) in lines.by_ref() {
            if l.trim_start().starts_with("```") {
                break;
            }
            body.push_str(l.get(indent..).unwrap_or(l.trim_start()));
            body.push('\n');
        }
        out.push((n + 1, info.trim().to_string(), body));
    }
    out
}

/// Whether only blank lines lie between the end of one fence and the start of the next.
fn adjacent(text: &str, closing_after: usize, next_open: usize) -> bool {
    text.lines()
        .skip(closing_after)
        .take(next_open.saturating_sub(closing_after + 1))
        .all(|l| l.trim().is_empty())
}

fn snippets() -> Vec<Snippet> {
    let mut out = Vec::new();
    for path in doc_files() {
        let text = std::fs::read_to_string(&path).expect("a doc is readable");
        let file = path
            .strip_prefix(root())
            .unwrap_or(&path)
            .display()
            .to_string();
        let blocks = fences(&text);
        for (i, (line, info, body)) in blocks.iter().enumerate() {
            let mut words = info.split_whitespace();
            if words.next() != Some("asy") {
                continue;
            }
            let fragment = words.any(|w| w == "fragment");
            // The closing fence of this block is `line + body lines + 1`.
            let closing = line + body.lines().count() + 1;
            let expected = blocks.get(i + 1).and_then(|(next, info, body)| {
                (info == "text" && adjacent(&text, closing, *next)).then(|| body.clone())
            });
            out.push(Snippet {
                file: file.clone(),
                line: *line,
                code: body.clone(),
                fragment,
                expected,
            });
        }
    }
    out
}

/// Diagnostics name the script; the docs show it as any name.
fn without_file_names(text: &str) -> String {
    text.lines()
        .map(|l| match (l.find("╭─[ "), l.rfind(']')) {
            (Some(a), Some(b)) if b > a => {
                let inside = &l[a + "╭─[ ".len()..b];
                let place = inside
                    .trim_end()
                    .rsplitn(3, ':')
                    .take(2)
                    .collect::<Vec<_>>();
                format!("{}╭─[ …:{}:{} ]", &l[..a], place[1], place[0])
            }
            _ => l.trim_end().to_string(),
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn run(dir: &Path, code: &str, check_only: bool) -> (bool, String, String) {
    let script = dir.join("t.dq");
    std::fs::write(&script, code).expect("the scratch directory is writable");
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_dq"));
    if check_only {
        cmd.arg("check");
    }
    let o = cmd
        .arg(&script)
        .current_dir(dir)
        .env("NO_COLOR", "1")
        .output()
        .expect("dq runs");
    (
        o.status.success(),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

#[test]
fn every_snippet_in_the_docs_checks_and_prints_what_the_docs_show() {
    let dir = std::env::temp_dir().join(format!("dq-docs-snippets-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a scratch directory");
    let all = snippets();
    assert!(all.len() > 40, "only {} snippets found", all.len());
    let mut failures = Vec::new();
    let mut compared = 0;
    for s in all.iter().filter(|s| !s.fragment) {
        let (ok, stdout, stderr) = run(&dir, &s.code, s.expected.is_none());
        let place = format!("{}:{}", s.file, s.line);
        match &s.expected {
            None if !ok => failures.push(format!("{place}: does not check:\n{stderr}")),
            None => {}
            Some(want) => {
                compared += 1;
                let got = if ok { stdout } else { stdout + &stderr };
                let (got, want) = (without_file_names(&got), without_file_names(want));
                if got.trim_end() != want.trim_end() {
                    failures.push(format!(
                        "{place}: the docs show\n{want}\n--- but dq prints\n{got}"
                    ));
                }
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    assert!(compared > 20, "only {compared} snippets with output");
    assert!(
        failures.is_empty(),
        "{} of {} snippets disagree with the docs:\n\n{}",
        failures.len(),
        all.len(),
        failures.join("\n\n")
    );
}

#[test]
fn the_snippet_reader_pairs_a_snippet_with_the_output_right_after_it() {
    let text = "a\n```asy\nwrite(1);\n```\n\n```text\n1\n```\n```asy fragment\nx;\n```\nprose\n```text\nno\n```\n";
    let blocks = fences(text);
    assert_eq!(blocks.len(), 4);
    assert_eq!(blocks[0], (2, "asy".to_string(), "write(1);\n".to_string()));
    assert!(adjacent(text, 4, 6));
    assert!(!adjacent(text, 11, 13));
    assert_eq!(
        without_file_names("   ╭─[ /tmp/x.dq:1:8 ]"),
        "   ╭─[ …:1:8 ]"
    );
}
