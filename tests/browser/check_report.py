#!/usr/bin/python3
"""Opens a bench HTML report in Debian's headless Chromium and checks it as a user would see it.

Drives the browser over the DevTools protocol (tests/browser/devtools.py). Checks:
no JavaScript error or console error, no request leaves the page's own file (the report is
self-contained), the tables are there, a click on a column heading sorts the rows (a real mouse
event at the heading's position), a click on a run opens its detail with its plots; measures
the load time and saves a screenshot. Prints one JSON object; exit 0 when every check passed.

  check_report.py REPORT.html OUT_DIR [--chromium PATH] [--timeout S]
"""
import sys

from devtools import check_page


def inspect(pg, out, result):
    js, click = pg.js, pg.click
    result["timing_ms"] = js("""(() => { const n = performance.getEntriesByType('navigation')[0];
        return {dom_content_loaded: n.domContentLoadedEventEnd, load: n.loadEventEnd}; })()""")
    result["checks"]["ready"] = js("document.body.getAttribute('data-ready') === '1'")
    result["checks"]["paper_tables"] = js("document.querySelectorAll('table.paper').length")
    result["checks"]["overview_rows"] = js("document.querySelectorAll('#overview-table tbody tr').length")
    result["checks"]["run_rows"] = js("document.querySelectorAll('#runs-table tbody tr').length")
    result["checks"]["failed_cells_with_reason"] = js(
        "Array.from(document.querySelectorAll('td.failed')).filter(td => (td.title || '').length > 0).length")
    result["checks"]["failed_cells"] = js("document.querySelectorAll('td.failed').length")
    result["checks"]["diverged_cells_with_reason"] = js(
        "Array.from(document.querySelectorAll('td.diverged')).filter(td => (td.title || '').length > 0).length")
    result["checks"]["trajectory_plots"] = js("document.querySelectorAll('#trajectories svg polyline').length")
    result["failed_reasons"] = js("Array.from(document.querySelectorAll('td.failed')).map(td => td.title).slice(0, 5)")

    # Sorting: the runs table by its ATE column (5th), ascending then descending.
    col_values = "Array.from(document.querySelectorAll('#runs-table tbody tr')).map(r => r.cells[4].getAttribute('data-v'))"
    before = js(col_values)
    click("#runs-table thead th:nth-child(5)")
    asc = js(col_values)
    click("#runs-table thead th:nth-child(5)")
    desc = js(col_values)
    nums = lambda v: [float(x) for x in v if x is not None]
    result["checks"]["sort_ascending"] = nums(asc) == sorted(nums(asc)) and asc[:len(nums(asc))] == [x for x in asc if x is not None]
    result["checks"]["sort_descending"] = nums(desc) == sorted(nums(desc), reverse=True)
    result["checks"]["sort_reordered"] = asc != before or desc != before
    result["checks"]["aria_sort"] = js("document.querySelector('#runs-table thead th:nth-child(5)').getAttribute('aria-sort')")

    # A run's detail: the first successful run with a trajectory.
    idx = js("(() => { const d = JSON.parse(document.getElementById('bench-data').textContent);"
             " return d.runs.findIndex(r => r.top); })()")
    if idx is not None and idx >= 0:
        click('tr.run[data-run="%d"]' % idx)
        result["checks"]["detail_open"] = js("!document.getElementById('run-detail').hidden")
        result["checks"]["detail_plots"] = js("document.querySelectorAll('#run-detail svg').length")
        result["checks"]["detail_links"] = js("document.querySelectorAll('#run-detail a[href]').length")
        js("document.getElementById('run-detail').scrollIntoView({block: 'start'})")
        pg.screenshot(out / "report-detail.png")
    js("window.scrollTo(0, 0)")
    result["screenshot"] = pg.screenshot(out / "report.png")


def judge(c):
    failures = []
    for key in ("ready", "sort_ascending", "sort_descending", "sort_reordered", "detail_open"):
        if c.get(key) is not True:
            failures.append("check %s: %r" % (key, c.get(key)))
    if c.get("aria_sort") != "descending":
        failures.append("check aria_sort: %r" % c.get("aria_sort"))
    for key in ("paper_tables", "overview_rows", "run_rows", "detail_plots"):
        if not c.get(key):
            failures.append("check %s: %r" % (key, c.get(key)))
    if c.get("failed_cells_with_reason") != c.get("failed_cells"):
        failures.append("a FAILED cell without its reason")
    return failures


if __name__ == "__main__":
    sys.exit(check_page(inspect, judge))
