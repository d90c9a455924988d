#!/usr/bin/env python3
"""Loads a page of `mvdc view` in headless Chromium and holds it against the run it shows.

    check_view.py PAGE.html RUN_DIR SCREENSHOT.png [--cases N]

(a) The page's self-check (#mvdc-selfcheck, docs/viewer.md): one entry per case with a trace,
    frames = the trace's rows, and at least three samples per case whose drawn tool position equals
    the trace's world tool columns (ee_world.* with a rotated task frame, else ee.*) at that row to
    1e-9 m, at the row's time.
(b) A screenshot is not blank and shows the arm: enough pixels of the arm's colour.
Exit status 0 when both hold; every failure is printed.
"""
import csv
import html
import json
import os
import re
import struct
import subprocess
import sys
import zlib

ARM_RGB = (0xE0, 0x7B, 0x00)  # ARM_COLOR of viewer/src/main.js (an unlit material)
TOLERANCE = 1e-9              # m


def chromium(*args):
    command = ["chromium", "--headless", "--no-sandbox", "--disable-dev-shm-usage", "--hide-scrollbars",
               "--window-size=960,540", *args]
    return subprocess.run(command, capture_output=True, text=True, timeout=120)


def read_png(path):
    """(width, height, rows of RGB tuples) of an 8-bit RGB or RGBA PNG, non-interlaced."""
    with open(path, "rb") as f:
        data = f.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: not a PNG"
    pos, idat = 8, b""
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, color, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and color in (2, 6) and interlace == 0, f"{path}: PNG kind {depth}/{color}/{interlace}"
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    channels = 3 if color == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        filt = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
            if filt == 1:
                line[i] = (line[i] + a) & 0xFF
            elif filt == 2:
                line[i] = (line[i] + b) & 0xFF
            elif filt == 3:
                line[i] = (line[i] + (a + b) // 2) & 0xFF
            elif filt == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 0xFF
        rows.append([tuple(line[x * channels:x * channels + 3]) for x in range(width)])
        previous = line
    return width, height, rows


def trace_rows(path):
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        return header, [[float(v) for v in row] for row in reader if row]


def main():
    page, run_dir, screenshot = sys.argv[1:4]
    failures = []
    url = "file://" + os.path.abspath(page)
    dom = chromium("--dump-dom", url)
    match = re.search(r'<pre id="mvdc-selfcheck"[^>]*>(.*?)</pre>', dom.stdout, re.S)
    if not match:
        print(f"{page}: no #mvdc-selfcheck in the loaded page; chromium said:\n{dom.stderr[-2000:]}")
        return 1
    check = json.loads(html.unescape(match.group(1)))
    cases = sorted(d for d in os.listdir(run_dir) if os.path.isfile(os.path.join(run_dir, d, "trace.csv")))
    if check["cases"] != len(cases):
        failures.append(f"cases: the page has {check['cases']}, the run {len(cases)} ({', '.join(cases)})")
    samples = {}
    for s in check["samples"]:
        samples.setdefault(s["case"], []).append(s)
    for name in sorted(samples):
        header, rows = trace_rows(os.path.join(run_dir, name, "trace.csv"))
        prefix = "ee_world" if "ee_world.x" in header or "ee_world.z" in header else "ee"
        if len(samples[name]) < 3:
            failures.append(f"{name}: {len(samples[name])} samples, expected at least 3")
        for s in samples[name]:
            row = rows[s["row"]]
            if row[0] != s["t"]:
                failures.append(f"{name}: row {s['row']}: t = {s['t']} on the page, {row[0]} in the trace")
            for w, axis in enumerate("xyz"):
                column = f"{prefix}.{axis}"
                if column not in header:
                    continue
                expected = row[header.index(column)]
                if not abs(s["tool"][w] - expected) <= TOLERANCE:
                    failures.append(f"{name}: t = {s['t']}: the tool is drawn at {axis} = {s['tool'][w]!r}, "
                                    f"the trace has {column} = {expected!r}")
    order = list(dict.fromkeys(s["case"] for s in check["samples"]))  # the page's case order
    frames = dict(zip(order, check["frames"]))
    for name in order:
        _, rows = trace_rows(os.path.join(run_dir, name, "trace.csv"))
        if frames.get(name) != len(rows):
            failures.append(f"{name}: {frames[name]} frames on the page, {len(rows)} rows in the trace")
    shot = chromium(f"--screenshot={os.path.abspath(screenshot)}", url)
    if shot.returncode != 0 or not os.path.isfile(screenshot):
        failures.append(f"no screenshot: {shot.stderr[-1000:]}")
    else:
        width, height, pixels = read_png(screenshot)
        colours = set()
        arm = 0
        for line in pixels[::2]:
            for p in line[::2]:
                colours.add(p)
                if all(abs(p[i] - ARM_RGB[i]) <= 24 for i in range(3)):
                    arm += 1
        print(f"{page}: screenshot {width}x{height}: {len(colours)} colours, {arm} arm pixels (every 4th pixel)")
        if len(colours) < 50:
            failures.append(f"the screenshot looks blank: {len(colours)} colours")
        if arm < 100:
            failures.append(f"the screenshot shows no arm: {arm} pixels of its colour (every 4th pixel)")
    print(f"{page}: {check['cases']} cases, frames {check['frames']}, {len(check['samples'])} samples checked")
    for f in failures:
        print(f"{page}: FAILED: {f}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
