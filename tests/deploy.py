"""The deployment of docs/deployment.md on this machine: pathviz processes, nginx in front.

:func:`start_pathviz` runs ``pathviz serve --port P --db URL`` as its own process (output in a
file) and waits until it answers; :class:`Nginx` runs Debian's nginx in the foreground with
``deploy/nginx-pathviz.conf`` as it is shipped, only its ports changed, inside a minimal main
configuration whose pid, logs and temporary files live in a folder of the test's.
:func:`deployed` runs the whole of it for as long as its ``with`` block lasts.
"""

from __future__ import annotations

import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import httpx
import pytest

from pathviz.run import warm_up

__all__ = ["SITE_CONF", "free_ports", "site_conf", "start_pathviz", "wait_pathviz", "stop", "Nginx",
           "deployed"]

SITE_CONF = Path(__file__).resolve().parents[1] / "deploy" / "nginx-pathviz.conf"


def free_ports(n: int) -> list[int]:
    socks = [socket.socket() for _ in range(n)]
    try:
        for s in socks:
            s.bind(("127.0.0.1", 0))
        return [int(s.getsockname()[1]) for s in socks]
    finally:
        for s in socks:
            s.close()


def site_conf(listen: int, upstreams: list[int]) -> str:
    """The shipped site configuration with the proxy on ``listen`` and the given upstreams."""
    text = SITE_CONF.read_text(encoding="utf-8")
    text, n = re.subn(r"listen 8080;", f"listen 127.0.0.1:{listen};", text)
    servers = re.findall(r"server 127\.0\.0\.1:\d+;", text)
    assert n == 1 and len(servers) == len(upstreams), "the shipped configuration changed shape"
    for old, port in zip(servers, upstreams, strict=True):
        text = text.replace(old, f"server 127.0.0.1:{port};", 1)
    return text


def _wait_http(url: str, proc: subprocess.Popen[bytes], log: Path, timeout_s: float) -> None:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise RuntimeError(f"{proc.args} ended ({proc.returncode}): {log.read_text()}")
        try:
            if httpx.get(url, timeout=2).status_code == 200:
                return
        except httpx.TransportError:
            pass
        time.sleep(0.1)
    raise RuntimeError(f"{url} did not answer in {timeout_s:g} s: {log.read_text()}")


def start_pathviz(port: int, db: str, folder: Path,
                  env: dict[str, str] | None = None) -> subprocess.Popen[bytes]:
    """``pathviz serve`` on 127.0.0.1:``port`` with saved scenes in ``db``, once it answers."""
    log = folder / f"pathviz-{port}.log"
    with log.open("wb") as out:
        proc = subprocess.Popen(
            [sys.executable, "-m", "pathviz", "serve", "--port", str(port), "--db", db],
            stdout=out, stderr=subprocess.STDOUT, env={**os.environ, **(env or {})})
    proc.log = log  # type: ignore[attr-defined]
    return proc


def wait_pathviz(proc: subprocess.Popen[bytes], port: int, timeout_s: float = 180) -> None:
    _wait_http(f"http://127.0.0.1:{port}/api/limits", proc, proc.log,  # type: ignore[attr-defined]
               timeout_s)


def stop(proc: subprocess.Popen[bytes], sig: int = signal.SIGTERM) -> None:
    if proc.poll() is None:
        proc.send_signal(sig)
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(5)


class Nginx:
    """Debian's nginx serving one site configuration from ``folder``, in the foreground."""

    def __init__(self, folder: Path, site: str) -> None:
        self.folder = folder
        folder.mkdir(parents=True, exist_ok=True)
        folder.chmod(0o755)  # run as root, nginx's workers are nobody: they must reach their temp
        (folder / "site.conf").write_text(site, encoding="utf-8")
        temps = "\n".join(f"    {kind}_temp_path {folder}/{kind};"
                          for kind in ("client_body", "proxy", "fastcgi", "uwsgi", "scgi"))
        (folder / "nginx.conf").write_text(
            f"daemon off;\nworker_processes 1;\npid {folder}/nginx.pid;\n"
            f"error_log {folder}/error.log warn;\nevents {{ worker_connections 256; }}\n"
            f"http {{\n    access_log {folder}/access.log;\n{temps}\n"
            f"    include {folder}/site.conf;\n}}\n", encoding="utf-8")
        self.proc: subprocess.Popen[bytes] | None = None

    def start(self, port: int, timeout_s: float = 20) -> Nginx:
        binary = shutil.which("nginx") or "/usr/sbin/nginx"
        log = self.folder / "stderr.log"
        with log.open("wb") as out:
            self.proc = subprocess.Popen(
                [binary, "-p", str(self.folder), "-e", str(self.folder / "error.log"),
                 "-c", str(self.folder / "nginx.conf")], stdout=out, stderr=subprocess.STDOUT)
        _wait_http(f"http://127.0.0.1:{port}/api/limits", self.proc, log, timeout_s)
        return self

    def stop(self) -> None:
        if self.proc is not None:
            stop(self.proc, signal.SIGQUIT)  # nginx's graceful stop


@contextmanager
def deployed(db: str, folder: Path, env: dict[str, str] | None = None
             ) -> Iterator[dict[str, Any]]:
    """Two pathviz processes on the database ``db`` (``env`` added to their environment),
    nginx in front: their addresses."""
    if shutil.which("nginx") is None and not os.path.exists("/usr/sbin/nginx"):
        msg = "nginx is not installed (apt-get install -y nginx)"
        if os.environ.get("CI"):
            pytest.fail(msg)
        pytest.skip(msg)
    warm_up()  # compiled here once, the kernels' cache serves the four processes below
    a, b, proxy = free_ports(3)
    # one planner worker process each (PATHVIZ_WORKERS): the runs take the serving path, and
    # not every core's worker starts at once on a small machine
    procs = [start_pathviz(port, db, folder, {"PATHVIZ_WORKERS": "1", **(env or {})})
             for port in (a, b)]
    nginx = Nginx(folder / "nginx", site_conf(proxy, [a, b]))
    try:
        for proc, port in zip(procs, (a, b), strict=True):
            wait_pathviz(proc, port)
        nginx.start(proxy)
        yield {"a": f"127.0.0.1:{a}", "b": f"127.0.0.1:{b}", "proxy": f"127.0.0.1:{proxy}",
               "procs": procs}
    finally:
        nginx.stop()
        for proc in procs:
            stop(proc)
