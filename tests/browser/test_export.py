"""The Export menu in a real browser: each export is a download, parsed: the SVG as XML with the
scene and the path, the PNG decoded at the canvas size, the CSV waypoints from start to goal, and
the WebM with its signature and more than one frame. One page and one run for the module."""

from __future__ import annotations

import csv
import io
import math
import re
import struct
import zlib
from collections.abc import Iterator
from pathlib import Path
from typing import Any
from xml.etree import ElementTree

import pytest
from playwright.sync_api import expect

from .conftest import Applet
from .pages import flat, module_applet
from .test_csp import WATCH, violations

pytestmark = pytest.mark.browser

SVG = "{http://www.w3.org/2000/svg}"
NAME = "open_holonomic-rrt-connect-seed1"
SHOTS = Path(__file__).resolve().parents[2] / "docs" / "screenshots"


@pytest.fixture(scope="module")
def solved(chromium: Any, live_server: str) -> Iterator[Applet]:
    """The open_holonomic example solved by RRT-Connect with seed 1."""
    for a in module_applet(chromium, live_server, WATCH):
        a.open_example("open_holonomic")
        a.set_speed(None)
        a.command("run")
        a.wait("p.mode === 'done' && p.solved", timeout=60_000)
        yield a


def export(a: Applet, item: str, timeout: float = 15_000) -> tuple[str, bytes]:
    """Choose `item` in the Export menu with the mouse; the download's name and bytes."""
    with a.page.expect_download(timeout=timeout) as info:
        a.page.click("#export-button")
        a.page.click(f"#export-menu [data-command={item}]")
    d = info.value
    return d.suggested_filename, Path(d.path()).read_bytes()


def numbers(d: str) -> list[float]:
    return [float(v) for v in re.findall(r"-?\d+(?:\.\d+)?(?:e-?\d+)?", d)]


def test_svg_has_the_scene_the_tree_and_the_path(solved: Applet) -> None:
    name, body = export(solved, "exportSvg")
    assert name == f"{NAME}.svg"
    root = ElementTree.fromstring(body)
    assert root.tag == f"{SVG}svg"
    scene = solved.get("scenario")
    polygons = root.findall(f".//{SVG}g[@id='obstacles']/{SVG}polygon")
    assert len(polygons) == len(scene["obstacles"])
    first = [[float(v) for v in p.split(",")] for p in polygons[0].get("points", "").split()]
    assert flat(first) == pytest.approx(flat(scene["obstacles"][0]), abs=1e-4)
    tree = root.find(f".//{SVG}g[@class='tree0']/{SVG}path")
    assert tree is not None and tree.get("d", "").count("M") >= 1
    path = root.find(f".//{SVG}g[@id='path']")
    assert path is not None
    length = float(path.get("data-length", "nan"))
    assert length == pytest.approx(solved.get("pathLength"), rel=1e-6)
    d = " ".join(p.get("d", "") for p in path.findall(f"{SVG}path")[1:])  # after the white halo
    xy = numbers(d)
    assert xy[:2] == pytest.approx(scene["start"][:2], abs=1e-3)
    assert xy[-2:] == pytest.approx(scene["goal"][:2], abs=1e-3)


def test_png_decodes_at_the_canvas_size(solved: Applet) -> None:
    name, body = export(solved, "exportPng")
    assert name == f"{NAME}.png"
    assert body[:8] == b"\x89PNG\r\n\x1a\n"
    chunks: dict[bytes, bytes] = {}
    at = 8
    idat = b""
    while at < len(body):
        (n,) = struct.unpack(">I", body[at:at + 4])
        kind, data = body[at + 4:at + 8], body[at + 8:at + 8 + n]
        assert zlib.crc32(kind + data) == struct.unpack(">I", body[at + 8 + n:at + 12 + n])[0]
        chunks.setdefault(kind, data)
        idat += data if kind == b"IDAT" else b""
        at += 12 + n
    width, height, depth, colour = struct.unpack(">IIBB", chunks[b"IHDR"][:10])
    size = solved.page.evaluate(
        "() => { const c = document.getElementById('scene'); return [c.width, c.height]; }")
    assert [width, height] == size
    channels = {2: 3, 6: 4}[colour]
    assert depth == 8
    assert len(zlib.decompress(idat)) == height * (1 + width * channels)


def test_csv_waypoints_run_from_start_to_goal(solved: Applet) -> None:
    a = solved
    with a.page.expect_download() as info:  # by keyboard: e opens the menu, arrows pick, Enter
        a.page.locator("#scene").focus()
        a.page.keyboard.press("e")
        expect(a.page.locator("#export-menu")).to_be_visible()
        for _ in range(2):
            a.page.keyboard.press("ArrowDown")
        expect(a.page.locator("#export-menu [data-command=exportCsv]")).to_be_focused()
        a.page.keyboard.press("Enter")
    assert info.value.suggested_filename == f"{NAME}-path.csv"
    expect(a.page.locator("#export-menu")).to_be_hidden()
    text = Path(info.value.path()).read_text()
    rows = list(csv.DictReader(io.StringIO(text)))
    toast = a.page.locator("#toast")
    expect(toast).to_contain_text("waypoints")
    said = re.search(r"(\d+) waypoints, at most ([\d.]+) m apart", toast.inner_text())
    assert said is not None
    count, step = int(said.group(1)), float(said.group(2))
    assert len(rows) == count
    scene = a.get("scenario")
    first, last = rows[0], rows[-1]
    for row, pose in ((first, scene["start"]), (last, scene["goal"])):
        assert [float(row["x"]), float(row["y"])] == pytest.approx(pose[:2], abs=1e-6)
        turn = float(row["theta"]) - pose[2]  # the same heading, up to whole turns
        assert math.cos(turn) == pytest.approx(1, abs=1e-9)
        assert -math.pi <= float(row["theta"]) < math.pi
    s = [float(r["s"]) for r in rows]
    assert s[-1] == pytest.approx(a.get("pathLength"), rel=1e-6)
    xy = [(float(r["x"]), float(r["y"])) for r in rows]
    gaps = [math.dist(p, q) for p, q in zip(xy, xy[1:], strict=False)]
    assert max(gaps) <= step + 1e-6
    assert {r["direction"] for r in rows} == {"1"}
    assert [int(r["i"]) for r in rows] == list(range(len(rows)))
    assert len({r["segment"] for r in rows}) >= 2


def test_svg_of_a_replay_shows_what_is_applied(solved: Applet) -> None:
    """Scrubbed back half-way, the picture holds the nodes and edges applied so far, no path."""
    a = solved
    half = a.get("received") // 2
    a.page.locator("#scrub").fill(str(half))
    a.wait(f"p.applied === {half}")
    applied = a.get("events")[:half]
    nodes = sum(e["type"] == "node" for e in applied)
    edges = sum((e["type"] == "node" and e["path"] is not None) or e["type"] == "edge"
                for e in applied)
    _, body = export(a, "exportSvg")
    root = ElementTree.fromstring(body)
    d = [p.get("d", "") for k in range(3)
         for p in root.findall(f".//{SVG}g[@class='tree{k}']/{SVG}path")]
    dots = sum(x.count("h0") for x in d)  # a node is a dot: "M x y h0"
    assert dots == nodes == a.get("counts")["nodes"] > 0
    assert sum(x.count("M") for x in d) - dots == edges  # an edge (forward only here): one M
    assert (root.find(f".//{SVG}g[@id='path']") is None) == (not a.get("solved"))
    a.page.keyboard.press("End")
    a.wait("p.applied === p.received")


def ebml_blocks(data: bytes) -> int:
    """Count the frames (SimpleBlock and BlockGroup elements) of a WebM file."""
    def vint(at: int) -> tuple[int, int, int]:
        n = 9 - data[at].bit_length()  # the length is marked by the first set bit
        value = int.from_bytes(data[at:at + n], "big")
        return value, at + n, n
    enter = {0x18538067, 0x1F43B675}  # Segment and Cluster: read their children
    count, at = 0, 0
    while at < len(data):
        ident, at, _ = vint(at)
        size, at, n = vint(at)
        size &= (1 << (7 * n)) - 1  # drop the length marker
        if ident in enter:
            continue
        if ident in (0xA3, 0xA0):
            count += 1
        at += size
    return count


def test_video_is_webm_with_frames(solved: Applet) -> None:
    name, body = export(solved, "exportVideo", timeout=90_000)
    assert name == f"{NAME}.webm"
    assert body[:4] == b"\x1a\x45\xdf\xa3"  # EBML
    assert b"webm" in body[:64]
    assert ebml_blocks(body) > 25
    expect(solved.page.locator("#toast")).to_contain_text(f"{NAME}.webm saved")
    solved.page.click("#export-button")
    expect(solved.page.locator("#export-menu")).to_be_visible()
    solved.screenshot("export-menu")
    solved.page.screenshot(path=str(SHOTS / "export-menu.png"))
    solved.page.keyboard.press("Escape")
    expect(solved.page.locator("#export-menu")).to_be_hidden()
    expect(solved.page.locator("#export-button")).to_be_focused()
    assert violations(solved.page) == []  # downloads and the recording stay within the CSP


def test_reverse_driving_is_dashed_and_in_the_csv(solved: Applet) -> None:
    """A Reeds-Shepp parking run: reverse pieces dashed and cusps ringed in the SVG, direction -1
    rows in the CSV, and the CSV's direction changes where the SVG rings its cusps."""
    a = solved
    a.open_example("parallel_parking_reeds_shepp")
    a.command("run")
    a.wait("p.mode === 'done' && p.solved", timeout=60_000)
    name, body = export(a, "exportSvg")
    assert name == "parallel_parking_reeds_shepp-rrt-connect-seed1.svg"
    path = ElementTree.fromstring(body).find(f".//{SVG}g[@id='path']")
    assert path is not None
    dashed = [p for p in path.findall(f"{SVG}path") if p.get("stroke-dasharray")]
    assert len(dashed) == 1 and dashed[0].get("d", "").startswith("M")
    rings = [(float(c.get("cx", "nan")), float(c.get("cy", "nan")))
             for c in path.findall(f"{SVG}circle")]
    _, text = export(a, "exportCsv")
    rows = list(csv.DictReader(io.StringIO(text.decode())))
    assert {r["direction"] for r in rows} == {"1", "-1"}
    moving = [r for r in rows if r["kind"] != "T"]  # a turn on the spot has no direction
    cusps = [(float(p["x"]), float(p["y"])) for p, q in zip(moving, moving[1:], strict=False)
             if p["direction"] != q["direction"]]
    assert len(cusps) == len(rings) >= 1  # cusps where two local paths meet are ringed too
    for c, r in zip(cusps, rings, strict=True):  # the last row before the change is the cusp
        assert math.dist(c, r) < 1e-3
