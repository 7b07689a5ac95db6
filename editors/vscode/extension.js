// The uavdsl extension: starts `uavdsl lsp` over stdio for .mission files.
// Everything else (diagnostics, hover, completion, formatting) is the server's.
const vscode = require("vscode");
const { LanguageClient } = require("vscode-languageclient/node");

let client;

function activate(context) {
  const configured = vscode.workspace.getConfiguration("uavdsl").get("server.command");
  const [command, ...args] = configured && configured.length ? configured : ["uavdsl", "lsp"];
  const server = { command, args };
  client = new LanguageClient(
    "uavdsl",
    "uavdsl language server",
    { run: server, debug: server },
    {
      documentSelector: [
        { scheme: "file", language: "uavdsl" },
        { scheme: "untitled", language: "uavdsl" },
      ],
    },
  );
  context.subscriptions.push({ dispose: () => client && client.stop() });
  return client.start();
}

function deactivate() {
  return client ? client.stop() : undefined;
}

module.exports = { activate, deactivate };
