#!/usr/bin/env bash
# The audit HTML report drawn by a real browser (headless Chromium): the plots
# are laid out with their marks, and the pixels of every plot are not blank.
# Usage: audit_html_chromium_test.sh AUDIT_RENDER_TOOL REPORT.json
# Exit 77 (ctest SKIP) when chromium or python3 is missing.
#
# 1. audit_render_tool renders REPORT.json to report.html and report.md.
# 2. --dump-dom of a copy of report.html with a probe script appended (the
#    report itself has no script): after layout the probe records, per
#    svg.plot, its page rectangle, its number of marks, how many of them lie
#    inside it with a painted fill, and the centre of each mark with an area.
#    Checked against the JSON and the HTML text.
# 3. --screenshot of the unmodified report.html at the page's full height (same
#    width, so the same layout); python3 (zlib + struct only) decodes the PNG
#    and checks each plot's rectangle for non-white pixels (axes, labels) and
#    the pixel at each mark's centre for the mark's colour: a plot whose marks
#    were not painted has white (or grey axis) pixels there.
set -euo pipefail
tool="$1"
json="$2"
chromium_bin="$(command -v chromium || command -v chromium-browser || true)"
if [ -z "$chromium_bin" ]; then echo "chromium not installed: skipped"; exit 77; fi
command -v python3 >/dev/null || { echo "python3 not installed: skipped"; exit 77; }

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$tool" "$json" "$work/report.html" "$work/report.md"

width=1200
# --no-sandbox: Chromium's sandbox refuses to run as root (containers, CI);
# a private profile and HOME keep runs independent of each other and of any
# user profile; the rest silences what headless does not need.
browser() {
  HOME="$work" timeout 60 "$chromium_bin" --headless --no-sandbox --disable-gpu --disable-dev-shm-usage \
    --user-data-dir="$work/profile" --no-first-run --disable-extensions --hide-scrollbars \
    --force-device-scale-factor=1 --force-color-profile=srgb "$@" 2>>"$work/chromium.log"
}

python3 - "$work" <<'EOF'
import sys
work = sys.argv[1]
html = open(f"{work}/report.html", encoding="utf-8").read()
probe = """<script>
(function () {
  var out = {height: Math.ceil(document.documentElement.scrollHeight), plots: []};
  document.querySelectorAll('svg.plot').forEach(function (svg) {
    var r = svg.getBoundingClientRect(), inside = 0, painted = 0, centers = [];
    var marks = svg.querySelectorAll('.mark');
    marks.forEach(function (m) {
      var b = m.getBoundingClientRect(), cx = b.left + b.width / 2, cy = b.top + b.height / 2;
      if (cx >= r.left && cx <= r.right && cy >= r.top && cy <= r.bottom) inside++;
      if (b.width > 1 && b.height > 1) centers.push([cx + window.scrollX, cy + window.scrollY]);
      var f = getComputedStyle(m).fill;
      if (f && f !== 'none' && f !== 'rgb(0, 0, 0)') painted++;
    });
    out.plots.push({library: svg.dataset.library, operation: svg.dataset.operation, kind: svg.dataset.kind,
                    x: r.left + window.scrollX, y: r.top + window.scrollY, w: r.width, h: r.height,
                    marks: marks.length, inside: inside, painted: painted, centers: centers});
  });
  document.documentElement.setAttribute('data-probe', JSON.stringify(out));
})();
</script>
"""
assert html.count("</body>") == 1
open(f"{work}/probe.html", "w", encoding="utf-8").write(html.replace("</body>", probe + "</body>"))
EOF

browser --window-size=$width,1000 --dump-dom "file://$work/probe.html" >"$work/dom.html" || {
  echo "FAIL: chromium --dump-dom failed"; cat "$work/chromium.log"; exit 1; }
height="$(python3 - "$work" <<'EOF'
import sys, re, json, html
dom = open(f"{sys.argv[1]}/dom.html", encoding="utf-8").read()
m = re.search(r'data-probe="([^"]*)"', dom)
if not m:
    sys.exit("FAIL: the probe did not run (no data-probe in the dumped DOM)")
probe = json.loads(html.unescape(m.group(1)))
json.dump(probe, open(f"{sys.argv[1]}/probe.json", "w"))
print(min(probe["height"], 16000))
EOF
)"

browser --window-size=$width,"$height" --screenshot="$work/shot.png" "file://$work/report.html" >/dev/null || {
  echo "FAIL: chromium --screenshot failed"; cat "$work/chromium.log"; exit 1; }

python3 - "$work" "$json" <<'EOF'
import sys, re, json, zlib, struct
work, report_path = sys.argv[1], sys.argv[2]
report = json.load(open(report_path))
probe = json.load(open(f"{work}/probe.json"))
text = open(f"{work}/report.html", encoding="utf-8").read()
failures = []
def check(ok, what):
    if not ok:
        failures.append(what)

# What the JSON implies: two angle panels per operation with samples, one
# histogram per operation with counts.
expected = {}
for lib in report["libraries"]:
    for op in lib["operations"]:
        key = (lib["name"], op["operation"])
        if op.get("samples"):
            expected[key + ("angle-near-0",)] = None
            expected[key + ("angle-near-pi",)] = None
        if op.get("histogram", {}).get("counts"):
            expected[key + ("histogram",)] = len(op["histogram"]["counts"])
plots = probe["plots"]
check(len(plots) == len(expected), f"{len(plots)} plots laid out, the JSON implies {len(expected)}")
# Marks per plot in the file's text, to compare with what the browser parsed.
text_marks = [svg.count('class="mark"') for svg in re.findall(r'<svg class="plot".*?</svg>', text, re.S)]
check(len(text_marks) == len(plots), "plots in the DOM differ from plots in the file")
for i, p in enumerate(plots):
    key = (p["library"], p["operation"], p["kind"])
    name = "/".join(key)
    check(key in expected, f"{name}: a plot the JSON does not imply")
    if expected.get(key) is not None:
        check(p["marks"] == expected[key], f"{name}: {p['marks']} bars, {expected[key]} counts")
    if i < len(text_marks):
        check(p["marks"] == text_marks[i], f"{name}: {p['marks']} marks in the DOM, {text_marks[i]} in the file")
    check(p["w"] >= 300 and p["h"] >= 200, f"{name}: laid out at {p['w']}x{p['h']}")
    check(p["inside"] == p["marks"], f"{name}: {p['marks'] - p['inside']} marks outside the plot")
    check(p["painted"] == p["marks"], f"{name}: {p['marks'] - p['painted']} marks without a fill colour")

# The screenshot: decode the PNG (8-bit RGB or RGBA, not interlaced).
data = open(f"{work}/shot.png", "rb").read()
check(data[:8] == b"\x89PNG\r\n\x1a\n", "screenshot is not a PNG")
pos, idat = 8, []
while pos < len(data):
    n, kind = struct.unpack(">I4s", data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + n]
    pos += 12 + n
    if kind == b"IHDR":
        w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
    elif kind == b"IDAT":
        idat.append(body)
if depth != 8 or ctype not in (2, 6) or interlace:
    sys.exit(f"FAIL: unexpected PNG layout depth {depth} colour type {ctype} interlace {interlace}")
bpp = 3 if ctype == 2 else 4
stride = w * bpp
raw = zlib.decompress(b"".join(idat))
LO = int.from_bytes(b"\x7f" * stride, "big")
HI = int.from_bytes(b"\x80" * stride, "big")
def add_bytes(a, b):
    # Byte-wise a + b mod 256 on whole rows at once (SWAR on Python integers).
    x, y = int.from_bytes(a, "big"), int.from_bytes(b, "big")
    return (((x & LO) + (y & LO)) ^ ((x ^ y) & HI)).to_bytes(stride, "big")
rows, prev = [], bytes(stride)
for r in range(h):
    f, line = raw[r * (stride + 1)], raw[r * (stride + 1) + 1:(r + 1) * (stride + 1)]
    if f == 0:
        cur = line
    elif f == 2:
        cur = add_bytes(line, prev)
    else:
        cur = bytearray(line)
        for i in range(stride):
            a = cur[i - bpp] if i >= bpp else 0
            b = prev[i]
            if f == 1:
                cur[i] = (cur[i] + a) & 255
            elif f == 3:
                cur[i] = (cur[i] + ((a + b) >> 1)) & 255
            else:
                c = prev[i - bpp] if i >= bpp else 0
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                cur[i] = (cur[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        cur = bytes(cur)
    rows.append(cur)
    prev = cur
check(w == 1200 and h == probe["height"] or h == 16000, f"screenshot {w}x{h}, page {probe['height']}")

def pixels(p):
    """Non-white and coloured (saturated: blue marks and bars, red over-budget) pixels in a plot."""
    x0, y0 = int(p["x"]) + 2, int(p["y"]) + 2
    x1, y1 = min(int(p["x"] + p["w"]) - 2, w), min(int(p["y"] + p["h"]) - 2, h)
    dark = coloured = 0
    for y in range(y0, y1):
        row = rows[y]
        for x in range(x0, x1):
            r, g, b = row[x * bpp], row[x * bpp + 1], row[x * bpp + 2]
            if min(r, g, b) < 200:
                dark += 1
            if max(r, g, b) - min(r, g, b) > 90:
                coloured += 1
    return dark, coloured

blank_above = pixels({"x": 0, "y": 0, "w": w, "h": 8})
for p in plots:
    name = f"{p['library']}/{p['operation']}/{p['kind']}"
    if p["y"] + p["h"] > h:
        check(False, f"{name}: below the screenshot (the page is taller than {h} px)")
        continue
    dark, coloured = pixels(p)
    area = p["w"] * p["h"]
    # Axes, ticks and labels alone darken well over 1% of a plot.
    check(dark > 0.01 * area, f"{name}: only {dark} non-white pixels: not drawn")
    # The marks' own pixels carry their colour (blue, red, dark red, purple);
    # a few may sit under another plot element, none should be white or grey.
    hit = 0
    for cx, cy in p["centers"]:
        x, y = int(cx), int(cy)
        if 0 <= x < w and 0 <= y < h:
            r, g, b = rows[y][x * bpp:x * bpp + 3]
            hit += max(r, g, b) - min(r, g, b) > 60
    check(hit >= 0.9 * len(p["centers"]), f"{name}: {hit} of {len(p['centers'])} mark centres coloured")
    check(len(p["centers"]) > 0, f"{name}: no mark with an area")
    print(f"{name}: {p['marks']} marks, {hit} of {len(p['centers'])} centres coloured, {dark} non-white pixels")
check(blank_above == (0, 0), "the page's top margin is not white: the decoder is wrong")

if failures:
    print("FAIL:\n  " + "\n  ".join(failures))
    sys.exit(1)
print(f"ok: {len(plots)} plots drawn, screenshot {w}x{h}")
EOF
