#!/usr/bin/env python3
"""Renders the README's tables of measured results from the committed result files, and checks
that the README holds exactly what they render.

  readme_figures.py render NAME      print one block (NAMES below)
  readme_figures.py check README.md  every block between
                                       <!-- rendered by tools/docs/readme_figures.py NAME -->
                                       ... <!-- end of rendered block -->
                                     must equal `render NAME`; exit 1 naming each that differs
  readme_figures.py update README.md rewrite those blocks in place

The result files (paths relative to the repository root):
  docs/results/volumes_pa10.json       hriprox volumes --json (the paper's Table 1)
  docs/results/pa10_two_capsules.json  hriprox fit --capsules-per-link 2 --json
  docs/results/compare_assembly.json   hriprox compare --json on the assembly task
  docs/results/demo.txt                the comparison ./tools/dev demo prints (out/demo/demo.txt)
Volumes are in cm³ (the files hold cm³, or m³ where a key ends in _m3), lengths in metres.
"""
import decimal
import difflib
import json
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BEGIN = re.compile(r"^<!-- rendered by tools/docs/readme_figures\.py ([a-z_]+) -->$")
END = "<!-- end of rendered block -->"
# The links of the paper's Table 1 (W2, the gripper, is not in it).
TABLE1_LINKS = ["Base", "S1", "S2", "S3", "E1", "E2", "W1"]


def load(name):
    with open(os.path.join(ROOT, "docs", "results", name)) as f:
        return json.load(f)


def fixed(x, digits=0):
    """x to `digits` decimals, halves rounded up as a reader would (7798.5 -> 7799), from its
    shortest decimal form (so 11.15 -> 11.2, not the 11.1 of its binary value)."""
    q = decimal.Decimal(1).scaleb(-digits)
    return str(decimal.Decimal(repr(float(x))).quantize(q, rounding=decimal.ROUND_HALF_UP))


def thousands(x):
    """A volume in whole cm³ with a space between thousands (38 254)."""
    return f"{int(fixed(x)):,}".replace(",", " ")


def minus(text):
    return text.replace("-", "−")


def table1_links():
    by_name = {l["link"]: l for l in load("volumes_pa10.json")["links"]}
    return [by_name[n] for n in TABLE1_LINKS]


def volumes_table():
    rows = ["| link | real | paper real | SSL | SSL/real | paper SSL | paper SSL/real | SSL bone-bound | "
            "sphere | paper sphere | ratio % (bone-bound) | paper ratio % |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for l in table1_links():
        p = l["paper"]
        cells = [l["link"], fixed(l["real_cm3"]), fixed(p["real_cm3"]), fixed(l["ssl_fitted_cm3"]),
                 fixed(l["ssl_fitted_cm3"] / l["real_cm3"], 2), fixed(p["ssl_cm3"]), fixed(p["ssl_cm3"] / p["real_cm3"], 2),
                 fixed(l["ssl_cm3"]), fixed(l["sphere_cm3"]), fixed(p["sphere_cm3"]), minus(fixed(l["ratio_pct"], 1)),
                 fixed(p["ratio_pct"], 1)]
        rows.append("| " + " | ".join(cells) + " |")
    return rows


def volumes_waste():
    links = table1_links()
    fitted = sum(l["ssl_fitted_cm3"] - l["real_cm3"] for l in links)
    bone = sum(l["waste_cm3"]["ssl"] for l in links)
    sphere = sum(l["waste_cm3"]["sphere"] for l in links)
    paper_ssl = sum(l["paper"]["ssl_cm3"] - l["paper"]["real_cm3"] for l in links)
    paper_sphere = sum(l["paper"]["sphere_cm3"] - l["paper"]["real_cm3"] for l in links)
    total = sum(l["ssl_fitted_cm3"] for l in links)
    return [f"Waste over Base…W1: fitted SSL {thousands(fitted)} cm³, bone-bound {thousands(bone)} cm³, "
            f"paper {thousands(paper_ssl)} cm³; sphere {thousands(sphere)} (paper {thousands(paper_sphere)}); "
            f"the fitted capsules total {thousands(total)} cm³."]


def two_capsules():
    one = {l["link"].lower(): l for l in table1_links()}
    rows = ["| link | real | one SSL | two SSLs (union) | saved |", "|---|---|---|---|---|"]
    one_waste = two_waste = 0.0
    for x in load("pa10_two_capsules.json")["links"]:
        key = x["link"].lower()
        if key not in one:
            continue
        l = one[key]
        union = x["capsule_m3"] * 1e6  # the union of both capsules where the link has two
        one_waste += l["ssl_fitted_cm3"] - l["real_cm3"]
        if "second_capsule" in x:
            two_waste += union - l["real_cm3"]
            saved = 1.0 - union / l["ssl_fitted_cm3"]
            rows.append(f"| {l['link']} | {fixed(l['real_cm3'])} | {fixed(l['ssl_fitted_cm3'])} | {fixed(union)} | "
                        f"{fixed(saved * 100)} % |")
        else:
            two_waste += l["ssl_fitted_cm3"] - l["real_cm3"]
            rows.append(f"| {l['link']} | {fixed(l['real_cm3'])} | {fixed(l['ssl_fitted_cm3'])} | "
                        f"— (two would save under 10 %) | |")
    rows.append("")
    rows.append(f"Waste over Base…W1 falls from {thousands(one_waste)} cm³ to {thousands(two_waste)} cm³.")
    return rows


def compare_rows():
    return load("compare_assembly.json")["backends"]


def us(ns):
    x = ns / 1000.0
    return f"{fixed(x, 1)} µs" if x < 100 else f"{fixed(x)} µs"


def per_frame(x):
    return fixed(x) if x >= 100 else fixed(x, 1)


def metres(x):
    if x == 0:
        return "0"
    return f"{x:.1e} m".replace("e-0", "e-") if x < 1e-3 else f"{fixed(x, 3)} m"


def compare_table():
    rows = ["| backend | model pairs | pair tests/frame | frame median | query median | max \\|d − analytic\\| | "
            "robot waste cm³ |", "|---|---|---|---|---|---|---|"]
    for b in compare_rows():
        if b["backend"] == "fcl_mesh":
            continue
        rows.append(f"| {b['backend']} | {b['model_pairs']} | {per_frame(b['pair_tests_per_frame'])} | "
                    f"{us(b['frame_ns_median'])} | {us(b['query_ns_median'])} | "
                    f"{metres(b['max_abs_diff_vs_analytic_m'])} | {thousands(b['waste_cm3'])} |")
    return rows


def surface_table():
    rows = ["| backend | violations | slack mean | slack max | waste vs mesh cm³ | pair tests/frame | frame median |",
            "|---|---|---|---|---|---|---|"]
    for b in compare_rows():
        if b["backend"] == "fcl":
            continue  # the same capsules as analytic and fcl_broadphase
        truth = b["backend"] == "fcl_mesh"
        slack = b["slack_vs_mesh_m"]
        mean = "0" if truth else f"{fixed(slack['mean'] * 1e3, 1)} mm"
        worst = "0" if truth else f"{fixed(slack['max'] * 1e3, 1)} mm"
        name = "fcl_mesh (truth)" if truth else b["backend"]
        rows.append(f"| {name} | {b['violations_vs_mesh']} | {mean} | {worst} | {thousands(b['waste_vs_mesh_cm3'])} | "
                    f"{per_frame(b['pair_tests_per_frame'])} | {us(b['frame_ns_median'])} |")
    return rows


def demo():
    """The demo's table and how each backend's stops relate to analytic's (not its header and
    notes): from the line that starts with 'backend' to the last of those relations."""
    with open(os.path.join(ROOT, "docs", "results", "demo.txt")) as f:
        lines = f.read().split("\n")
    first = next(i for i, l in enumerate(lines) if l.startswith("backend "))
    last = max(i for i, l in enumerate(lines) if re.match(r"^  [a-z0-9_]+: ", l))
    return ["```"] + lines[first:last + 1] + ["```"]


BLOCKS = {
    "volumes_table": volumes_table,
    "volumes_waste": volumes_waste,
    "two_capsules": two_capsules,
    "compare_table": compare_table,
    "surface_table": surface_table,
    "demo": demo,
}


def blocks_of(lines, readme):
    """(name, first line, end line) of each rendered block of the README's lines."""
    out = []
    i = 0
    while i < len(lines):
        m = BEGIN.match(lines[i])
        if m:
            name = m.group(1)
            if name not in BLOCKS:
                sys.exit(f"{readme}:{i + 1}: no block named '{name}' (expected one of {', '.join(BLOCKS)})")
            end = i + 1
            while end < len(lines) and lines[end] != END:
                end += 1
            if end == len(lines):
                sys.exit(f"{readme}:{i + 1}: block '{name}' has no '{END}' after it")
            out.append((name, i + 1, end))
            i = end
        i += 1
    return out


def main(argv):
    if len(argv) == 3 and argv[1] == "render" and argv[2] in BLOCKS:
        print("\n".join(BLOCKS[argv[2]]()))
        return 0
    if len(argv) == 3 and argv[1] in ("check", "update"):
        readme = argv[2]
        with open(readme) as f:
            lines = f.read().split("\n")
        found = blocks_of(lines, readme)
        if not found:
            print(f"{readme}: no rendered blocks", file=sys.stderr)
            return 1
        bad = 0
        for name, first, end in reversed(found):  # from the end, so that indices stay valid
            want = BLOCKS[name]()
            have = lines[first:end]
            if have == want:
                continue
            if argv[1] == "update":
                lines[first:end] = want
                continue
            bad += 1
            print(f"{readme}:{first}: block '{name}' differs from what its result file renders:", file=sys.stderr)
            sys.stderr.writelines(l + "\n" for l in difflib.unified_diff(have, want, "README", "rendered", lineterm=""))
        if argv[1] == "update":
            with open(readme, "w") as f:
                f.write("\n".join(lines))
            return 0
        print(f"{readme}: {len(found) - bad} of {len(found)} rendered blocks as their result files say")
        return 1 if bad else 0
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
