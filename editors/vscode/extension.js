// The DQ extension: starts `dq lsp` (diagnostics, hover, completion, signature help, go to
// definition, symbols, formatting) for DQ documents, and opens .asy files as DQ when the
// `dq.asyAsDq` setting says so.

const vscode = require('vscode');
const { LanguageClient } = require('vscode-languageclient/node');

let client;

function asyAsDq(doc) {
  const wanted = vscode.workspace.getConfiguration('dq').get('asyAsDq', false);
  if (wanted && doc.uri.scheme === 'file' && doc.fileName.endsWith('.asy') && doc.languageId !== 'dq') {
    vscode.languages.setTextDocumentLanguage(doc, 'dq');
  }
}

async function activate(context) {
  vscode.workspace.textDocuments.forEach(asyAsDq);
  context.subscriptions.push(vscode.workspace.onDidOpenTextDocument(asyAsDq));

  const command = vscode.workspace.getConfiguration('dq').get('path', 'dq');
  const server = { command, args: ['lsp'] };
  client = new LanguageClient(
    'dq',
    'DQ language server',
    { run: server, debug: server },
    { documentSelector: [{ scheme: 'file', language: 'dq' }, { scheme: 'untitled', language: 'dq' }] }
  );
  await client.start();
  context.subscriptions.push(client);
}

function deactivate() {
  return client ? client.stop() : undefined;
}

module.exports = { activate, deactivate };
