#!/usr/bin/python3
"""Side-by-side Markdown summary (robust vs naive) of `gsbump stability --json`.

usage: gsbump stability --backend egl --json | scripts/stability-summary.py
"""
import json
import sys


def deg(x):
    if x is None:
        return "nan"
    return "0" if x == 0 else "%.1e" % x


def main():
    data = json.load(sys.stdin)
    cases, order = {}, []
    for r in data["rows"]:
        key = (r["case"], r.get("path", "gs"))
        if key not in cases:
            cases[key] = {}
            order.append(key)
        cases[key][r["formulation"]] = r
    # gs rows: the cpu columns are the cpu path; gs-kilgard rows: its C++ twin in float.
    print("| case | path | cond | robust: fallback (gs and cpu) | gs err° | cpu err° | input err° | err/budget | NaN/Inf | "
          "naive: gs err° | naive: NaN frames gs/cpu | naive: wrong pixels gs/cpu | naive |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for key in order:
        name, path = key
        rob, nai = cases[key].get("robust"), cases[key].get("naive")
        if rob is None or rob["verdict"] == "rejected" or nai is None:
            print("| %s | - | - | rejected on load (exit 2) | - | - | - | - | - | - | - | - | - |" % name)
            continue
        cond = "inf" if rob["condition"] is None else "%.3g" % rob["condition"]
        if rob["gs_fallback"] == "-":
            fallback = rob["cpu_fallback"] + " (CPU rule)"
        elif rob["gs_fallback"] == rob["cpu_fallback"]:
            fallback = rob["gs_fallback"]
        else:
            fallback = "gs %s, cpu %s" % (rob["gs_fallback"], rob["cpu_fallback"])
        nan_robust = rob["nan_frames_gs"] + rob["nan_frames_cpu"] + rob["nan_pixels_gs"] + rob["nan_pixels_cpu"]
        print("| %s | %s | %s | %s | %s | %s | %s | %.3g | %d | %s | %d/%d | %d/%d | %s |" % (
            name, path, cond, fallback, deg(rob["gs_error_deg"]), deg(rob["cpu_error_deg"]), deg(rob["input_error_deg"]),
            rob["error_over_budget"] or 0, nan_robust, "nan" if nai["nan_frames_gs"] else deg(nai["gs_error_deg"]),
            nai["nan_frames_gs"], nai["nan_frames_cpu"],
            nai["changed_pixels_gs"], nai["changed_pixels_cpu"], nai["verdict"]))


if __name__ == "__main__":
    main()
