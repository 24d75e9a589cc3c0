//! `dq lsp`: a language server over standard input and output, for any editor that speaks the
//! Language Server Protocol. It reports the checker's diagnostics as you type (the whole text
//! is checked on every change, imports found beside the file), and answers hover (signature
//! and doc from the built-in table, or the declaration as written), completion (names,
//! fields and methods after `.`, parameter names inside a call), signature help, go to
//! definition (across `import "file"`), document symbols and formatting (through `dq fmt`'s
//! formatter, as one edit of the whole document).

mod document;
mod position;

use crate::check::field_names;
use crate::interpreter::Interpreter;
use crate::stdlib;
use crate::types::Type;
use document::{call_at, declarations, resolve, word_at, Decl, DeclKind};
use lsp_server::{Connection, Message, Notification, Request, RequestId, Response};
use lsp_types::notification::{
    DidChangeTextDocument, DidCloseTextDocument, DidOpenTextDocument, Notification as _,
    PublishDiagnostics,
};
use lsp_types::request::{
    Completion, DocumentSymbolRequest, Formatting, GotoDefinition, HoverRequest, Request as _,
    SignatureHelpRequest,
};
use lsp_types::{
    CompletionItem, CompletionItemKind, CompletionOptions, CompletionResponse, Diagnostic,
    DiagnosticSeverity, DocumentSymbol, DocumentSymbolResponse, GotoDefinitionResponse, Hover,
    HoverContents, HoverProviderCapability, Location, MarkupContent, MarkupKind, OneOf,
    ParameterInformation, ParameterLabel, PublishDiagnosticsParams, ServerCapabilities,
    SignatureHelp, SignatureHelpOptions, SignatureInformation, SymbolKind,
    TextDocumentPositionParams, TextDocumentSyncCapability, TextDocumentSyncKind, Uri,
};
use position::LineIndex;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::str::FromStr;

/// Serves one client until it asks to shut down and exit.
pub fn run() -> Result<(), String> {
    let (connection, io_threads) = Connection::stdio();
    serve(&connection)?;
    // The writer thread ends when the connection's sender is gone.
    drop(connection);
    io_threads.join().map_err(|e| e.to_string())
}

/// The server on a connection (a test gives it an in-memory one).
pub fn serve(connection: &Connection) -> Result<(), String> {
    let capabilities = ServerCapabilities {
        text_document_sync: Some(TextDocumentSyncCapability::Kind(TextDocumentSyncKind::FULL)),
        hover_provider: Some(HoverProviderCapability::Simple(true)),
        completion_provider: Some(CompletionOptions {
            trigger_characters: Some(vec![".".to_string()]),
            ..CompletionOptions::default()
        }),
        signature_help_provider: Some(SignatureHelpOptions {
            trigger_characters: Some(vec!["(".to_string(), ",".to_string()]),
            ..SignatureHelpOptions::default()
        }),
        definition_provider: Some(OneOf::Left(true)),
        document_symbol_provider: Some(OneOf::Left(true)),
        document_formatting_provider: Some(OneOf::Left(true)),
        ..ServerCapabilities::default()
    };
    let caps = serde_json::to_value(capabilities).map_err(|e| e.to_string())?;
    connection.initialize(caps).map_err(|e| e.to_string())?;
    let mut server = Server::default();
    for msg in &connection.receiver {
        match msg {
            Message::Request(req) => {
                if connection
                    .handle_shutdown(&req)
                    .map_err(|e| e.to_string())?
                {
                    return Ok(());
                }
                let resp = server.request(req);
                send(connection, Message::Response(resp))?;
            }
            Message::Notification(n) => {
                for out in server.notification(n) {
                    send(connection, Message::Notification(out))?;
                }
            }
            Message::Response(_) => {}
        }
    }
    Ok(())
}

fn send(connection: &Connection, msg: Message) -> Result<(), String> {
    connection.sender.send(msg).map_err(|e| e.to_string())
}

#[derive(Default)]
struct Server {
    docs: HashMap<String, String>,
}

/// The file a `file://` URI names (percent escapes decoded).
fn uri_path(uri: &Uri) -> PathBuf {
    let s = uri.as_str();
    let raw = s.strip_prefix("file://").unwrap_or(s);
    let bytes = raw.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = bytes
            .get(i + 1..i + 3)
            .and_then(|h| std::str::from_utf8(h).ok())
            .and_then(|h| u8::from_str_radix(h, 16).ok());
        match (bytes[i], hex) {
            (b'%', Some(b)) => {
                out.push(b);
                i += 3;
            }
            (b, _) => {
                out.push(b);
                i += 1;
            }
        }
    }
    PathBuf::from(String::from_utf8_lossy(&out).into_owned())
}

/// The `file://` URI of a path.
fn path_uri(path: &Path) -> Option<Uri> {
    let mut s = String::from("file://");
    for b in path.to_string_lossy().bytes() {
        if b.is_ascii_alphanumeric() || b"/-._~".contains(&b) {
            s.push(char::from(b));
        } else {
            s.push_str(&format!("%{b:02X}"));
        }
    }
    Uri::from_str(&s).ok()
}

fn markdown(text: String) -> HoverContents {
    HoverContents::Markup(MarkupContent {
        kind: MarkupKind::Markdown,
        value: text,
    })
}

impl Server {
    fn notification(&mut self, n: Notification) -> Vec<Notification> {
        match n.method.as_str() {
            DidOpenTextDocument::METHOD => {
                let Ok(p) =
                    serde_json::from_value::<lsp_types::DidOpenTextDocumentParams>(n.params)
                else {
                    return Vec::new();
                };
                let uri = p.text_document.uri;
                self.docs
                    .insert(uri.as_str().to_string(), p.text_document.text);
                self.publish(&uri)
            }
            DidChangeTextDocument::METHOD => {
                let Ok(p) =
                    serde_json::from_value::<lsp_types::DidChangeTextDocumentParams>(n.params)
                else {
                    return Vec::new();
                };
                let uri = p.text_document.uri;
                if let Some(change) = p.content_changes.into_iter().last() {
                    self.docs.insert(uri.as_str().to_string(), change.text);
                }
                self.publish(&uri)
            }
            DidCloseTextDocument::METHOD => {
                let Ok(p) =
                    serde_json::from_value::<lsp_types::DidCloseTextDocumentParams>(n.params)
                else {
                    return Vec::new();
                };
                self.docs.remove(p.text_document.uri.as_str());
                vec![diagnostics_notification(p.text_document.uri, Vec::new())]
            }
            _ => Vec::new(),
        }
    }

    /// The checker's diagnostics of a document.
    fn publish(&self, uri: &Uri) -> Vec<Notification> {
        let Some(text) = self.docs.get(uri.as_str()) else {
            return Vec::new();
        };
        let path = uri_path(uri);
        let mut interp = Interpreter::new();
        let mut out = Vec::new();
        if let Err(d) = interp.check_text_at(&path, text) {
            let index = LineIndex::new(text);
            let own = path.display().to_string();
            for item in &d.items {
                let mut message = item.message.clone();
                for note in &item.notes {
                    message.push_str(&format!("\nnote: {note}"));
                }
                // An error in an imported file is shown at the top, naming it.
                let (range, message) = match item.span {
                    Some(s) if interp.sources().get(s.file).is_some_and(|f| f.name == own) => {
                        (index.range(s.start as usize, s.end as usize), message)
                    }
                    Some(s) => {
                        let file = interp
                            .sources()
                            .get(s.file)
                            .map_or_else(String::new, |f| f.name.clone());
                        (index.range(0, 0), format!("in {file}: {message}"))
                    }
                    None => (index.range(0, 0), message),
                };
                out.push(Diagnostic {
                    range,
                    severity: Some(DiagnosticSeverity::ERROR),
                    source: Some("dq".to_string()),
                    message,
                    ..Diagnostic::default()
                });
            }
        }
        vec![diagnostics_notification(uri.clone(), out)]
    }

    fn request(&mut self, req: Request) -> Response {
        let id = req.id.clone();
        let result = match req.method.as_str() {
            HoverRequest::METHOD => self.with_position(req, |s, p| s.hover(p)),
            Completion::METHOD => self.with_position(req, |s, p| s.completion(p)),
            SignatureHelpRequest::METHOD => self.with_position(req, |s, p| s.signature_help(p)),
            GotoDefinition::METHOD => self.with_position(req, |s, p| s.definition(p)),
            DocumentSymbolRequest::METHOD => {
                match serde_json::from_value::<lsp_types::DocumentSymbolParams>(req.params) {
                    Ok(p) => Ok(self.symbols(&p.text_document.uri)),
                    Err(e) => Err(e.to_string()),
                }
            }
            Formatting::METHOD => {
                match serde_json::from_value::<lsp_types::DocumentFormattingParams>(req.params) {
                    Ok(p) => Ok(self.formatting(&p.text_document.uri)),
                    Err(e) => Err(e.to_string()),
                }
            }
            other => {
                return Response::new_err(
                    id,
                    lsp_server::ErrorCode::MethodNotFound as i32,
                    format!("dq lsp does not answer {other}"),
                )
            }
        };
        match result {
            Ok(value) => Response::new_ok(id, value),
            Err(e) => invalid(id, e),
        }
    }

    /// Runs an answer for a request whose parameters hold a document and a position.
    fn with_position(
        &self,
        req: Request,
        answer: impl Fn(&Server, &Spot) -> serde_json::Value,
    ) -> Result<serde_json::Value, String> {
        // Every such request's parameters begin with textDocument and position.
        let p: TextDocumentPositionParams =
            serde_json::from_value(req.params).map_err(|e| e.to_string())?;
        let Some(text) = self.docs.get(p.text_document.uri.as_str()) else {
            return Ok(serde_json::Value::Null);
        };
        let offset = LineIndex::new(text).offset(p.position);
        let spot = Spot {
            uri: p.text_document.uri.clone(),
            text,
            offset,
            decls: parse_decls(text),
        };
        Ok(answer(self, &spot))
    }

    /// The whole document formatted, as one edit; no edit when it is formatted already,
    /// and none (`null`) when it does not parse (its diagnostics say why).
    fn formatting(&self, uri: &Uri) -> serde_json::Value {
        let Some(text) = self.docs.get(uri.as_str()) else {
            return serde_json::Value::Null;
        };
        match crate::fmt::format_source(text, 0) {
            Ok(new) if new == *text => serde_json::json!([]),
            Ok(new) => to_json(vec![lsp_types::TextEdit {
                range: LineIndex::new(text).range(0, text.len()),
                new_text: new,
            }]),
            Err(_) => serde_json::Value::Null,
        }
    }

    fn hover(&self, s: &Spot) -> serde_json::Value {
        let Some((start, end)) = word_at(s.text, s.offset) else {
            return serde_json::Value::Null;
        };
        let word = &s.text[start..end];
        let after_dot = s.text[..start].ends_with('.');
        let mut text = String::new();
        if !after_dot {
            if let Some(d) = resolve(&s.decls, word, start) {
                text = format!("```dq\n{}\n```\n{}", d.text, kind_name(d.kind));
            }
        }
        if text.is_empty() {
            text = library_doc(word, after_dot);
        }
        if text.is_empty() {
            return serde_json::Value::Null;
        }
        let index = LineIndex::new(s.text);
        to_json(Hover {
            contents: markdown(text),
            range: Some(index.range(start, end)),
        })
    }

    fn completion(&self, s: &Spot) -> serde_json::Value {
        let start = word_at(s.text, s.offset).map_or(s.offset, |(a, _)| a);
        let prefix = &s.text[start..s.offset.max(start)];
        let mut items: Vec<CompletionItem> = Vec::new();
        if s.text[..start].ends_with('.') {
            items = members(s, start - 1);
        } else {
            if let Some((callee, _)) = call_at(s.text, start) {
                for name in parameter_names(&callee) {
                    items.push(item(format!("{name}="), CompletionItemKind::PROPERTY, None));
                }
            }
            for d in s
                .decls
                .iter()
                .filter(|d| d.scope.0 <= start && start <= d.scope.1)
            {
                items.push(item(
                    d.name.to_string(),
                    decl_kind(d.kind),
                    Some(d.text.clone()),
                ));
            }
            for e in stdlib::builtins() {
                if e.module.is_none() && e.sig.receiver.is_none() && !e.sig.name.starts_with("__") {
                    let mut it = item(
                        e.sig.name.to_string(),
                        CompletionItemKind::FUNCTION,
                        Some(e.sig.to_string()),
                    );
                    it.documentation = Some(lsp_types::Documentation::String(e.doc.to_string()));
                    items.push(it);
                }
            }
            for (c, ty) in stdlib::constants() {
                items.push(item(
                    c.name.to_string(),
                    CompletionItemKind::CONSTANT,
                    Some(format!("{ty} {}", c.name)),
                ));
            }
            for k in crate::syntax::keywords() {
                items.push(item(k.to_string(), CompletionItemKind::KEYWORD, None));
            }
            for t in Type::NAMES {
                items.push(item(t.to_string(), CompletionItemKind::CLASS, None));
            }
        }
        items.retain(|i| i.label.starts_with(prefix));
        // One item a name (the first overload stands for the others).
        let mut seen = std::collections::HashSet::new();
        items.retain(|i| seen.insert(i.label.clone()));
        to_json(CompletionResponse::Array(items))
    }

    fn signature_help(&self, s: &Spot) -> serde_json::Value {
        let Some((callee, active)) = call_at(s.text, s.offset) else {
            return serde_json::Value::Null;
        };
        let mut signatures = Vec::new();
        if let Some(d) =
            resolve(&s.decls, &callee, s.offset).filter(|d| d.kind == DeclKind::Function)
        {
            signatures.push(signature(d.text.clone(), d.params.clone(), None));
        } else {
            for e in stdlib::builtins() {
                if *e.sig.name == *callee && e.sig.receiver.is_none() && e.module.is_none() {
                    let params = e.sig.params.iter().map(param_text).collect();
                    signatures.push(signature(e.sig.to_string(), params, Some(e.doc)));
                }
            }
        }
        if signatures.is_empty() {
            return serde_json::Value::Null;
        }
        // The first overload with room for the argument the cursor is at.
        let fits = signatures
            .iter()
            .position(|s| s.parameters.as_ref().is_some_and(|p| p.len() > active))
            .unwrap_or(0);
        to_json(SignatureHelp {
            signatures,
            active_signature: Some(fits as u32),
            active_parameter: Some(active as u32),
        })
    }

    fn definition(&self, s: &Spot) -> serde_json::Value {
        let Some((start, end)) = word_at(s.text, s.offset) else {
            return serde_json::Value::Null;
        };
        let word = &s.text[start..end];
        if let Some(d) = resolve(&s.decls, word, start) {
            let index = LineIndex::new(s.text);
            return to_json(GotoDefinitionResponse::Scalar(Location::new(
                s.uri.clone(),
                index.range(d.at.0, d.at.1),
            )));
        }
        // A top-level name of an imported file.
        let base = uri_path(&s.uri);
        let dir = base.parent().map(Path::to_path_buf).unwrap_or_default();
        for (file, include) in imported_files(s.text) {
            // As the checker reads them: an include of `NAME` is `NAME.asy` when there is no
            // file `NAME` (as Asymptote's); an import is the file named.
            let mut path = dir.join(&file);
            if include && path.extension().is_none() && !path.exists() {
                path = dir.join(format!("{file}.asy"));
            }
            let Ok(text) = std::fs::read_to_string(&path) else {
                continue;
            };
            let decls = parse_decls(&text);
            if let Some(d) = decls.iter().find(|d| d.top_level && &*d.name == word) {
                let index = LineIndex::new(&text);
                if let Some(uri) = path_uri(&path) {
                    return to_json(GotoDefinitionResponse::Scalar(Location::new(
                        uri,
                        index.range(d.at.0, d.at.1),
                    )));
                }
            }
        }
        serde_json::Value::Null
    }

    fn symbols(&self, uri: &Uri) -> serde_json::Value {
        let Some(text) = self.docs.get(uri.as_str()) else {
            return serde_json::Value::Null;
        };
        let index = LineIndex::new(text);
        let symbols: Vec<DocumentSymbol> = parse_decls(text)
            .into_iter()
            .filter(|d| d.top_level)
            .map(|d| {
                let range = index.range(d.at.0, d.at.1);
                #[allow(deprecated)] // `deprecated` is a field the type still requires
                DocumentSymbol {
                    name: d.name.to_string(),
                    detail: Some(d.text.clone()),
                    kind: match d.kind {
                        DeclKind::Function => SymbolKind::FUNCTION,
                        DeclKind::Typedef => SymbolKind::TYPE_PARAMETER,
                        DeclKind::Struct => SymbolKind::STRUCT,
                        DeclKind::Variable | DeclKind::Parameter => SymbolKind::VARIABLE,
                    },
                    tags: None,
                    deprecated: None,
                    range,
                    selection_range: range,
                    children: None,
                }
            })
            .collect();
        to_json(DocumentSymbolResponse::Nested(symbols))
    }
}

/// A request's document and cursor.
struct Spot<'a> {
    uri: Uri,
    text: &'a str,
    offset: usize,
    decls: Vec<Decl>,
}

fn parse_decls(text: &str) -> Vec<Decl> {
    let (program, _) = crate::syntax::parse_program(text, 0);
    declarations(&program, text)
}

/// The files a script imports or includes by name (`import "lib.dq";`, `include "defs";`),
/// each with whether it is an include.
fn imported_files(text: &str) -> Vec<(String, bool)> {
    let (program, _) = crate::syntax::parse_program(text, 0);
    program
        .stmts
        .iter()
        .filter_map(|s| match &s.kind {
            crate::syntax::ast::StmtKind::Import(crate::syntax::ast::Import::File {
                path, ..
            }) => Some((path.to_string(), false)),
            crate::syntax::ast::StmtKind::Include { path, .. } => Some((path.to_string(), true)),
            _ => None,
        })
        .collect()
}

fn to_json<T: serde::Serialize>(x: T) -> serde_json::Value {
    serde_json::to_value(x).unwrap_or(serde_json::Value::Null)
}

fn invalid(id: RequestId, e: String) -> Response {
    Response::new_err(id, lsp_server::ErrorCode::InvalidParams as i32, e)
}

fn diagnostics_notification(uri: Uri, diagnostics: Vec<Diagnostic>) -> Notification {
    Notification::new(
        PublishDiagnostics::METHOD.to_string(),
        PublishDiagnosticsParams {
            uri,
            diagnostics,
            version: None,
        },
    )
}

fn item(label: String, kind: CompletionItemKind, detail: Option<String>) -> CompletionItem {
    CompletionItem {
        label,
        kind: Some(kind),
        detail,
        ..CompletionItem::default()
    }
}

fn kind_name(k: DeclKind) -> &'static str {
    match k {
        DeclKind::Variable => "a variable of this script",
        DeclKind::Function => "a function of this script",
        DeclKind::Parameter => "a parameter",
        DeclKind::Typedef => "a type of this script",
        DeclKind::Struct => "a struct of this script",
    }
}

fn decl_kind(k: DeclKind) -> CompletionItemKind {
    match k {
        DeclKind::Function => CompletionItemKind::FUNCTION,
        DeclKind::Typedef => CompletionItemKind::CLASS,
        DeclKind::Struct => CompletionItemKind::STRUCT,
        DeclKind::Variable | DeclKind::Parameter => CompletionItemKind::VARIABLE,
    }
}

/// Every overload of a built-in (or method, after `.`) with its doc, or a constant's type and
/// doc, in Markdown.
fn library_doc(word: &str, method: bool) -> String {
    let mut out = String::new();
    for e in stdlib::builtins() {
        if *e.sig.name == *word && e.sig.receiver.is_some() == method && e.module.is_none() {
            out.push_str(&format!("```dq\n{}\n```\n{}\n\n", e.sig, e.doc));
        }
    }
    if !method {
        if let Some((c, ty)) = stdlib::constants().iter().find(|(c, _)| c.name == word) {
            out.push_str(&format!("```dq\n{ty} {}\n```\n{}\n", c.name, c.doc));
        }
        if out.is_empty() && Type::NAMES.contains(&word) {
            out = format!("`{word}` is a built-in type.");
        }
    }
    out.trim_end().to_string()
}

/// The parameter names the built-ins or the script's functions called `callee` take.
fn parameter_names(callee: &str) -> Vec<String> {
    stdlib::builtins()
        .iter()
        .filter(|e| *e.sig.name == *callee && e.sig.receiver.is_none())
        .flat_map(|e| e.sig.params.iter().map(|p| p.name.to_string()))
        .collect()
}

/// What may follow `x.`: the fields and methods of x's type when x is a declared variable, or
/// those of every type.
fn members(s: &Spot, dot: usize) -> Vec<CompletionItem> {
    let declared = word_at(s.text, dot)
        .and_then(|(a, b)| resolve(&s.decls, &s.text[a..b], a))
        .and_then(|d| d.ty.clone());
    // A variable of one of the script's structs: its fields and methods.
    if let Some(name) = &declared {
        let own: Vec<CompletionItem> = s
            .decls
            .iter()
            .filter(|d| d.member_of.as_deref() == Some(name.as_str()))
            .map(|d| {
                let kind = match d.kind {
                    DeclKind::Function => CompletionItemKind::METHOD,
                    _ => CompletionItemKind::FIELD,
                };
                item(d.name.to_string(), kind, Some(d.text.clone()))
            })
            .collect();
        if !own.is_empty() {
            return own;
        }
    }
    let ty = declared.as_deref().and_then(type_named);
    let known = ty.is_some();
    let types: Vec<Type> = match ty {
        Some(t) => vec![t],
        None => [
            Type::Pair,
            Type::Triple,
            Type::Dual,
            Type::Quat,
            Type::DualQuat,
        ]
        .into_iter()
        .collect(),
    };
    let mut items = Vec::new();
    for t in &types {
        for f in field_names(t) {
            items.push(item(
                f.to_string(),
                CompletionItemKind::FIELD,
                Some(t.to_string()),
            ));
        }
    }
    for e in stdlib::builtins() {
        if let Some(r) = &e.sig.receiver {
            if !known || types.contains(r) {
                items.push(item(
                    e.sig.name.to_string(),
                    CompletionItemKind::METHOD,
                    Some(e.sig.to_string()),
                ));
            }
        }
    }
    if types.iter().any(|t| matches!(t, Type::Array(_))) {
        for m in ["push", "pop", "append"] {
            items.push(item(m.to_string(), CompletionItemKind::METHOD, None));
        }
    }
    items
}

/// A type written as a name, or a name followed by `[]`s.
fn type_named(text: &str) -> Option<Type> {
    let base = text.trim_end_matches("[]");
    let depth = (text.len() - base.len()) / 2;
    let mut t = Type::from_name(base.trim())?;
    for _ in 0..depth {
        t = Type::array(t);
    }
    Some(t)
}

/// A parameter as the signature's label shows it (`real x`, `triple f(pair)`), so the editor
/// can find it there.
fn param_text(p: &crate::signature::ParamSig) -> String {
    match &p.ty {
        Type::Function(ft) => {
            let params: Vec<String> = ft.params.iter().map(Type::to_string).collect();
            format!("{} {}({})", ft.ret, p.name, params.join(", "))
        }
        t => format!("{t} {}", p.name),
    }
}

fn signature(label: String, params: Vec<String>, doc: Option<&str>) -> SignatureInformation {
    SignatureInformation {
        label,
        documentation: doc.map(|d| lsp_types::Documentation::String(d.to_string())),
        parameters: Some(
            params
                .into_iter()
                .map(|p| ParameterInformation {
                    label: ParameterLabel::Simple(p),
                    documentation: None,
                })
                .collect(),
        ),
        active_parameter: None,
    }
}
