# %% [markdown]
# # A Freeflyer study with the Python module
#
# The thesis's small satellite (Moss 1991, Chapter 5; examples/freeflyer-3deg.toml): one run and
# its figures, a sweep of the entry angle, the entry corridor under a 4 g limit, and a Monte
# Carlo of the dispersed entry (examples/freeflyer-montecarlo.toml), each with its figure. A
# script in the "percent" cell format (Jupyter, VS Code and Spyder open it as a notebook),
# runnable as it is:
#
#     PYTHONPATH=build/python /usr/bin/python3 examples/notebook.py [OUT_DIR] [SAMPLES]
#
# It writes its figures to OUT_DIR (default: notebook-figures/); SAMPLES is the Monte Carlo's
# size (default 200: a few seconds; the statistics of the tails want thousands).
# docs/python.md describes the API.

# %%
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import reentry  # noqa: E402
import reentry_plot  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
scenario_file = os.path.join(here, "freeflyer-3deg.toml")
out_dir = sys.argv[1] if len(sys.argv) > 1 else "notebook-figures"
os.makedirs(out_dir, exist_ok=True)

# %% [markdown]
# ## One run
# The summary is the dict `reentry run --json` prints; the columns are numpy arrays.

# %%
r = reentry.run(scenario_file)
s = r.summary
print(f"{s['scenario']}: {s['outcome']}")
print(f"  deorbit burn {s['apogee_burn_m_s']:.1f} m/s, entry at {s['entry_velocity_m_s']:.0f} m/s")
print(f"  peak sensed load {s['max_load_g']:.2f} g at {s['max_load_altitude_m'] / 1e3:.1f} km")
print(f"  peak heat flux {s['max_heat_flux_w_m2'] / 1e3:.0f} kW/m2, heat load "
      f"{s['heat_load_j_m2'] / 1e6:.1f} MJ/m2")

# The standard sheet, from the run's CSV (what `reentry plot` draws).
csv_path = os.path.join(out_dir, "freeflyer-3deg.csv")
with open(csv_path, "w") as f:
    f.write(r.csv())
reentry_plot.plot(csv_path, os.path.join(out_dir, "run.png"), title=s["scenario"])

# %% [markdown]
# ## A sweep of the entry angle
# The same scenario flown at entry angles from -1.5 to -10 deg in one call, on every core, as
# `reentry sweep --vary entry.flight_path_angle=-1.5deg:-10deg:0.5deg` would: one row per angle
# (the fields of `reentry run --json`) and each field as a numpy column.

# %%
sweep = reentry.sweep(scenario_file, vary={"entry.flight_path_angle": "-1.5deg:-10deg:0.5deg"})
a = sweep["entry.flight_path_angle_deg"]
load, flux, downrange = sweep.max_load_g, sweep.max_heat_flux_w_m2, sweep.downrange_m
for row in sweep.rows:
    print(f"  {row['entry.flight_path_angle_deg']:6.2f} deg: {row['max_load_g']:6.2f} g, "
          f"{row['max_heat_flux_w_m2'] / 1e3:7.1f} kW/m2, "
          f"downrange {row['downrange_m'] / 1e3:7.0f} km, {row['outcome']}")

fig, axes = plt.subplots(1, 3, figsize=(15, 4.3))
axes[0].plot(a, load, "o-")
axes[0].axhline(4.0, color="C3", ls="--", label="4 g")
axes[0].set_ylabel("peak sensed load [g]")
axes[0].legend()
axes[1].plot(a, flux / 1e3, "o-", color="C1")
axes[1].set_ylabel("peak heat flux [kW/m²]")
axes[2].plot(a, downrange / 1e3, "o-", color="C2")
axes[2].set_ylabel("downrange [km]")
for ax in axes:
    ax.set_xlabel("entry flight-path angle [deg]")
    ax.grid(True, alpha=0.3)
fig.suptitle("Freeflyer: the entry angle swept")
fig.tight_layout()
fig.savefig(os.path.join(out_dir, "sweep.png"), dpi=100)
plt.close(fig)

# The angles of the sweep that stay within 4 g (the corridor's edge lies between two of them).
within = a[load <= 4.0]
if within.size:
    print(f"  within 4 g: {within.min():.1f} to {within.max():.1f} deg (sweep points)")

# %% [markdown]
# ## The entry corridor for 4 g
# The interval of entry angles in which the Freeflyer is captured (does not skip out) and its
# peak sensed load stays within 4 g: a coarse scan of -0.5 to -20 deg, then each bound bisected
# to 0.001 deg (`reentry corridor --vary entry.flight_path_angle --max-load 4g`; the dict is its
# `--json`). docs/design-tools.md gives -3.671 to -0.539 deg: the steep bound set by the load,
# the shallow one by skip-out.

# %%
c = reentry.corridor(scenario_file, vary="entry.flight_path_angle", max_load="4 g")
print(f"corridor: {c['lower']:.3f} to {c['upper']:.3f} {c['unit']} "
      f"(lower bound: {c['lower_reason']}, upper bound: {c['upper_reason']}; {c['runs']} runs)")

scan_angle = np.array([p["value"] for p in c["scan"]])
scan_load = np.array([p["max_load_g"] for p in c["scan"]])
skipped = np.array([p["outcome"] == "skip_out" for p in c["scan"]])
fig, ax = plt.subplots(figsize=(8, 4.8))
ax.axvspan(c["lower"], c["upper"], color="C2", alpha=0.15, label="corridor")
ax.plot(scan_angle[~skipped], scan_load[~skipped], "o-", ms=4, label="scan: captured")
ax.plot(scan_angle[skipped], scan_load[skipped], "x", color="C1", label="scan: skip-out")
ax.axhline(4.0, color="C3", ls="--", label="4 g")
for bound, height in (("lower", 5.5), ("upper", 6.5)):
    ax.axvline(c[bound], color="C2", lw=1)
    ax.annotate(f"{c[bound]:.3f}° ({c[bound + '_reason'].replace('_', ' ')})",
                (c[bound], height), textcoords="offset points", xytext=(-4, 0), ha="right",
                fontsize=8)
ax.set_xlabel("entry flight-path angle [deg]")
ax.set_ylabel("peak sensed load [g]")
ax.set_xlim(-8, 0)  # the scan runs to -20 deg, far past 4 g
ax.set_ylim(0, 8)
ax.set_title("Freeflyer: the 4 g entry corridor")
ax.grid(True, alpha=0.3)
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(out_dir, "corridor.png"), dpi=100)
plt.close(fig)

# %% [markdown]
# ## A Monte Carlo of the dispersed entry
# examples/freeflyer-montecarlo.toml adds a [dispersions] table to the -3 deg case (entry angle,
# deorbit burn, mass, drag, lift, density, heading). Sample i is a pure function of (seed, i):
# the same seed gives the same rows as `reentry montecarlo --seed 1`. The figure: histograms of
# peak load and heat load, and the landing footprint with its 3-sigma ellipse.

# %%
samples = int(sys.argv[2]) if len(sys.argv) > 2 else 200
mc = reentry.montecarlo(os.path.join(here, "freeflyer-montecarlo.toml"), samples=samples, seed=1,
                        max_load="4 g")
st = mc.summary["statistics"]
print(f"Monte Carlo: {mc.summary['samples_flown']} of {len(mc)} samples flown, "
      f"outcomes {dict((k, v) for k, v in mc.summary['outcomes'].items() if v)}")
print(f"  peak load  mean {st['peak_load_g']['mean']:.3f} g, p99 {st['peak_load_g']['p99']:.3f} g")
print(f"  heat load  mean {st['heat_load_j_m2']['mean'] / 1e6:.1f} MJ/m2, "
      f"p99 {st['heat_load_j_m2']['p99'] / 1e6:.1f} MJ/m2")
limit = mc.summary["limits"]["max_load_g"]
print(f"  above 4 g: {limit['breaking']} of {limit['of']} "
      f"(95% CI {100 * limit['ci95_lower']:.2f} % to {100 * limit['ci95_upper']:.2f} %)")
_, _, ellipse = reentry_plot.footprint(mc)
print(f"  landing footprint about {ellipse['mean_latitude_deg']:.3f} deg, "
      f"{ellipse['mean_longitude_deg']:.3f} deg: 3-sigma ellipse {ellipse['semi_major']:.0f} x "
      f"{ellipse['semi_minor']:.0f} km")
reentry_plot.montecarlo_plot(mc, os.path.join(out_dir, "montecarlo.png"),
                             title=f"Freeflyer dispersed: {len(mc)} samples")
print(f"figures in {out_dir}/: run.png, sweep.png, corridor.png, montecarlo.png")
