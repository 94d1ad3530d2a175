#!/usr/bin/python3
"""`formbench report` in a real browser (CTest 'report_browser'): headless Chromium (Debian's
chromium-headless-shell, or chromium; scripts/setup.sh installs it) loads the page of a copy of
results/paper from disk, driven through the DevTools protocol over a pipe (--remote-debugging-pipe:
only the Python standard library). If Chromium cannot start, the test fails and says why.

- the page is self-contained: no src or href outside data: and #anchors, and the browser makes no
  request but the page itself (the page's Content-Security-Policy would refuse any other);
- no console error, exception or CSP report while it loads;
- a second run writes the same bytes;
- the DOM holds every row of tables.csv, each column the same text the file has; Table 1's and
  Table 2's cells the same relative costs to two decimals, the paper's values those of
  configs/claims/paper_tables.yaml, each row's best marked; the claims those of claims.json
  (written by `formbench claims` on the same folder);
- the same cells are in the HTML file as written, so the page reads in full without JavaScript,
  and with scripts disabled the browser shows them too (and no header becomes a sort control);
- a click on a header sorts its column (rows reorder, ascending, then descending on a second click);
- the first screen (1280 x 900) holds the verdict of claim (a): its row ends above the fold;
- a screenshot is non-blank (the PNG decoded with zlib: enough non-white pixels, some of them the
  verdicts' red or green);
- with --baseline, the rows marked moved are exactly those `formbench compare` prints;
- a folder that is not the paper's experiment (a smoke run: one environment) gets no paper value
  per claim and says why; bad input exits 2 (missing folder, a damaged record, a damaged figure),
  an unwritable page exits 4, and neither leaves a page behind.
Usage: report_browser_test.py --formbench BIN --source REPO [--chromium BIN] [--screenshot FILE] [--keep]
(--screenshot FILE also saves the first screen: docs/report.png is made so).
"""

import base64
import csv
import fcntl
import html.parser
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib

import yaml

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from test_common import arguments, check, exit_code, remove_unless_failed, run  # noqa: E402

WIDTH, HEIGHT = 1280, 900


# ---- the page as a file, without a browser

class PageParser(html.parser.HTMLParser):
    """Every src/href, and the text of each element carrying data-col, data-cell or data-paper."""

    def __init__(self):
        super().__init__()
        self.links, self.cells, self.stack, self.scripts_with_src = [], {}, [], 0

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        for name in ("src", "href"):
            if name in a:
                self.links.append(a[name])
        if tag == "script" and "src" in a:
            self.scripts_with_src += 1
        if tag == "link":
            self.links.append(a.get("href", "<link>"))
        key = None
        if tag == "tr" and "data-row" in a:
            self.row = a["data-row"]
        if tag == "td" and "data-col" in a:
            key = ("col", self.row, a["data-col"])
        if tag == "td" and "data-cell" in a:
            key = ("cell", a["data-cell"])
        if tag == "td" and "data-paper" in a:
            key = ("paper", a["data-paper"])
        if tag == "span" and a.get("class") == "v" and self.stack and self.stack[-1][0] is not None:
            key = ("v",) + self.stack[-1][0]
        self.stack.append((key, tag))
        if key:
            self.cells[key] = ""

    def handle_endtag(self, tag):
        while self.stack:
            key, t = self.stack.pop()
            if t == tag:
                break

    def handle_data(self, data):
        for key, _ in self.stack:
            if key:
                self.cells[key] += data


def check_static(page, tables_csv):
    with open(page, encoding="utf-8") as f:
        text = f.read()
    p = PageParser()
    p.feed(text)
    external = [l for l in p.links if not (l.startswith("data:") or l.startswith("#"))]
    check(not external, f"{page}: links outside the page: {external[:5]}")
    check(p.scripts_with_src == 0, f"{page}: a <script src=...>")
    check(not re.search(r"url\(\s*['\"]?(https?:|//)", text), f"{page}: CSS loads a url()")
    check(not re.search(r"https?://(?!www\.w3\.org/2000/svg)", text), f"{page}: names a network address")
    with open(tables_csv, newline="") as f:
        rows = list(csv.DictReader(f))
    missing = [(r["true_cost"], r["environment"], r["method"], c) for r in rows for c in r
               if p.cells.get(("col", f"{r['true_cost']},{r['environment']},{r['method']}", c)) != r[c]]
    check(not missing, f"{page} as written: {len(missing)} cells of tables.csv missing or different, e.g. {missing[:3]}")
    return text


# ---- the DevTools protocol over a pipe

class Chromium:
    """One headless Chromium; commands on fd 3, replies and events on fd 4, NUL-separated JSON."""

    def __init__(self, binary, profile):
        to_browser_r, self.to_browser = os.pipe()
        self.from_browser, from_browser_w = os.pipe()

        def wire():
            # In the child, before it closes every fd but pass_fds: our pipe ends onto 3 and 4,
            # by way of fds above both so that neither dup2 overwrites the other's source.
            high_r = fcntl.fcntl(to_browser_r, fcntl.F_DUPFD, 10)
            high_w = fcntl.fcntl(from_browser_w, fcntl.F_DUPFD, 10)
            os.dup2(high_r, 3)
            os.dup2(high_w, 4)

        # --no-sandbox: the sandbox cannot start as root (CI runs as root); the page is our own.
        self.proc = subprocess.Popen(
            [binary, "--headless", "--no-sandbox", "--remote-debugging-pipe", "--disable-gpu", "--no-first-run",
             "--disable-extensions", "--disable-background-networking", "--user-data-dir=" + profile,
             f"--window-size={WIDTH},{HEIGHT}", "about:blank"],
            pass_fds=(3, 4), preexec_fn=wire, stdout=subprocess.DEVNULL,
            stderr=subprocess.PIPE)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self.buffer, self.next_id, self.events = b"", 0, []

    def _read(self, deadline):
        while b"\0" not in self.buffer:
            if time.monotonic() > deadline:
                raise TimeoutError("no answer from Chromium in time")
            data = os.read(self.from_browser, 1 << 16)
            if not data:
                err = self.proc.stderr.read().decode(errors="replace")[-2000:] if self.proc.stderr else ""
                raise RuntimeError(f"Chromium closed the pipe (exit {self.proc.poll()}): {err}")
            self.buffer += data
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, params=None, session=None, timeout=30):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self.to_browser, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while True:
            m = self._read(deadline)
            if m.get("id") == self.next_id:
                if "error" in m:
                    raise RuntimeError(f"{method}: {m['error']}")
                return m.get("result", {})
            self.events.append(m)

    def wait_event(self, name, session, timeout=30):
        deadline = time.monotonic() + timeout
        while True:
            for k, e in enumerate(self.events):
                if e.get("method") == name and e.get("sessionId") == session:
                    return self.events.pop(k)
            self.events.append(self._read(deadline))

    def close(self):
        try:
            self.call("Browser.close", timeout=10)
        except Exception:  # noqa: BLE001 - closing a browser that is gone already
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()


class Tab:
    def __init__(self, browser, javascript=True):
        self.b = browser
        target = browser.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        self.s = browser.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Page", "Runtime", "Log", "Network"):
            browser.call(domain + ".enable", session=self.s)
        browser.call("Emulation.setDeviceMetricsOverride",
                     {"width": WIDTH, "height": HEIGHT, "deviceScaleFactor": 1, "mobile": False}, session=self.s)
        if not javascript:
            browser.call("Emulation.setScriptExecutionDisabled", {"value": True}, session=self.s)

    def load(self, path):
        url = "file://" + os.path.abspath(path)
        self.b.events.clear()
        self.b.call("Page.navigate", {"url": url}, session=self.s)
        self.b.wait_event("Page.loadEventFired", self.s)
        return url

    def evaluate(self, expression):
        r = self.b.call("Runtime.evaluate", {"expression": expression, "returnByValue": True}, session=self.s)
        if "exceptionDetails" in r:
            raise RuntimeError(f"evaluate: {r['exceptionDetails']}")
        return r["result"].get("value")

    def click(self, selector):
        rect = self.evaluate(f"(function(){{var e=document.querySelector({json.dumps(selector)});"
                             "e.scrollIntoView({block:'center'});var r=e.getBoundingClientRect();"
                             "return [r.left+r.width/2, r.top+r.height/2];})()")
        for kind in ("mousePressed", "mouseReleased"):
            self.b.call("Input.dispatchMouseEvent", {"type": kind, "x": rect[0], "y": rect[1], "button": "left",
                                                     "clickCount": 1}, session=self.s)

    def problems(self, url):
        """Console errors, exceptions, log errors and requests other than the page, since load()."""
        found = []
        for e in self.b.events:
            if e.get("sessionId") != self.s:
                continue
            m, p = e.get("method"), e.get("params", {})
            if m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                found.append(f"console.{p['type']}: {[a.get('value', a.get('description')) for a in p.get('args', [])]}")
            elif m == "Runtime.exceptionThrown":
                found.append(f"exception: {p['exceptionDetails'].get('text')} "
                             f"{p['exceptionDetails'].get('exception', {}).get('description', '')}")
            elif m == "Log.entryAdded" and p["entry"].get("level") == "error":
                found.append(f"log: {p['entry'].get('text')}")
            elif m == "Network.requestWillBeSent" and p["request"]["url"] != url \
                    and not p["request"]["url"].startswith("data:"):
                found.append(f"request: {p['request']['url']}")
        return found


# Everything the checks need from the DOM, in one evaluation.
DOM_SNAPSHOT = r"""(function(){
  function text(e){ return e ? e.textContent.trim() : null; }
  var out = {cols:{}, cells:{}, best:{}, paper:{}, paperBest:{}, claims:{}, sortable:0, moved:[],
             cellCount: document.querySelectorAll('td[data-cell]').length};
  document.querySelectorAll('#cells-table tbody tr').forEach(function(tr){
    var row = {}; tr.querySelectorAll('td[data-col]').forEach(function(td){ row[td.dataset.col] = td.textContent; });
    out.cols[tr.dataset.row] = row; });
  document.querySelectorAll('td[data-cell]').forEach(function(td){
    out.cells[td.dataset.cell] = text(td.querySelector('.v')); out.best[td.dataset.cell] = td.classList.contains('best'); });
  document.querySelectorAll('td[data-paper]').forEach(function(td){
    out.paper[td.dataset.paper] = text(td.querySelector('.v')); out.paperBest[td.dataset.paper] = td.classList.contains('best'); });
  document.querySelectorAll('#claims-table tbody tr').forEach(function(tr){
    out.claims[tr.dataset.claim] = {verdict: text(tr.querySelector('.verdict')), value: text(tr.cells[3]),
                                    bottom: tr.getBoundingClientRect().bottom + window.scrollY}; });
  out.sortable = document.querySelectorAll('th.sortable-key').length;
  document.querySelectorAll('.moved[data-cell], tr.moved[data-row]').forEach(function(e){
    out.moved.push(e.dataset.cell || e.dataset.row); });
  return out; })()"""


def two(x):
    return f"{float(x):.2f}"


def check_dom(dom, tables_csv, claims_json, paper_yaml, what):
    with open(tables_csv, newline="") as f:
        rows = list(csv.DictReader(f))
    check(len(dom["cols"]) == len(rows), f"{what}: {len(dom['cols'])} rows in #cells-table, tables.csv has {len(rows)}")
    different = []
    for r in rows:
        key = f"{r['true_cost']},{r['environment']},{r['method']}"
        if dom["cols"].get(key) != r:
            different.append((key, dom["cols"].get(key)))
        # Table 1 and 2 cells (TOTAL rows too): our relative cost to two decimals.
        if key in dom["cells"] and dom["cells"][key] != (two(r["relative"]) if r["relative"] else "n/a"):
            different.append((key, "table cell " + str(dom["cells"][key]), r["relative"]))
    check(not different, f"{what}: {len(different)} rows differ from tables.csv, e.g. {different[:3]}")
    envs = sorted({r["environment"] for r in rows if r["environment"] != "TOTAL"})
    costs = list(dict.fromkeys(r["true_cost"] for r in rows if r["true_cost"] != "ALL"))
    methods = list(dict.fromkeys(r["method"] for r in rows))
    # Table 2's cells, Table 1's (the P rows again), and their Total Sum rows.
    expected_cells = len(envs) * len(methods) * (len(costs) + 1) + len(methods) * 2
    check(dom["cellCount"] == expected_cells, f"{what}: {dom['cellCount']} cells in Tables 1 and 2, expected {expected_cells}")
    # The best of each row (ours) is marked, and only it.
    for env in envs:
        for cost in costs:
            values = {m: float(r["relative"]) for r in rows for m in [r["method"]]
                      if r["environment"] == env and r["true_cost"] == cost and r["relative"]}
            low = min(values.values())
            for m, v in values.items():
                check(dom["best"].get(f"{cost},{env},{m}") == (v == low),
                      f"{what}: {cost},{env},{m} (relative {v}, row best {low}) best mark is {dom['best'].get(f'{cost},{env},{m}')}")
    # The paper's values: configs/claims/paper_tables.yaml, Table 2 rows after its correction.
    with open(paper_yaml) as f:
        paper = yaml.safe_load(f)
    label_of = {}
    for c in paper["true_costs"]:
        for name in c["names"]:
            if name in costs and c["label"] not in label_of.values():
                label_of[name] = c["label"]
    corrected = {(c["environment"], c["true_cost"]): c for c in paper.get("corrections", [])}
    compared = 0
    for env in envs:
        if env not in paper["table2"]["rows"]:
            continue
        for cost, label in label_of.items():
            printed = paper["table2"]["rows"][env][label]
            if (env, label) in corrected:
                printed = paper["table1"]["rows"][env]
            for m, v in zip(paper["methods"], printed):
                compared += 1
                check(dom["paper"].get(f"{cost},{env},{m}") == two(v),
                      f"{what}: paper cell {cost},{env},{m} is {dom['paper'].get(f'{cost},{env},{m}')}, the paper's {v}")
                check(dom["paperBest"].get(f"{cost},{env},{m}") == (v == min(printed)),
                      f"{what}: paper cell {cost},{env},{m} best mark wrong")
    if claims_json:
        with open(claims_json) as f:
            claims = json.load(f)
        check(compared == len(envs) * len(label_of) * len(paper["methods"]) and compared > 0,
              f"{what}: {compared} paper cells compared")
        check(list(dom["claims"]) == [c["id"] for c in claims["claims"]],
              f"{what}: claims {list(dom['claims'])}, claims.json {[c['id'] for c in claims['claims']]}")
        for c in claims["claims"]:
            d = dom["claims"].get(c["id"], {})
            check(d.get("verdict") == c["verdict"] and d.get("value") == two(c["value"]),
                  f"{what}: claim {c['id']} shows {d}, claims.json {c['verdict']} {c['value']}")
    return rows


# ---- PNG decoding (zlib only) to check a screenshot is not blank

def png_pixels(data):
    """(width, height, channels, rows of bytes) of an 8-bit RGB or RGBA PNG."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG")
    pos, idat, width = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour not in (2, 6):
                raise ValueError(f"unsupported PNG: depth {depth}, colour type {colour}")
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride, rows, previous = zlib.decompress(idat), width * channels, [], bytearray(width * channels)
    for y in range(height):
        line = raw[y * (stride + 1):(y + 1) * (stride + 1)]
        kind, row = line[0], bytearray(line[1:])
        for i in range(stride):
            a = row[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
            if kind == 1:
                row[i] = (row[i] + a) & 255
            elif kind == 2:
                row[i] = (row[i] + b) & 255
            elif kind == 3:
                row[i] = (row[i] + (a + b) // 2) & 255
            elif kind == 4:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                row[i] = (row[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(row)
        previous = row
    return width, height, channels, rows


def check_screenshot(png, what):
    width, height, channels, rows = png_pixels(png)
    check((width, height) == (WIDTH, HEIGHT), f"{what}: screenshot is {width} x {height}")
    ink = verdict = 0
    for row in rows[::2]:
        for x in range(0, width * channels, channels * 2):
            r, g, b = row[x], row[x + 1], row[x + 2]
            if min(r, g, b) < 235:
                ink += 1
            # The verdict badges: --fails #cf222e and --holds #1a7f37.
            if (abs(r - 0xcf) < 12 and abs(g - 0x22) < 12 and abs(b - 0x2e) < 12) or \
                    (abs(r - 0x1a) < 12 and abs(g - 0x7f) < 12 and abs(b - 0x37) < 12):
                verdict += 1
    sampled = (height // 2) * (width // 2)
    print(f"{what}: screenshot {width} x {height}, {100 * ink / sampled:.1f}% non-white pixels, "
          f"{verdict} verdict-coloured (sampled every 2nd pixel)", flush=True)
    check(ink > 0.03 * sampled, f"{what}: screenshot nearly blank ({ink} of {sampled} sampled pixels not white)")
    check(verdict > 50, f"{what}: no verdict badge in the first screen ({verdict} red or green pixels)")


# ---- the checks

def check_sorting(tab, what):
    """A click on #cells-table's 'relative' header sorts it ascending, a second one descending."""
    order = "Array.prototype.map.call(document.querySelectorAll('#cells-table tbody tr'),function(r){return r.dataset.row;})"
    values = ("Array.prototype.map.call(document.querySelectorAll('#cells-table tbody tr td[data-col=relative]'),"
              "function(td){return td.textContent;})")
    tab.evaluate("document.querySelector('#cells-table').closest('details').open = true")
    before = tab.evaluate(order)
    header = "#cells-table thead th:nth-child(6)"
    check(tab.evaluate(f"document.querySelector('{header}').textContent") == "relative", f"{what}: 6th header is not relative")
    for direction in ("ascending", "descending"):
        tab.click(header)
        after, texts = tab.evaluate(order), tab.evaluate(values)
        numbers = [float(t) for t in texts if t != ""]
        check(sorted(after) == sorted(before) and after != before, f"{what}: a click on 'relative' did not reorder the rows")
        check(numbers == sorted(numbers, reverse=direction == "descending"),
              f"{what}: after a click the relative column is not {direction}: {numbers[:6]}...")
        check(all(t != "" for t in texts[:len(numbers)]), f"{what}: empty cells not last")
        check(tab.evaluate(f"document.querySelector('{header}').getAttribute('aria-sort')") == direction,
              f"{what}: the header does not say {direction}")
    # Table 1 by one method's column: its rows follow that method's relative costs.
    tab.click("#table1 thead th:nth-child(2)")
    firsts = tab.evaluate("Array.prototype.map.call(document.querySelectorAll('#table1 tbody tr td:nth-child(2)'),"
                          "function(td){return Number(td.dataset.sort);})")
    check(firsts == sorted(firsts), f"{what}: Table 1 not sorted by its first method after a click: {firsts}")


def chromium_binary(given):
    for name in ([given] if given else []) + ["chromium-headless-shell", "chromium", "chromium-browser"]:
        path = shutil.which(name) if name else None
        if path:
            return path
    return None


def main():
    args = arguments("--formbench", "--source", optional={"--chromium": None, "--screenshot": None}, keep=True)
    args.formbench, args.source = os.path.abspath(args.formbench), os.path.abspath(args.source)
    browser_path = chromium_binary(args.chromium)
    if not browser_path:
        print("FAIL: no Chromium found (chromium-headless-shell, chromium): install Debian's "
              "chromium-headless-shell (scripts/setup.sh does)")
        return 1
    work = tempfile.mkdtemp(prefix="formbench-report-")
    browser = None
    try:
        # A copy of results/paper (its records, figures; no traces: they are not committed).
        # A copy of results/paper and the claims files, named as in the repository, so the page
        # (and the screenshot) reads as scripts/reproduce's does: `formbench report results/paper`.
        folder = os.path.join(work, "results", "paper")
        shutil.copytree(os.path.join(args.source, "results", "paper"), folder,
                        ignore=shutil.ignore_patterns("report.html", "traces", "formbench.lock"))
        shutil.copytree(os.path.join(args.source, "configs", "claims"), os.path.join(work, "configs", "claims"))
        claims_file = os.path.join("configs", "claims", "paper.yaml")
        proc = run([args.formbench, "claims", "results/paper", claims_file], cwd=work)  # claims.json of this build
        check(proc.returncode in (0, 1), f"claims exited {proc.returncode}: {proc.stderr}")
        proc = run([args.formbench, "report", "results/paper", "--claims", claims_file], cwd=work)
        page = os.path.join(folder, "report.html")
        if not check(proc.returncode == 0 and os.path.isfile(page), f"report exited {proc.returncode}: {proc.stderr}"):
            return 1
        check(not os.path.exists(os.path.join(folder, "formbench.lock")), "report left its lock behind")
        again = run([args.formbench, "report", "results/paper", "--claims", claims_file, "--out", "again.html"], cwd=work)
        with open(page, "rb") as a, open(os.path.join(work, "again.html"), "rb") as b:
            check(again.returncode == 0 and a.read() == b.read(), "a second report of the same folder differs")
        tables_csv = os.path.join(folder, "tables.csv")
        check_static(page, tables_csv)

        try:
            browser = Chromium(browser_path, os.path.join(work, "profile"))
            tab = Tab(browser)
            print(f"browser: {browser.call('Browser.getVersion')['product']} ({browser_path})", flush=True)
        except Exception as e:  # noqa: BLE001 - any failure to start is the test's failure, with its reason
            check(False, f"Chromium ({browser_path}) could not start: {e}")
            return 1
        url = tab.load(page)
        time.sleep(0.2)  # late console messages
        tab.evaluate("1")
        problems = tab.problems(url)
        check(not problems, f"the page logged problems: {problems[:5]}")
        dom = tab.evaluate(DOM_SNAPSHOT)
        check(dom["sortable"] > 0, "no header became a sort control (the script did not run)")
        check_dom(dom, tables_csv, os.path.join(folder, "claims.json"),
                  os.path.join(args.source, "configs", "claims", "paper_tables.yaml"), "results/paper's page")
        fold = {k: v["bottom"] for k, v in dom["claims"].items() if k.startswith("a-")}
        check(fold and all(b <= HEIGHT for b in fold.values()),
              f"claim (a) is not on the first screen ({WIDTH} x {HEIGHT}): its rows end at {fold}")
        shot = tab.b.call("Page.captureScreenshot", {"format": "png"}, session=tab.s)
        png = base64.b64decode(shot["data"])
        check_screenshot(png, "results/paper's page")
        if args.screenshot:
            with open(args.screenshot, "wb") as f:
                f.write(png)
            print(f"wrote {args.screenshot}")
        check_sorting(tab, "results/paper's page")
        check(not tab.problems(url), f"sorting logged problems: {tab.problems(url)[:5]}")

        # Without JavaScript: the same cells, no sort controls.
        quiet = Tab(browser, javascript=False)
        quiet.load(page)
        dom = quiet.evaluate(DOM_SNAPSHOT)
        check(dom["sortable"] == 0, "with scripts disabled, headers still became sort controls")
        check_dom(dom, tables_csv, None, os.path.join(args.source, "configs", "claims", "paper_tables.yaml"),
                  "results/paper's page without JavaScript")

        # Against a baseline: the moved rows are compare's.
        baseline = os.path.join(args.source, "results", "paper-literal")
        marked = os.path.join(work, "baseline.html")
        proc = run([args.formbench, "report", folder, "--baseline", baseline, "--out", marked])
        compared = run([args.formbench, "compare", folder, baseline])
        moved = {line.split(": ", 1)[0] for line in compared.stdout.splitlines() if not line.startswith("compare:")}
        if check(proc.returncode == 0, f"report --baseline exited {proc.returncode}: {proc.stderr}"):
            url = tab.load(marked)
            dom = tab.evaluate(DOM_SNAPSHOT)
            check(not tab.problems(url), f"the baseline page logged problems: {tab.problems(url)[:5]}")
            rows_marked = set(tab.evaluate("Array.prototype.map.call(document.querySelectorAll('#baseline-table tbody tr'),"
                                           "function(r){return r.dataset.row;})"))
            check(moved and rows_marked == moved, f"baseline: {len(rows_marked)} rows listed, compare moved {len(moved)}: "
                  f"{sorted(rows_marked ^ moved)[:4]}")
            check(set(dom["moved"]) == moved, f"baseline: cells marked moved {len(set(dom['moved']))}, compare {len(moved)}: "
                  f"{sorted(set(dom['moved']) ^ moved)[:4]}")

        # Not the paper's experiment: a short smoke run (one environment).
        smoke = os.path.join(work, "smoke")
        proc = run([args.formbench, "run", os.path.join(args.source, "configs", "smoke.yaml"), "-q", "-j", "2",
                    "--set", "steps=30", "--out", smoke])
        if check(proc.returncode == 0, f"smoke run exited {proc.returncode}: {proc.stderr}"):
            proc = run([args.formbench, "report", smoke])
            if check(proc.returncode == 0, f"report of the smoke run exited {proc.returncode}: {proc.stderr}"):
                url = tab.load(os.path.join(smoke, "report.html"))
                dom = tab.evaluate(DOM_SNAPSHOT)
                check(not tab.problems(url), f"the smoke page logged problems: {tab.problems(url)[:5]}")
                check_dom(dom, os.path.join(smoke, "tables.csv"), None,
                          os.path.join(args.source, "configs", "claims", "paper_tables.yaml"), "the smoke page")
                text = tab.evaluate("document.body.textContent")
                check("No value on the paper's own tables: the folder lacks the paper's rows" in text,
                      "the smoke page does not say why it has no paper value per claim")
                check("formbench trial --from " + smoke + " --run env1__FP-AW__protection__t0 --trace" in text,
                      "the smoke page does not say how to get a trace of FP-AW's weights")
        check_errors(args.formbench, folder, work)
    finally:
        if browser:
            browser.close()
        remove_unless_failed(work, args.keep)
    return exit_code()


def check_errors(formbench, folder, work):
    """Bad input exits 2, an unwritable page 4; neither leaves a page (or a temp file) behind."""
    out = os.path.join(work, "bad.html")
    proc = run([formbench, "report", os.path.join(work, "no-such-folder"), "--out", out])
    check(proc.returncode == 2 and "no such folder" in proc.stderr, f"missing folder: exit {proc.returncode} {proc.stderr}")
    damaged = os.path.join(work, "damaged")
    shutil.copytree(folder, damaged, ignore=shutil.ignore_patterns("report.html"))
    record = sorted(os.listdir(os.path.join(damaged, "runs")))[3]
    with open(os.path.join(damaged, "runs", record)) as f:
        text = f.read()
    with open(os.path.join(damaged, "runs", record), "w") as f:
        f.write(text.replace('"reason": ""', '"reason": "edited"'))  # still JSON, no longer its checksum
    with open(os.path.join(damaged, "runs", record)) as f:
        edited = f.read()
    check(edited != text, "the damaged-record case edited nothing")
    proc = run([formbench, "report", damaged])
    check(proc.returncode == 2 and record in proc.stderr, f"damaged record: exit {proc.returncode} {proc.stderr}")
    with open(os.path.join(damaged, "runs", record), "w") as f:
        f.write(text)
    with open(os.path.join(damaged, "figures", "tables.png"), "r+b") as f:
        f.truncate(1000)
    proc = run([formbench, "report", damaged])
    check(proc.returncode == 2 and "tables.png" in proc.stderr and "damaged PNG" in proc.stderr,
          f"damaged figure: exit {proc.returncode} {proc.stderr}")
    os.remove(os.path.join(damaged, "figures", "tables.png"))
    proc = run([formbench, "report", damaged, "--out", os.path.join(work, "no-such-dir", "x.html")])
    check(proc.returncode == 2, f"--out in a missing folder: exit {proc.returncode} {proc.stderr}")
    os.chmod(damaged, 0o555)
    try:
        if os.access(damaged, os.W_OK):  # root writes anyway: make the page's name a folder instead
            os.chmod(damaged, 0o755)
            os.mkdir(os.path.join(damaged, "report.html"))
        proc = run([formbench, "report", damaged, "--out", os.path.join(damaged, "report.html")])
        check(proc.returncode == 4, f"unwritable page: exit {proc.returncode} {proc.stderr}")
    finally:
        os.chmod(damaged, 0o755)
    leftovers = [n for n in os.listdir(damaged) if n.startswith("report.html") and
                 not os.path.isdir(os.path.join(damaged, n))] + [n for n in os.listdir(work) if n.startswith("bad.html")]
    check(not leftovers, f"bad input left files behind: {leftovers}")


if __name__ == "__main__":
    sys.exit(main())
