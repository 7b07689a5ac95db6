"""The language server (``uavdsl lsp``): a thin adapter from LSP to the front end.

:mod:`uavdsl.lsp.analysis` answers the editor's questions from what the CLI
computes anyway (the loader, the checks, lint, the formatter); it has no
protocol in it. :mod:`uavdsl.lsp.server` speaks LSP (pygls) and converts
positions; it has no analysis in it. pygls is imported only by the server.
"""
