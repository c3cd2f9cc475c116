#!/usr/bin/env python3
"""Checks the built documentation in a real browser (headless Chromium), the way a reader sees it.

For every HTML page of HTML_DIR:
  - every internal link (href) points to a file that exists, and its #anchor to an id or name on
    that page; every image (img src, and SVG or PNG objects) exists on disk;
  - Chromium loads the page and runs its scripts, MathJax included (a copy of the page, next to it,
    with a script added that reports, once MathJax is done, every image's size as loaded and its
    place on the page, and MathJax's errors; --dump-dom prints it): every image loaded (its natural
    width is not 0), no MathJax error, the text shown holds no raw formula ("\\f$", "\\f[", "\\(",
    "\\[" left unrendered), and on pages with formulas MathJax rendered them;
and the first page (index.html) shows its teaser: the first image of its text loaded, and
its top within the first 900 px of the page, and a screenshot of the top of the page is not blank.

Prints one line per page and a summary; exits non-zero on any problem.
Usage: check_pages_in_browser.py HTML_DIR [CHROMIUM]   (CHROMIUM default: chromium)
"""
import concurrent.futures
import html
import html.parser
import json
import os
import re
import struct
import subprocess
import sys
import tempfile
import zlib
from urllib.parse import unquote, urlsplit


class Page(html.parser.HTMLParser):
    """The links, images and anchors of a page, and its visible text (outside script and style)."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.links, self.images, self.anchors, self.text = [], [], set(), []
        self.hidden = 0

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        for key in ("id", "name"):
            if a.get(key):
                self.anchors.add(a[key])
        if tag == "a" and a.get("href"):
            self.links.append(a["href"])
        if tag == "img" and a.get("src"):
            self.images.append(a["src"])
        if tag == "object" and a.get("data"):
            self.images.append(a["data"])
        if tag in ("script", "style"):
            self.hidden += 1

    def handle_endtag(self, tag):
        if tag in ("script", "style") and self.hidden:
            self.hidden -= 1

    def handle_data(self, data):
        if not self.hidden:
            self.text.append(data)


def parse(text):
    page = Page()
    page.feed(text)
    return page


def internal(url):
    parts = urlsplit(url)
    return not parts.scheme and not parts.netloc and not url.startswith("javascript:")


def png_colours(png):
    """The set of RGB colours of a PNG (8-bit RGB or RGBA, as Chromium writes), decoded by hand."""
    assert png[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, data, width, channels = 8, b"", 0, 4
    while pos < len(png):
        length, kind = struct.unpack(">I4s", png[pos:pos + 8])
        chunk = png[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width = struct.unpack(">I", chunk[:4])[0]
            channels = {6: 4, 2: 3}[chunk[9]]
        elif kind == b"IDAT":
            data += chunk
        pos += 12 + length
    raw, stride = zlib.decompress(data), channels * width
    previous, colours = bytearray(stride), set()
    for row in range(len(raw) // (stride + 1)):
        kind = raw[row * (stride + 1)]
        line = bytearray(raw[row * (stride + 1) + 1:(row + 1) * (stride + 1)])
        for i in range(stride):  # undo the row filter (PNG specification, section 9)
            left = line[i - channels] if i >= channels else 0
            up, corner = previous[i], previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
        for i in range(0, stride, channels * 7):  # every 7th pixel is enough
            colours.add(tuple(line[i:i + 3]))
        previous = line
    return colours


def browser(chromium, *arguments):
    command = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
               "--allow-file-access-from-files", "--virtual-time-budget=15000"] + list(arguments)
    return subprocess.run(command, capture_output=True, timeout=120)


RAW_TEX = re.compile(r"\\f\$|\\f\[|\\f\]|\\\(|\\\)|\\\[|\\\]")


# Reports, once the page and MathJax are done, what the reader's browser shows.
PROBE = """<script>
window.addEventListener("load", function() {
  function report() {
    var images = Array.prototype.map.call(document.images, function(i) {
      return { src: i.getAttribute("src"), width: i.naturalWidth,
               top: Math.round(i.getBoundingClientRect().top + window.scrollY),
               content: i.closest(".contents") != null };
    });
    var out = document.createElement("pre");
    out.id = "browser-check";
    out.textContent = JSON.stringify({ images: images,
                                       errors: document.querySelectorAll(".MathJax_Error, merror").length,
                                       rendered: document.querySelectorAll(".MathJax_SVG").length });
    document.body.appendChild(out);
  }
  if(window.MathJax && MathJax.Hub) MathJax.Hub.Queue(report); else report();
});
</script>
"""


def load_in_browser(html_dir, name, chromium):
    """What the browser showed of page `name`: (its dumped DOM, the probe's report), or (None, why)."""
    source = open(os.path.join(html_dir, name), encoding="utf-8", errors="replace").read()
    copy = os.path.join(html_dir, ".browser_check_" + name)
    with open(copy, "w", encoding="utf-8") as out:
        out.write(source.replace("</body>", PROBE + "</body>", 1))
    try:
        run = browser(chromium, "--dump-dom", "file://" + os.path.abspath(copy))
    finally:
        os.remove(copy)
    dom = run.stdout.decode("utf-8", "replace")
    found = re.search(r'<pre id="browser-check">(.*?)</pre>', dom, re.S)
    if run.returncode != 0 or not found:
        return None, "Chromium did not load the page, or its scripts did not finish (exit %d)" % run.returncode
    report = json.loads(html.unescape(found.group(1)))
    return dom[:found.start()], report


def check_page(html_dir, name, chromium):
    problems = []
    path = os.path.join(html_dir, name)
    source = parse(open(path, encoding="utf-8", errors="replace").read())
    for url in source.links + source.images:
        if not internal(url):
            continue
        parts = urlsplit(url)
        target = os.path.normpath(os.path.join(html_dir, unquote(parts.path))) if parts.path else path
        if not os.path.isfile(target):
            problems.append("broken link or image: " + url)
            continue
        if parts.fragment and target.endswith(".html"):
            anchors = parse(open(target, encoding="utf-8", errors="replace").read()).anchors
            if unquote(parts.fragment) not in anchors:
                problems.append("missing anchor: " + url)
    dom, report = load_in_browser(html_dir, name, chromium)
    if dom is None:
        return problems + [report], None
    for image in report["images"]:
        if image["width"] == 0:
            problems.append("image not shown: " + str(image["src"]))
    if report["errors"]:
        problems.append("MathJax reports %d errors" % report["errors"])
    raw = RAW_TEX.findall(" ".join(parse(dom).text))
    if raw:
        problems.append("raw formula text shown: %s" % " ".join(sorted(set(raw))))
    # Doxygen writes a formula for MathJax as \\( ... \\) or \\[ ... \\] in the page's text.
    if RAW_TEX.search(" ".join(source.text)) and report["rendered"] == 0:
        problems.append("formulas not rendered by MathJax")
    return problems, report


def check_teaser(html_dir, chromium, report):
    problems = []
    figures = [i for i in report["images"] if i["content"]] if report else []
    if not figures:
        return ["index.html: no teaser image"]
    teaser = figures[0]
    if teaser["width"] == 0 or teaser["top"] > 900:
        problems.append("index.html: the teaser %s is not shown at the top (width %d px, top at %d px)"
                        % (teaser["src"], teaser["width"], teaser["top"]))
    index = os.path.join(html_dir, "index.html")
    with tempfile.TemporaryDirectory() as folder:
        shot = os.path.join(folder, "index.png")
        run = browser(chromium, "--window-size=1280,1200", "--screenshot=" + shot, "file://" + os.path.abspath(index))
        if run.returncode != 0 or not os.path.isfile(shot):
            return problems + ["index.html: Chromium made no screenshot"]
        colours = png_colours(open(shot, "rb").read())
    coloured = {c for c in colours if max(c) - min(c) > 40}
    if len(colours) < 8:
        problems.append("index.html: the screenshot is blank (%d colours)" % len(colours))
    print("index.html: the teaser %s (%d px wide) at %d px from the top; a 1280 x 1200 px screenshot shows %d "
          "colours, %d of them not grey" % (teaser["src"], teaser["width"], teaser["top"], len(colours), len(coloured)))
    return problems


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    html_dir = sys.argv[1]
    chromium = sys.argv[2] if len(sys.argv) > 2 else "chromium"
    pages = sorted(name for name in os.listdir(html_dir) if name.endswith(".html"))
    failures = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(lambda name: (name, check_page(html_dir, name, chromium)), pages))
    formulas, index_report = 0, None
    for name, (problems, report) in results:
        formulas += report["rendered"] if report else 0
        if name == "index.html":
            index_report = report
        for problem in problems:
            print("%s: %s" % (name, problem))
        failures += len(problems)
    teaser = check_teaser(html_dir, chromium, index_report)
    for problem in teaser:
        print(problem)
    failures += len(teaser)
    print("%d pages loaded in Chromium, %d rendered formula elements, %d problems" % (len(pages), formulas, failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
