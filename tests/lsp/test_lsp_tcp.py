"""``rapidlint lsp --tcp HOST:PORT``: the same server on a TCP port (for debugging with a client attached by hand),
and the command's usage errors."""

from __future__ import annotations

import json
import socket
import subprocess
import sys
import time

import pytest

pytest.importorskip("pygls", reason="the lsp extra (pygls) is not installed")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _message(body: dict) -> bytes:
    data = json.dumps(body).encode()
    return f"Content-Length: {len(data)}\r\n\r\n".encode() + data


def _read(sock: socket.socket) -> dict:
    buf = b""
    while b"\r\n\r\n" not in buf:
        buf += sock.recv(65536)
    head, _, rest = buf.partition(b"\r\n\r\n")
    length = int(next(h for h in head.decode().split("\r\n") if h.lower().startswith("content-length")).split(":")[1])
    while len(rest) < length:
        rest += sock.recv(65536)
    return json.loads(rest[:length])


def test_tcp_server_answers_initialize(tmp_path):
    port = _free_port()
    proc = subprocess.Popen([sys.executable, "-m", "rapidlint", "lsp", "--no-plugins", "--tcp", f"127.0.0.1:{port}"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        deadline = time.monotonic() + 60
        while True:
            try:
                sock = socket.create_connection(("127.0.0.1", port), timeout=60)
                break
            except OSError:
                if time.monotonic() > deadline or proc.poll() is not None:
                    raise
                time.sleep(0.1)
        with sock:
            sock.sendall(_message({"jsonrpc": "2.0", "id": 1, "method": "initialize",
                                   "params": {"capabilities": {}, "rootUri": tmp_path.as_uri()}}))
            reply = _read(sock)
            caps = reply["result"]["capabilities"]
            assert caps["hoverProvider"] and caps["definitionProvider"] and caps["documentSymbolProvider"]
            assert reply["result"]["serverInfo"]["name"] == "rapidlint"
    finally:
        proc.kill()
        proc.wait(10)


@pytest.mark.parametrize("args, message", [(["--tcp", "nohostport"], "expected HOST:PORT"),
                                           (["--config", "missing.toml"], "no such file")])
def test_usage_errors_exit_2_with_a_message(args, message, tmp_path):
    proc = subprocess.run([sys.executable, "-m", "rapidlint", "lsp", *args], capture_output=True, text=True,
                          cwd=tmp_path, timeout=60, stdin=subprocess.DEVNULL)
    assert proc.returncode == 2 and message in proc.stderr and "Traceback" not in proc.stderr
