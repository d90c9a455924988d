#!/usr/bin/env python3
"""Loads pages of `mvdc view` in one start of headless Chromium and holds each against its run.

    check_view.py WORK_DIR NAME=PAGE.html=RUN_DIR [NAME=PAGE.html=RUN_DIR ...]

The pages are the frames of one page (WORK_DIR/pages.html, 960 x 540 each, one above the other),
which copies each frame's self-check into its own DOM once loaded; Chromium dumps that DOM and
takes one screenshot (--dump-dom and --screenshot in the same start). Per page:
(a) The self-check (#mvdc-selfcheck, docs/viewer.md): one entry per case with a trace, frames =
    the trace's rows, and at least three samples per case whose drawn tool position equals the
    trace's world tool columns (ee_world.* with a rotated task frame, else ee.*) at that row to
    1e-9 m, at the row's time; for a URDF arm every drawn link frame of the chain at the position
    the mvdc command's forward kinematics of that row's q gives (the page's data, urdf.fk) to 1e-9 m;
    for a disc tool the drawn pad's axis along the tool frame's z of the row's orientation.* to 1e-9.
(b) Its part of the screenshot is not blank and shows the arm: enough pixels of the arm's hue.
WORK_DIR/NAME.png is that part. Exit status 0 when everything holds; every failure is printed.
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

WIDTH, HEIGHT = 960, 540  # px per page
TOLERANCE = 1e-9          # m


def is_arm(p):
    """The arm's orange (ARM_COLOR 0xe07b00 of viewer/src/main.js) lit or in shade; not the cases' colours."""
    r, g, b = p
    return r >= 120 and r - g >= 50 and g - b >= 40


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


def write_png(path, rows):
    """An 8-bit RGB PNG of rows of RGB tuples."""
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    raw = b"".join(b"\x00" + bytes(v for p in line for v in p) for line in rows)
    header = struct.pack(">IIBBBBB", len(rows[0]), len(rows), 8, 2, 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 9)) +
                chunk(b"IEND", b""))


def trace_rows(path):
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        return header, [[float(v) for v in row] for row in reader if row]


def page_data(page):
    """The run's data the mvdc command embedded in the page (<script id="mvdc-data">)."""
    with open(page, encoding="utf-8") as f:
        text = f.read()
    match = re.search(r'<script id="mvdc-data" type="application/json">(.*?)</script>', text, re.S)
    return json.loads(match.group(1))


def check_page(page, run_dir, check):
    failures = []
    cases = sorted(d for d in os.listdir(run_dir) if os.path.isfile(os.path.join(run_dir, d, "trace.csv")))
    if check["cases"] != len(cases):
        failures.append(f"cases: the page has {check['cases']}, the run {len(cases)} ({', '.join(cases)})")
    fk = {c["name"]: {f["row"]: f["links"] for f in c["urdf"]["fk"]} for c in page_data(page)["cases"] if c["urdf"]}
    samples = {}
    for s in check["samples"]:
        samples.setdefault(s["case"], []).append(s)
    links_checked = discs_checked = 0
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
            if "disc_axis" in s:
                q = [row[header.index(f"orientation.{c}")] for c in "wxyz"]
                w, x, y, z = q
                axis = [2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)]  # R(q) e_z
                discs_checked += 1
                if not all(abs(s["disc_axis"][k] - axis[k]) <= TOLERANCE for k in range(3)):
                    failures.append(f"{name}: t = {s['t']}: the pad's axis is drawn along {s['disc_axis']}, "
                                    f"the tool frame's z is {axis}")
            if name not in fk:
                continue
            expected_links = fk[name].get(s["row"])
            drawn = s.get("links", {})
            if not expected_links or sorted(drawn) != sorted(expected_links):
                failures.append(f"{name}: row {s['row']}: links drawn {sorted(drawn)}, "
                                f"forward kinematics of {sorted(expected_links or {})}")
                continue
            for link, p in expected_links.items():
                links_checked += 1
                if not all(abs(drawn[link][k] - p[k]) <= TOLERANCE for k in range(3)):
                    failures.append(f"{name}: row {s['row']}: {link} drawn at {drawn[link]}, "
                                    f"forward kinematics of q puts it at {p}")
    for c in page_data(page)["cases"]:
        if c.get("tool_disc", 0) > 0 and not any("disc_axis" in s for s in samples.get(c["name"], [])):
            failures.append(f"{c['name']}: a disc tool, and no sample gives the drawn pad's axis")
    order = list(dict.fromkeys(s["case"] for s in check["samples"]))  # the page's case order
    frames = dict(zip(order, check["frames"]))
    for name in order:
        _, rows = trace_rows(os.path.join(run_dir, name, "trace.csv"))
        if frames.get(name) != len(rows):
            failures.append(f"{name}: {frames[name]} frames on the page, {len(rows)} rows in the trace")
    print(f"{page}: {check['cases']} cases, frames {check['frames']}, {len(check['samples'])} samples, "
          f"{links_checked} link frames checked, {discs_checked} disc axes")
    return failures


def check_pixels(name, pixels, png):
    failures = []
    write_png(png, pixels)
    colours = set()
    arm = 0
    for line in pixels[::2]:
        for p in line[::2]:
            colours.add(p)
            arm += is_arm(p)
    print(f"{name}: screenshot {len(pixels[0])}x{len(pixels)}: {len(colours)} colours, "
          f"{arm} arm pixels (every 4th pixel)")
    if len(colours) < 50:
        failures.append(f"the screenshot looks blank: {len(colours)} colours")
    if arm < 100:
        failures.append(f"the screenshot shows no arm: {arm} pixels of its colour (every 4th pixel)")
    return failures


def main():
    work = os.path.abspath(sys.argv[1])
    pages = [arg.split("=") for arg in sys.argv[2:]]
    frames = "".join(f'<iframe src="file://{html.escape(os.path.abspath(page))}" width="{WIDTH}" height="{HEIGHT}"'
                     f' style="border:0;display:block"></iframe>' for _, page, _ in pages)
    with open(os.path.join(work, "pages.html"), "w", encoding="utf-8") as f:
        f.write('<!doctype html><html><body style="margin:0">' + frames + """
<script>
window.addEventListener('load', () => {
  document.querySelectorAll('iframe').forEach((frame, i) => {
    const check = frame.contentDocument.getElementById('mvdc-selfcheck');
    const out = document.createElement('pre');
    out.id = `selfcheck-${i}`;
    out.textContent = check ? check.textContent : '';
    document.body.append(out);
  });
});
</script></body></html>""")
    screenshot = os.path.join(work, "pages.png")
    command = ["chromium", "--headless", "--no-sandbox", "--disable-dev-shm-usage", "--hide-scrollbars",
               "--allow-file-access-from-files", f"--window-size={WIDTH},{HEIGHT * len(pages)}", "--dump-dom",
               f"--screenshot={screenshot}", "file://" + os.path.join(work, "pages.html")]
    browser = subprocess.run(command, capture_output=True, text=True, timeout=300)
    shot = read_png(screenshot) if os.path.isfile(screenshot) else None
    status = 0
    for i, (name, page, run_dir) in enumerate(pages):
        failures = []
        match = re.search(rf'<pre id="selfcheck-{i}">(.*?)</pre>', browser.stdout, re.S)
        if not match or not match.group(1):
            failures.append(f"no #mvdc-selfcheck in the loaded page; chromium said:\n{browser.stderr[-2000:]}")
        else:
            failures += check_page(page, run_dir, json.loads(html.unescape(match.group(1))))
        if shot is None:
            failures.append(f"no screenshot: {browser.stderr[-1000:]}")
        else:
            failures += check_pixels(name, shot[2][i * HEIGHT:(i + 1) * HEIGHT], os.path.join(work, f"{name}.png"))
        for f in failures:
            print(f"{page}: FAILED: {f}")
        status |= 1 if failures else 0
    return status


if __name__ == "__main__":
    sys.exit(main())
