// Starts `rapidlint lsp` for RAPID files. Everything the editor shows (diagnostics, hover, completion, outline,
// code actions) comes from the server; the extension itself only knows how to start it.
import * as vscode from "vscode";
import { LanguageClient, LanguageClientOptions, ServerOptions } from "vscode-languageclient/node";

let client: LanguageClient | undefined;

function serverOptions(): ServerOptions {
  const command = vscode.workspace.getConfiguration("rapidlint").get<string[]>("command") ?? ["rapidlint", "lsp"];
  const [program, ...args] = command.length > 0 ? command : ["rapidlint", "lsp"];
  return { command: program, args };
}

async function start(context: vscode.ExtensionContext): Promise<void> {
  const clientOptions: LanguageClientOptions = {
    documentSelector: [{ scheme: "file", language: "rapid" }],
    synchronize: {
      // The server re-reads its configuration and re-forms tasks when these change on disk.
      fileEvents: vscode.workspace.createFileSystemWatcher(
        "**/{pyproject.toml,rapidlint.toml,.rapidlint.toml,*.pgf,*.mod,*.modx,*.sys,*.sysx,*.prg}"),
    },
  };
  client = new LanguageClient("rapidlint", "rapidlint", serverOptions(), clientOptions);
  await client.start();
}

export async function activate(context: vscode.ExtensionContext): Promise<void> {
  context.subscriptions.push(
    vscode.commands.registerCommand("rapidlint.restart", async () => {
      if (client) {
        await client.stop();
      }
      await start(context);
    }),
  );
  await start(context);
}

export async function deactivate(): Promise<void> {
  if (client) {
    await client.stop();
  }
}
