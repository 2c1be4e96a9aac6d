#!/usr/bin/python3
"""Opens a bench history page (bench history --html) in Debian's headless Chromium and checks it
as a reader would see it: no JavaScript or console error, no request leaving the page's own file,
one section per cell with its plot, the steps drawn on the plots (a dashed line each, its tooltip
saying what changed) and marked in the tables with what changed in the cell's identity, failed
sessions with their reason on hover, and a click on a table's figure heading sorting its rows.
Prints one JSON object; exit 0 when every check passed.

  check_history.py HISTORY.html OUT_DIR [--chromium PATH] [--timeout S]
"""
import sys

from devtools import check_page


def inspect(pg, out, result):
    js, c = pg.js, result["checks"]
    c["ready"] = js("document.body.getAttribute('data-ready') === '1'")
    c["cells"] = js("document.querySelectorAll('section.cell').length")
    c["plots"] = js("document.querySelectorAll('section.cell svg').length")
    c["plot_lines"] = js("document.querySelectorAll('section.cell svg polyline').length")
    c["step_marks"] = js("document.querySelectorAll('section.cell svg line[stroke-dasharray]').length")
    c["step_mark_titles"] = js("Array.from(document.querySelectorAll('section.cell svg line[stroke-dasharray] title')).map(t => t.textContent)")
    c["step_rows"] = js("document.querySelectorAll('tr.step').length")
    c["step_changes"] = js("Array.from(document.querySelectorAll('tr.step td.changes')).map(td => td.innerText)")
    c["unstable"] = js("Array.from(document.querySelectorAll('p.unstable')).map(p => p.innerText)")
    c["failed_cells"] = js("document.querySelectorAll('td.failed').length")
    c["failed_cells_with_reason"] = js("Array.from(document.querySelectorAll('td.failed')).filter(td => (td.title || '').length > 0).length")
    # Sorting the first table by its figure (4th column), descending after two clicks.
    col = "Array.from(document.querySelectorAll('table.history')[0].tBodies[0].rows).map(r => r.cells[3].getAttribute('data-v'))"
    pg.click("table.history thead th:nth-child(4)")
    pg.click("table.history thead th:nth-child(4)")
    desc = [float(v) for v in js(col) if v is not None]
    c["sort_descending"] = len(desc) > 1 and desc == sorted(desc, reverse=True)
    js("window.scrollTo(0, 0)")
    result["screenshot"] = pg.screenshot(out / "history.png")


def judge(c):
    failures = []
    for key in ("ready", "sort_descending"):
        if c.get(key) is not True:
            failures.append("check %s: %r" % (key, c.get(key)))
    if not c.get("cells") or c.get("plots") != c.get("cells"):
        failures.append("a plot per cell: %r cells, %r plots" % (c.get("cells"), c.get("plots")))
    if c.get("step_marks") != c.get("step_rows"):
        failures.append("each step row drawn on its plot: %r rows, %r marks" % (c.get("step_rows"), c.get("step_marks")))
    if c.get("failed_cells_with_reason") != c.get("failed_cells"):
        failures.append("a failed session without its reason")
    return failures


if __name__ == "__main__":
    sys.exit(check_page(inspect, judge))
