"""Compare `cargo xtask eval --truth` output with irradiance.py's.

usage: python3 compare.py eval.json mitsuba.json SPP_RATIO

SPP_RATIO is Mitsuba's paths per point over ours. Mitsuba's path
integrator also samples emitters (MIS), so its variance per path is at most
ours: its standard error is bounded by ours / sqrt(SPP_RATIO), and the
combined error of the difference by se * sqrt(1 + 1 / SPP_RATIO).
"""
import json
import math
import sys

ours = json.load(open(sys.argv[1]))
theirs = json.load(open(sys.argv[2]))
ratio = float(sys.argv[3])
zs, sum_ours, sum_theirs, var = [], 0.0, 0.0, 0.0
# A point whose every path scored the same (se 0, e.g. pinned in a 0.1 mm
# gap) gets an absolute allowance: 1e-3 of the mean irradiance.
floor = 1e-3 * sum(sum(b["E"]) for b in theirs) / (3 * len(theirs))
for a, b in zip(ours, theirs):
    assert a["p"] == b["p"], "point lists differ"
    for c in range(3):
        t, m = a["truth"]["E"][c], b["E"][c]
        se = a["truth"]["se"][c] * math.sqrt(1 + 1 / ratio)
        sum_ours += t
        sum_theirs += m
        var += se * se
        if se > 0:
            zs.append((t - m) / se)
        else:
            zs.append(0.0 if abs(t - m) <= floor else math.inf)
n = len(zs)
within2 = sum(abs(z) <= 2 for z in zs) / n
within3 = sum(abs(z) <= 3 for z in zs) / n
rel = (sum_ours - sum_theirs) / sum_theirs
rel_se = math.sqrt(var) / sum_theirs
print(
    json.dumps(
        {
            "points": len(ours),
            "channel_values": n,
            "within_2_se": within2,
            "within_3_se": within3,
            "max_abs_z": max(abs(z) for z in zs),
            "mean_z": sum(zs) / n,
            "relative_difference_of_sums": rel,
            "its_standard_error": rel_se,
        },
        indent=1,
    )
)
