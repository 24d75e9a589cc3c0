//! `dq lsp`'s formatting: textDocument/formatting gives `dq fmt`'s text as one edit of the
//! whole document (the JSON-RPC client is the one of tests/lsp.rs).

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
            init["capabilities"]["documentFormattingProvider"] == json!(true),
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

    fn stop(mut self) {
        self.request("shutdown", Value::Null);
        self.notify("exit", Value::Null);
        let status = self.child.wait().expect("dq lsp ends");
        assert!(status.success(), "{status:?}");
    }
}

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
