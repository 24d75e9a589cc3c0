//! `dq lsp` as an editor drives it: the real binary, JSON-RPC messages over its standard input
//! and output.

use serde_json::{json, Value};
use std::io::{BufRead, BufReader, Read, Write};
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};

struct Client {
    child: Child,
    input: ChildStdin,
    output: BufReader<ChildStdout>,
    next_id: i64,
}

impl Client {
    fn start() -> Client {
        let mut child = Command::new(env!("CARGO_BIN_EXE_dq"))
            .arg("lsp")
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .spawn()
            .expect("dq lsp starts");
        let input = child.stdin.take().expect("stdin");
        let output = BufReader::new(child.stdout.take().expect("stdout"));
        let mut c = Client {
            child,
            input,
            output,
            next_id: 1,
        };
        let init = c.request("initialize", json!({"capabilities": {}}));
        assert!(
            init["capabilities"]["hoverProvider"] == json!(true),
            "{init}"
        );
        c.notify("initialized", json!({}));
        c
    }

    fn send(&mut self, msg: Value) {
        let body = msg.to_string();
        write!(self.input, "Content-Length: {}\r\n\r\n{body}", body.len()).expect("write");
        self.input.flush().expect("flush");
    }

    fn receive(&mut self) -> Value {
        let mut len = 0;
        loop {
            let mut line = String::new();
            self.output.read_line(&mut line).expect("a header line");
            let line = line.trim_end();
            if line.is_empty() {
                break;
            }
            if let Some(n) = line.strip_prefix("Content-Length: ") {
                len = n.parse().expect("a length");
            }
        }
        let mut body = vec![0; len];
        self.output.read_exact(&mut body).expect("the body");
        serde_json::from_slice(&body).expect("JSON")
    }

    fn notify(&mut self, method: &str, params: Value) {
        self.send(json!({"jsonrpc": "2.0", "method": method, "params": params}));
    }

    /// Sends a request and returns its result, skipping notifications on the way.
    fn request(&mut self, method: &str, params: Value) -> Value {
        let id = self.next_id;
        self.next_id += 1;
        self.send(json!({"jsonrpc": "2.0", "id": id, "method": method, "params": params}));
        loop {
            let msg = self.receive();
            if msg["id"] == json!(id) {
                assert!(msg.get("error").is_none(), "{msg}");
                return msg["result"].clone();
            }
        }
    }

    /// The next diagnostics published.
    fn diagnostics(&mut self) -> Value {
        loop {
            let msg = self.receive();
            if msg["method"] == "textDocument/publishDiagnostics" {
                return msg["params"].clone();
            }
        }
    }

    fn open(&mut self, uri: &str, text: &str) -> Value {
        self.notify(
            "textDocument/didOpen",
            json!({"textDocument": {"uri": uri, "languageId": "dq", "version": 1, "text": text}}),
        );
        self.diagnostics()
    }

    fn at(&mut self, method: &str, uri: &str, line: u32, character: u32) -> Value {
        self.request(
            method,
            json!({"textDocument": {"uri": uri}, "position": {"line": line, "character": character}}),
        )
    }

    fn stop(mut self) {
        self.request("shutdown", Value::Null);
        self.notify("exit", Value::Null);
        let status = self.child.wait().expect("dq lsp ends");
        assert!(status.success(), "{status:?}");
    }
}

/// The labels of a completion answer.
fn labels_of(items: &Value) -> Vec<&str> {
    items
        .as_array()
        .expect("a list of completions")
        .iter()
        .map(|i| i["label"].as_str().expect("a label"))
        .collect()
}

fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("dq-lsp-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a scratch directory");
    dir
}

#[test]
fn diagnostics_come_with_the_checker_s_message_at_the_error() {
    let mut c = Client::start();
    let uri = "file:///tmp/dq-lsp-errors.dq";
    let d = c.open(uri, "real x = 1;\ndual Θ = sni(x);\n");
    let items = d["diagnostics"].as_array().expect("a list");
    assert_eq!(items.len(), 1, "{d}");
    assert_eq!(d["uri"], uri);
    let item = &items[0];
    assert_eq!(
        item["range"]["start"],
        json!({"line": 1, "character": 9}),
        "{item}"
    );
    assert_eq!(
        item["range"]["end"],
        json!({"line": 1, "character": 12}),
        "{item}"
    );
    let message = item["message"].as_str().unwrap();
    assert!(message.contains("unknown name `sni`"), "{message}");
    assert!(message.contains("did you mean `sin`?"), "{message}");
    // Fixed: the diagnostics are cleared.
    c.notify(
        "textDocument/didChange",
        json!({"textDocument": {"uri": uri, "version": 2},
               "contentChanges": [{"text": "real x = 1;\ndual Θ = sin(x);\n"}]}),
    );
    assert_eq!(c.diagnostics()["diagnostics"], json!([]));
    c.stop();
}

#[test]
fn hover_completion_and_signature_help_come_from_the_built_in_table_and_the_script() {
    let mut c = Client::start();
    let uri = "file:///tmp/dq-lsp-hover.dq";
    let text = "real twice(real x, real y = 1) { return 2x + y; }\ndualquat M = motor(dual(1, 2), line(O, Z));\nwrite(twice(3, M.q.w), M.);\n";
    c.open(uri, text);
    // Hover on `motor`: its signature and doc from the table.
    let h = c.at("textDocument/hover", uri, 1, 14);
    let value = h["contents"]["value"].as_str().unwrap();
    assert!(
        value.contains("dualquat motor(dual Theta, dualquat A)"),
        "{value}"
    );
    assert!(value.contains("turn"), "{value}");
    // Hover on the script's own function: its declaration as written.
    let h = c.at("textDocument/hover", uri, 2, 7);
    let value = h["contents"]["value"].as_str().unwrap();
    assert!(value.contains("real twice(real x, real y = 1)"), "{value}");
    // Completion of a prefix: built-ins and the script's names.
    let items = c.at("textDocument/completion", uri, 1, 15);
    let labels = labels_of(&items);
    assert!(labels.contains(&"motor"), "{labels:?}");
    assert!(!labels.contains(&"dual"), "{labels:?}");
    // After `M.`: the fields of a dualquat.
    let line = text.lines().nth(2).unwrap();
    let dot = line.rfind("M.").unwrap() as u32 + 2;
    let items = c.at("textDocument/completion", uri, 2, dot);
    let labels = labels_of(&items);
    for f in ["q", "qo", "Q0", "Q3"] {
        assert!(labels.contains(&f), "{f} in {labels:?}");
    }
    assert!(!labels.contains(&"w"), "{labels:?}");
    // Signature help inside twice(3, …): the second parameter.
    let s = c.at("textDocument/signatureHelp", uri, 2, 15);
    assert_eq!(
        s["signatures"][0]["label"], "real twice(real x, real y = 1)",
        "{s}"
    );
    assert_eq!(s["activeParameter"], 1, "{s}");
    // Inside motor(: the table's signature, and parameter names complete.
    let s = c.at("textDocument/signatureHelp", uri, 1, 19);
    assert_eq!(
        s["signatures"][0]["label"], "dualquat motor(dual Theta, dualquat A)",
        "{s}"
    );
    let items = c.at("textDocument/completion", uri, 1, 19);
    assert!(
        items
            .as_array()
            .unwrap()
            .iter()
            .any(|i| i["label"] == "Theta="),
        "{items}"
    );
    c.stop();
}

#[test]
fn definitions_are_found_in_the_script_and_across_imports() {
    let dir = scratch("definition");
    let lib = dir.join("lib.dq");
    std::fs::write(&lib, "// a library\nreal half(real x) { return x / 2; }\n").unwrap();
    let main = dir.join("main.dq");
    let text = "import \"lib.dq\";\nreal h = half(3);\nwrite(h);\n";
    std::fs::write(&main, text).unwrap();
    let uri = format!("file://{}", main.display());
    let mut c = Client::start();
    let d = c.open(&uri, text);
    assert_eq!(d["diagnostics"], json!([]), "{d}");
    // `h` in write(h) goes to its declaration.
    let loc = c.at("textDocument/definition", &uri, 2, 6);
    assert_eq!(loc["uri"], uri.as_str());
    assert_eq!(loc["range"]["start"], json!({"line": 1, "character": 5}));
    // `half` is in the imported file.
    let loc = c.at("textDocument/definition", &uri, 1, 10);
    assert_eq!(loc["uri"], format!("file://{}", lib.display()), "{loc}");
    assert_eq!(loc["range"]["start"], json!({"line": 1, "character": 5}));
    // Document symbols: the script's top-level names.
    let syms = c.request(
        "textDocument/documentSymbol",
        json!({"textDocument": {"uri": uri}}),
    );
    let names: Vec<&str> = syms
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, vec!["h"]);
    c.stop();
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_struct_variable_completes_to_its_fields_and_methods() {
    let mut c = Client::start();
    let uri = "file:///tmp/dq-lsp-struct.dq";
    let text = "struct Link {\n  real length = 1;\n  dualquat motion() { return translator(length, X); }\n}\nLink l;\nwrite(l.);\n";
    let d = c.open(uri, text);
    // `l.` alone does not parse: the diagnostic is there, and completion still works.
    assert!(!d["diagnostics"].as_array().unwrap().is_empty(), "{d}");
    let items = c.at("textDocument/completion", uri, 5, 8);
    let labels = labels_of(&items);
    assert_eq!(labels, vec!["length", "motion"], "{items}");
    let syms = c.request(
        "textDocument/documentSymbol",
        json!({"textDocument": {"uri": uri}}),
    );
    assert_eq!(syms[0]["name"], "Link", "{syms}");
    assert_eq!(syms[0]["kind"], 23, "a struct: {syms}");
    c.stop();
}

// Formatting: `dq fmt`'s text as one edit of the whole document.

fn format(c: &mut Client, uri: &str) -> Value {
    c.request(
        "textDocument/formatting",
        json!({"textDocument": {"uri": uri}, "options": {"tabSize": 4, "insertSpaces": true}}),
    )
}

#[test]
fn formatting_is_one_edit_of_the_whole_document() {
    let mut c = Client::start();
    let uri = "file:///tmp/dq-lsp-format/a.dq";
    // Two lines, the second 18 UTF-16 units long (`Θ` is one).
    let text = "real Θ=1;// angle\nif(Θ>0){write(Θ);}";
    c.open(uri, text);
    let edits = format(&mut c, uri);
    assert_eq!(
        edits,
        json!([{
            "range": {"start": {"line": 0, "character": 0}, "end": {"line": 1, "character": 18}},
            "newText": "real Θ = 1; // angle\nif (Θ > 0) {\n    write(Θ);\n}\n"
        }]),
        "{edits}"
    );
    c.stop();
}

#[test]
fn a_formatted_document_needs_no_edit_and_a_broken_one_gets_none() {
    let mut c = Client::start();
    let tidy = "file:///tmp/dq-lsp-format/tidy.dq";
    c.open(tidy, "real x = 1;\n");
    assert_eq!(format(&mut c, tidy), json!([]));
    let broken = "file:///tmp/dq-lsp-format/broken.dq";
    c.open(broken, "real x = ;\n");
    assert_eq!(format(&mut c, broken), Value::Null);
    let unknown = "file:///tmp/dq-lsp-format/never-opened.dq";
    assert_eq!(format(&mut c, unknown), Value::Null);
    c.stop();
}
