"""Figures: results data -> deterministic SVG + the CSV of the plotted data.

Figures present results; they compute no physics. Every figure is drawn by a
function taking the results dictionary and returning a :class:`Figure` with
its SVG text and the CSV of every plotted series.

Determinism: Agg backend, the DejaVu Sans font bundled with (pinned)
matplotlib, text as paths, ``svg.hashsalt`` set per figure, no date or
creator metadata, and every SVG id prefixed with the figure id so that several
figures can be inlined into one HTML document.
"""

from __future__ import annotations

import io
import re
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import Any

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from reportgen.analysis.sdof import RESONANCE_RANGE_HZ  # noqa: E402
from reportgen.analysis.slab import RHO0_C0  # noqa: E402
from reportgen.report.formatting import csv_name, csv_number  # noqa: E402

#: matplotlib settings of every figure (fixed font, text as paths, no simplification).
RC: dict[str, Any] = {
    "font.family": "DejaVu Sans",
    "font.size": 9.0,
    "svg.fonttype": "path",
    "axes.grid": True,
    "grid.alpha": 0.35,
    "grid.linewidth": 0.5,
    "axes.linewidth": 0.7,
    "lines.linewidth": 1.3,
    "legend.fontsize": 7.5,
    "legend.frameon": False,
    "figure.figsize": (6.4, 3.8),
    "savefig.bbox": None,
    "path.simplify": False,
}

DESIGN_COLOR = "#c0392b"
FAMILY_CMAP = "viridis"


@dataclass
class Series:
    """One column group of a figure's CSV."""

    name: str
    values: list[float]


@dataclass
class Figure:
    """A rendered figure: SVG markup, its data, caption and number."""

    id: str
    title: str
    caption: str
    svg: str = ""
    columns: list[Series] = field(default_factory=list)
    number: int = 0
    #: where the report shows it, "section:place" (set by the figure registry)
    slot: str = ""

    def csv(self) -> str:
        """CSV text: one column per series, rows padded with empty cells."""
        n = max(len(c.values) for c in self.columns)
        lines = [",".join(csv_name(c.name) for c in self.columns)]
        for i in range(n):
            lines.append(",".join(csv_number(c.values[i]) if i < len(c.values) else "" for c in self.columns))
        return "\n".join(lines) + "\n"


_ID_RE = re.compile(r'\bid="([^"]+)"')
_HREF_RE = re.compile(r'(xlink:href|href)="#([^"]+)"')
_URL_RE = re.compile(r"url\(#([^)]+)\)")


def _prefix_ids(svg: str, prefix: str) -> str:
    svg = _ID_RE.sub(lambda m: f'id="{prefix}-{m.group(1)}"', svg)
    svg = _HREF_RE.sub(lambda m: f'{m.group(1)}="#{prefix}-{m.group(2)}"', svg)
    return _URL_RE.sub(lambda m: f"url(#{prefix}-{m.group(1)})", svg)


def to_svg(fig, fig_id: str) -> str:
    buf = io.StringIO()
    fig.savefig(buf, format="svg", metadata={"Date": None, "Creator": None, "Format": None, "Type": None})
    plt.close(fig)
    text = buf.getvalue()
    text = text[text.index("<svg"):]  # drop the XML declaration and DOCTYPE for inlining
    text = _prefix_ids(text, fig_id)
    # responsive in the browser, exact size kept by the viewBox
    text = re.sub(r'<svg([^>]*?) width="([0-9.]+)pt" height="([0-9.]+)pt"',
                  r'<svg\1 width="\2pt" height="\3pt" class="figure-svg"', text, count=1)
    return text


def figure_style(fig_id: str) -> Any:
    """The rc context of one figure: :data:`RC` with ``svg.hashsalt`` = the figure id (stable SVG ids)."""
    style: dict[Any, Any] = {**RC, "svg.hashsalt": fig_id}
    return plt.rc_context(style)


def render(fig_id: str, draw) -> str:
    """Run ``draw(fig, ax)`` inside the project's rc context and return SVG text."""
    with figure_style(fig_id):
        fig, ax = plt.subplots(figsize=RC["figure.figsize"], layout="constrained")
        draw(fig, ax)
        return to_svg(fig, fig_id)


# --------------------------------------------------------------------------- SDOF


def sdof_family(results: dict) -> Figure:
    """Fig. 1.2 analogue: T_F vs f/f_os for a family of viscous damping ratios,
    with the design's own curve (its own damping model) highlighted."""
    fam = results["sdof"]["family"]
    r = fam["frequency_ratio"]
    d = results["derived"]
    fig = Figure(
        id="sdof-family",
        title="Force transmissibility of the single-degree-of-freedom model",
        caption=("Force transmissibility 20 log10 T_F against f/f_os for viscous damping "
                 "(eq. 2.49; the family of Fig. 1.2 of the 1975 report), and the design's own curve "
                 f"({d['support_damping_model']}, f_os = {d['slab_resonance_hz']:.2f} Hz) in bold."),
    )
    cmap = plt.get_cmap(FAMILY_CMAP)

    def draw(f, ax):
        n = len(fam["curves"])
        for i, c in enumerate(fam["curves"]):
            ax.semilogx(r, c["transmissibility_db"], color=cmap(0.1 + 0.8 * i / max(n - 1, 1)),
                        lw=0.9, label=f"ζ = {c['damping_ratio']:g}")
        ax.semilogx(r, fam["design_transmissibility_db"], color=DESIGN_COLOR, lw=2.4, label="this design")
        ax.axhline(0.0, color="k", lw=0.6)
        ax.axvline(np.sqrt(2.0), color="0.4", lw=0.6, ls=":")
        ax.annotate("f/f_os = √2", (np.sqrt(2.0), ax.get_ylim()[0]), xytext=(3, 4),
                    textcoords="offset points", fontsize=7, color="0.3")
        ax.set_xlim(r[0], r[-1])
        ax.set_ylim(-50, 45)
        ax.set_xlabel("Frequency ratio f / f_os [-]")
        ax.set_ylabel("20 log10 T_F [dB]")
        ax.legend(loc="upper right", ncols=2)

    fig.svg = render(fig.id, draw)
    fig.columns = [Series("frequency_ratio", r)] + [
        Series(f"T_F_dB_zeta_{c['damping_ratio']:g}", c["transmissibility_db"]) for c in fam["curves"]
    ] + [Series("T_F_dB_design", fam["design_transmissibility_db"])]
    return fig


def sdof_spectrum(results: dict) -> Figure:
    """The design's SDOF transmissibility vs frequency with its high-frequency asymptote."""
    s = results["spectra"]
    d = results["derived"]
    eq = results["sdof"]["asymptote_equation"]
    fig = Figure(
        id="sdof-spectrum",
        title="SDOF force transmissibility of the design",
        caption=(f"Force transmissibility of the design (rigid slab, f_os = {d['slab_resonance_hz']:.2f} Hz) "
                 f"and its high-frequency asymptote (eq. {eq}). Insertion loss re rigid mounting is the negative "
                 "of this curve."),
    )

    def draw(f, ax):
        x = s["frequency_hz"]
        ax.semilogx(x, s["sdof_transmissibility_db"], color=DESIGN_COLOR, lw=2.0, label="T_F (exact SDOF)")
        ax.semilogx(x, s["sdof_asymptote_db"], color="0.35", lw=1.0, ls="--", label=f"asymptote, eq. {eq}")
        ax.axvline(d["slab_resonance_hz"], color="0.4", lw=0.6, ls=":")
        lo_hz, hi_hz = RESONANCE_RANGE_HZ
        ax.axvspan(lo_hz, hi_hz, color="#2e86c1", alpha=0.08, lw=0, label=f"{lo_hz:g}-{hi_hz:g} Hz (§4)")
        lo = min(s["sdof_transmissibility_db"])
        ax.set_ylim(max(lo - 5, -80), max(s["sdof_transmissibility_db"]) + 5)
        ax.set_xlim(x[0], x[-1])
        ax.set_xlabel("Frequency [Hz]")
        ax.set_ylabel("20 log10 T_F [dB]")
        ax.legend(loc="lower left")

    fig.svg = render(fig.id, draw)
    fig.columns = [Series("frequency_hz", s["frequency_hz"]), Series("sdof_transmissibility_db", s["sdof_transmissibility_db"]),
                   Series(f"asymptote_eq_{eq}_db", s["sdof_asymptote_db"])]
    return fig


def build_all(results: dict) -> list[Figure]:
    """Every figure the results support, numbered in report order, each with its registry slot."""
    models = set(results["models"])
    if models & {"floating_slab", "floating_ties"}:
        models.add("any_track")
    return place([(spec.slot, spec.builder(results)) for spec in REGISTRY if spec.model in models])


def place(slotted: Iterable[tuple[str, Figure | None]]) -> list[Figure]:
    """The figures that were drawn (builders return None for absent data), each given its slot
    and numbered in order."""
    figs = []
    for slot, fig in slotted:
        if fig is not None:
            fig.slot = slot
            figs.append(fig)
    for i, fig in enumerate(figs, start=1):
        fig.number = i
    return figs


def by_slot(figs: list[Figure], slots: Iterable[str]) -> dict[str, list[Figure]]:
    """The figures of each slot in report order (every slot of ``slots`` present, possibly empty):
    what a template loops over instead of naming figure ids."""
    out: dict[str, list[Figure]] = {slot: [] for slot in slots}
    for f in figs:
        out.setdefault(f.slot, []).append(f)
    return out


# --------------------------------------------------------------------------- field case


def field_insertion_loss(results: dict) -> Figure | None:
    """Field case: SDOF band insertion loss for the laboratory, inferred and stated damping,
    with only the values the source states marked as such."""
    fld = results.get("field")
    if not fld or "bands" not in fld:
        return None
    b = fld["bands"]
    st = fld["stated"]
    fig = Figure(
        id="field-insertion-loss",
        title="Field case: predicted SDOF insertion loss in one-third-octave bands",
        caption=("SDOF insertion loss (eq. 2.49, viscous damping, energy average over each one-third-octave band of "
                 f"IEC 61260-1) at the measured resonance {fld['resonance_hz']:g} Hz, for the laboratory pad damping, the "
                 "damping inferred from the measured insertion loss at resonance and the damping the source states. "
                 "Markers: values stated in the source text (no measured curve is quoted; none is invented)."),
    )
    colors = ["#2e86c1", "#5dade2", DESIGN_COLOR, "#7d3c98", "#117a65"]

    def draw(f, ax):
        x = b["nominal_hz"]
        for i, c in enumerate(b["curves"]):
            ax.semilogx(x, c["insertion_loss_db"], "-o", ms=2.5, color=colors[i % len(colors)], label=c["label"])
        if "measured_insertion_loss_at_resonance_db" in st:
            ax.plot([fld["resonance_hz"]], [st["measured_insertion_loss_at_resonance_db"]], "k*", ms=11,
                    label=f"stated: {st['measured_insertion_loss_at_resonance_db']:g} dB at resonance (§3.8)")
        ax.axhline(0.0, color="k", lw=0.6)
        ax.set_xlabel("One-third-octave band [Hz]")
        ax.set_ylabel("Insertion loss [dB]")
        ax.set_xlim(x[0] / 1.2, x[-1] * 1.2)
        ax.legend(loc="upper left")

    fig.svg = render(fig.id, draw)
    fig.columns = [Series("band_nominal_hz", b["nominal_hz"]), Series("band_center_hz", b["center_hz"])] + [
        Series(f"IL_dB_{c['label']}", c["insertion_loss_db"]) for c in b["curves"]]
    if "measured_insertion_loss_at_resonance_db" in st:
        fig.columns += [Series("stated_frequency_hz", [fld["resonance_hz"]]),
                        Series("stated_insertion_loss_db", [st["measured_insertion_loss_at_resonance_db"]])]
    return fig


def field_claim(results: dict) -> Figure | None:
    """§4 claim: IL(8 Hz design) − IL(25 Hz design) per band, for each damping model."""
    fld = results.get("field")
    claims = [c for c in (fld or {}).get("claims", []) if "difference_db" in c]
    if not claims:
        return None
    fig = Figure(
        id="field-8-vs-25",
        title="§4 claim: advantage of an 8 Hz over a 25 Hz slab",
        caption=("IL(f_os = 8 Hz) − IL(f_os = 25 Hz) of the SDOF model in one-third-octave bands, both designs with the "
                 "same damping, for viscous (solid lines) and solid (dashed) damping. Shaded: the 5–10 dB the 1975 "
                 "report claims (§4); dotted lines: the 31.5–125 Hz bands."),
    )

    def draw(f, ax):
        cmap = plt.get_cmap("tab10")
        for i, c in enumerate(claims):
            ls = "-" if c["model"].startswith("viscous") else "--"
            ax.semilogx(c["bands_nominal_hz"], c["difference_db"], ls, color=cmap((i // 2) % 10), lw=1.1, label=c["model"])
        ax.axhspan(5.0, 10.0, color="#f5b041", alpha=0.25, lw=0)
        for xv in (31.5, 125.0):
            ax.axvline(xv, color="0.4", lw=0.6, ls=":")
        ax.set_xlabel("One-third-octave band [Hz]")
        ax.set_ylabel("IL(8 Hz) − IL(25 Hz) [dB]")
        ax.legend(loc="upper left", fontsize=6.5)

    fig.svg = render(fig.id, draw)
    fig.columns = [Series("band_nominal_hz", claims[0]["bands_nominal_hz"])] + [
        Series(f"dIL_dB_{c['model']}", c["difference_db"]) for c in claims]
    return fig


def passage_figure(results: dict) -> Figure | None:
    """Passage frequencies of each passby against the resonance (Fig. 3.13 analogue)."""
    pas = results.get("passage")
    if not pas:
        return None
    f0 = pas["resonance_hz"]
    fig = Figure(
        id="passage-frequencies",
        title="Static-load passage frequencies against the resonance",
        caption=(f"Car, neighbouring-truck-pair and axle passage frequencies (V/length, §3.7, Fig. 3.13) for each passby "
                 f"speed, and the resonance {f0:.3g} Hz with the ±1/3-octave window used by the check."),
    )

    def draw(f, ax):
        marks = {"car": "s", "truck_pair": "^", "axle": "o"}
        for i, p in enumerate(pas["passbys"]):
            for k, m in marks.items():
                ax.semilogx([p[k]], [i], m, color=f"C{i}", ms=6, label=f"{k.replace('_', ' ')}, {p['speed_given']}")
                ax.annotate(f"{p[k]:.3g} Hz", (p[k], i), xytext=(4, 4), textcoords="offset points", fontsize=6.5)
        ax.axvline(f0, color=DESIGN_COLOR, lw=1.5)
        w = 2.0 ** pas["near_octaves"]
        ax.axvspan(f0 / w, f0 * w, color=DESIGN_COLOR, alpha=0.1, lw=0)
        ax.set_yticks(range(len(pas["passbys"])), [p["speed_given"] for p in pas["passbys"]])
        ax.set_ylim(-0.7, len(pas["passbys"]) - 0.3)
        ax.set_xlim(0.3, max(40.0, 2 * f0))
        ax.set_xlabel("Frequency [Hz]")
        ax.legend(loc="lower right", fontsize=6, ncols=2)

    fig.svg = render(fig.id, draw)
    fig.columns = [Series("speed_m_per_s", [p["speed_m_per_s"] for p in pas["passbys"]])] + [
        Series(f"{k}_hz", [p[k] for p in pas["passbys"]]) for k in ("car", "truck_pair", "axle")]
    return fig




# --------------------------------------------------------------------------- full floating slab


def _has_slab(results: dict) -> bool:
    return "slab" in results


def _simple(fig_id, title, caption, draw, columns, figsize=None) -> Figure:
    fig = Figure(id=fig_id, title=title, caption=caption)
    if figsize is None:
        fig.svg = render(fig_id, draw)
    else:
        with figure_style(fig_id):
            f, axes = plt.subplots(1, 2, figsize=figsize, layout="constrained")
            draw(f, axes)
            fig.svg = to_svg(f, fig_id)
    fig.columns = columns
    return fig


def slab_rail_dispersion(results: dict) -> Figure | None:
    if not _has_slab(results):
        return None
    d = results["slab"]["dispersion"]
    k = d["kx_per_m"]

    def draw(f, ax):
        for c, ls in zip(d["rail_family_hz"], (":", "-", "--"), strict=False):
            ax.plot(k, c["hz"], ls, color=DESIGN_COLOR if c["factor"] == 1.0 else "0.35",
                    label=f"K_r × {c['factor']:g}" + (" (design)" if c["factor"] == 1.0 else ""))
        ax.set_xlabel("Wavenumber $k_x$ [rad/m]")
        ax.set_ylabel("Frequency [Hz]")
        ax.set_xlim(0, k[-1])
        ax.set_ylim(0, None)
        ax.legend(loc="upper left")

    cols = [Series("kx_per_m", k)] + [Series(f"rail_hz_Kr_x{c['factor']:g}", c["hz"]) for c in d["rail_family_hz"]]
    return _simple("slab-rail-dispersion", "Uncoupled rail dispersion curves (cf. Fig. 2.2)",
                   "Free bending waves of the rail on its fasteners with the slab held rigid, eq. 2.2: "
                   "ω² = ω_or² (1 + k_x⁴/κ₁), for the design's fastener stiffness and ×¼, ×4.", draw, cols)


def slab_dispersion(results: dict) -> Figure | None:
    if not _has_slab(results):
        return None
    d = results["slab"]["dispersion"]
    k = d["kx_per_m"]
    names = ["translation", "rocking", "1st elastic", "2nd elastic", "3rd elastic"]

    def draw(f, ax):
        cmap = plt.get_cmap("tab10")
        for j, y in enumerate(d["slab_exact_hz"]):
            ax.plot(k, y, "-", color=cmap(j), lw=1.3, label=f"slab {names[j]} (exact)")
        for n, y in enumerate(d["slab_eq_2_4_hz"]):
            j = 0 if n == 0 else n + 1  # 1975 n=1 translation, n>=2 elastic (no rocking)
            ax.plot(k, y, "--", color=cmap(j), lw=0.9, label="eq. 2.4" if n == 0 else None)
        ax.plot(k, d["rail_hz"], "-", color="k", lw=1.6, label="rail (slab blocked)")
        ax.set_xlabel("Wavenumber $k_x$ [rad/m]")
        ax.set_ylabel("Frequency [Hz]")
        ax.set_xlim(0, k[-1])
        ax.set_ylim(0, max(d["rail_hz"]) * 1.05)
        ax.legend(loc="lower right", fontsize=6.5)

    cols = [Series("kx_per_m", k), Series("rail_hz", d["rail_hz"])] + [
        Series(f"slab_exact_{names[j].replace(' ', '_')}_hz", y) for j, y in enumerate(d["slab_exact_hz"])] + [
        Series(f"slab_eq_2_4_n{n + 1}_hz", y) for n, y in enumerate(d["slab_eq_2_4_hz"])]
    return _simple("slab-dispersion", "Slab cross-mode and rail dispersion curves (cf. Fig. 2.3)",
                   "Uncoupled slab cross-modes: exact (finite-element strip, eq. B.3/B.4, solid) and the 1975 "
                   "approximation eq. 2.4 (dashed, same colour); the rocking mode has no 1975 counterpart. "
                   "Black: the rail with the slab blocked. A crossing of the rail with a slab curve is a coincidence (eq. C.16).",
                   draw, cols)


def slab_coupled_dispersion(results: dict) -> Figure | None:
    if not _has_slab(results):
        return None
    d = results["slab"]["dispersion"]
    k = d["kx_per_m"]

    def draw(f, ax):
        for j, y in enumerate(d["coupled_hz"]):
            ax.plot(k, y, "-", color="#1f618d", lw=1.2, label="coupled system" if j == 0 else None)
        ax.plot(k, d["rail_hz"], "--", color="k", lw=0.9, label="uncoupled rail")
        for j, y in enumerate(d["slab_exact_hz"][:3]):
            ax.plot(k, y, ":", color="0.4", lw=0.9, label="uncoupled slab modes" if j == 0 else None)
        for c in results["derived"]["coincidence_hz"]:
            ax.axhline(c, color=DESIGN_COLOR, lw=0.8, ls="-.", label=f"coincidence {c:.1f} Hz")
        ax.set_xlabel("Wavenumber $k_x$ [rad/m]")
        ax.set_ylabel("Frequency [Hz]")
        ax.set_xlim(0, k[-1])
        ax.set_ylim(0, max(d["rail_hz"]) * 1.05)
        ax.legend(loc="upper left", fontsize=6.5)

    cols = [Series("kx_per_m", k)] + [Series(f"coupled_branch_{j}_hz", y) for j, y in enumerate(d["coupled_hz"])]
    return _simple("slab-coupled-dispersion", "Coupled rail–slab dispersion curves (cf. Fig. 2.7)",
                   "Undamped free waves of the coupled system (rail degree of freedom plus all strip finite-element "
                   "degrees of freedom, solid) and the uncoupled rail and slab curves. Where uncoupled curves cross the "
                   "coupled branches veer apart (§2.4).", draw, cols)


def slab_mode_shapes(results: dict) -> Figure | None:
    if not _has_slab(results):
        return None
    ms = results["slab"]["mode_shapes"]
    y = ms["y_over_l"]

    def draw(f, axes):
        for ax, key, n in zip(axes, ("psi2", "psi3"), (2, 3), strict=True):
            cmap = plt.get_cmap("viridis")
            curves = ms[key]["curves"]
            for i, c in enumerate(curves):
                ax.plot(y, c["psi"], color=cmap(i / max(len(curves) - 1, 1)), label=f"$k_xL$ = {c['kx_l']:g}")
            ax.plot(y, ms[key]["limit_eq_2_7"], "k--", lw=0.9, label="eq. 2.7")
            ax.set_title(f"ψ{n} (1975 numbering)", fontsize=9)
            ax.set_xlabel("y / L")
            ax.set_xlim(0, 1)
        axes[0].set_ylabel("ψ / |ψ(0)|")
        axes[1].legend(loc="lower right", fontsize=6.5)

    cols = [Series("y_over_l", y)] + [Series(f"{key}_kxL_{c['kx_l']:g}", c["psi"]) for key in ("psi2", "psi3") for c in ms[key]["curves"]] + [
        Series(f"{key}_eq_2_7", ms[key]["limit_eq_2_7"]) for key in ("psi2", "psi3")]
    return _simple("slab-mode-shapes", "Second and third slab mode shapes (cf. Figs. 2.4, 2.5)",
                   "Exact cross-mode shapes of the free-edge strip at several wavenumbers, normalised to −1 at the free "
                   "edge y = 0 as in Figs. 2.4/2.5, and the large-wavenumber limit eq. 2.7 (−cos nπy/L).",
                   draw, cols, figsize=(6.4, 3.0))


def slab_rail_impedance(results: dict) -> Figure | None:
    if not _has_slab(results):
        return None
    s = results["spectra"]
    x = s["frequency_hz"]

    def draw(f, ax):
        ax.semilogx(x, s["rail_impedance_exact_db"], color=DESIGN_COLOR, lw=1.8, label="exact, all modes")
        ax.semilogx(x, s["rail_impedance_eq_2_18_db"], "--", color="#1f618d", label="eq. 2.18 (first mode, repaired)")
        ax.semilogx(x, s["rail_impedance_eq_2_18_as_printed_db"], ":", color="0.4", label="eq. 2.18 as printed")
        rig = [20 * np.log10(1.0 / (2 * np.pi * fx * r)) for fx, r in zip(x, s["rail_receptance_rigid_base_m_per_n"], strict=True)]
        ax.semilogx(x, rig, "-", color="0.6", lw=0.8, label="rail on rigid base")
        ax.set_xlabel("Frequency [Hz]")
        ax.set_ylabel("$|z_r|^2$ [dB re 1 (N s/m)$^2$]")
        ax.set_xlim(x[0], x[-1])
        ax.legend(loc="lower left", fontsize=7)

    cols = [Series("frequency_hz", x), Series("z_exact_db_re_1Ns_per_m", s["rail_impedance_exact_db"]),
            Series("z_eq_2_18_db", s["rail_impedance_eq_2_18_db"]), Series("z_eq_2_18_as_printed_db", s["rail_impedance_eq_2_18_as_printed_db"]),
            Series("receptance_exact_m_per_n", s["rail_receptance_m_per_n"]), Series("receptance_rigid_base_m_per_n", s["rail_receptance_rigid_base_m_per_n"])]
    return _simple("slab-rail-impedance", "Rail driving-point impedance (cf. Fig. 2.8)",
                   "Squared magnitude of the rail driving-point impedance z_r = q/(−jωξ(0)): exact coupled model, the "
                   "1975 first-mode result eq. 2.18/2.19 (with the root of eq. 2.19c chosen correctly) and as printed, and "
                   "the rail on a rigid base. Minima at the slab and rail resonances (§2.4).", draw, cols)


def slab_transmissibility(results: dict) -> Figure | None:
    if not _has_slab(results):
        return None
    t = results["slab"]["transmissibility"]
    r = t["omega_over_omega_os"]

    def draw(f, axes):
        a, b = axes
        for c in t["fig_2_9"]:
            a.semilogx(r, c["t_db"], color=DESIGN_COLOR if c["fastener_factor"] == 1 else "0.45",
                       lw=1.6 if c["fastener_factor"] == 1 else 0.9, label=f"K_r × {c['fastener_factor']:g}")
        a.semilogx(r, t["eq_2_53_db"], "k--", lw=0.8, label="eq. 2.53")
        a.set_title("mode 1, $k_x$ = 0 (Fig. 2.9)", fontsize=9)
        a.set_ylabel("$20\\log_{10} T_{n,k_x}$ [dB]")
        cmap = plt.get_cmap("viridis")
        for i, c in enumerate(t["fig_2_10"]):
            b.semilogx(r, c["t_db"], color=cmap(i / max(len(t["fig_2_10"]) - 1, 1)), label=f"$k_xL$ = {c['kx_l']:g}")
        b.set_title("1st elastic mode (1975 n=2; Fig. 2.10)", fontsize=9)
        for ax in axes:
            ax.set_xlabel("$\\omega/\\omega_{os}$")
            ax.set_xlim(r[0], r[-1])
            ax.set_ylim(-100, 40)
            ax.legend(loc="lower left", fontsize=6.5)

    cols = [Series("omega_over_omega_os", r)] + [Series(f"mode1_kx0_Kr_x{c['fastener_factor']:g}_db", c["t_db"]) for c in t["fig_2_9"]] + [
        Series("eq_2_53_db", t["eq_2_53_db"])] + [Series(f"elastic1_kxL_{c['kx_l']:g}_db", c["t_db"]) for c in t["fig_2_10"]]
    return _simple("slab-transmissibility", "Constant-wavenumber transmissibility (cf. Figs. 2.9, 2.10)",
                   "Eq. 2.25, T_{n,kx} = L|K_s* ŵ_n/q̂|, from the exact model. Left: first mode at k_x = 0 for three fastener "
                   "stiffnesses and the 1975 result eq. 2.53. Right: first elastic cross-mode at several wavenumbers.",
                   draw, cols, figsize=(6.4, 3.2))


def slab_bands_5hz(results: dict) -> Figure | None:
    if not _has_slab(results):
        return None
    b = results["slab"]["bands_5hz"]

    def draw(f, ax):
        c = b["center_hz"]
        ax.step(c, b["exact_total_db"], where="mid", color=DESIGN_COLOR, lw=1.5, label="exact, all modes")
        ax.step(c, b["exact_mode1_db"], where="mid", color="#1f618d", lw=1.0, label="exact, mode 1 (translation)")
        ax.step(c, b["light_damping_mode1_1975_db"], where="mid", color="0.4", lw=0.9, ls="--", label="1975 light damping, mode 1 (eq. 2.29)")
        lo = min(min(b["exact_total_db"]), min(b["exact_mode1_db"])) - 10
        ax.set_ylim(lo, max(b["exact_total_db"] + [v for v in b["light_damping_mode1_1975_db"] if v > -200]) + 5)
        ax.set_xlabel("Frequency [Hz] (5 Hz bands)")
        ax.set_ylabel("$10\\log_{10}(\\Pi_F/S_q)$ [dB re 1 m$^{-2}$]")
        ax.set_xlim(0, c[-1] + 2.5)
        ax.legend(loc="upper right", fontsize=7)

    cols = [Series("band_lower_hz", b["lower_hz"]), Series("band_upper_hz", b["upper_hz"]), Series("exact_total_db", b["exact_total_db"]),
            Series("exact_mode1_db", b["exact_mode1_db"]), Series("light_damping_mode1_1975_db", b["light_damping_mode1_1975_db"])]
    return _simple("slab-bands-5hz", "Integrated spectrum of tunnel-floor force in 5 Hz bands (cf. Figs. 2.12, 2.13)",
                   "Π_F/S_q averaged over 5 Hz bands for a flat force spectrum (eq. 2.26–2.28): exact model, its first-mode "
                   "part, and the 1975 light-damping result for the first mode (eq. 2.29–2.31, the quantity of Figs. 2.12/2.13).",
                   draw, cols)


def slab_exact_vs_1975(results: dict) -> Figure | None:
    if not _has_slab(results):
        return None
    s = results["spectra"]
    x = s["frequency_hz"]

    def draw(f, ax):
        ax.semilogx(x, s["integrated_force_exact_db"], color=DESIGN_COLOR, lw=2.0, label="exact (all modes)")
        ax.semilogx(x, s["integrated_force_light_damping_1975_db"], "-", color="#1f618d", lw=0.9, label="eq. 2.29 light damping (modes 1–4)")
        ax.semilogx(x, s["integrated_force_nonresonant_chained_db"], "-.", color="#117a65", lw=1.0, label="eq. 2.34/2.35 chained, exact integral")
        ax.semilogx(x, s["integrated_force_nonresonant_1975_db"], "--", color="k", lw=1.0, label="eq. 2.39 non-resonant (dimension repaired)")
        ax.semilogx(x, s["integrated_force_nonresonant_as_printed_1975_db"], ":", color="0.45", lw=1.0, label="eq. 2.39 as printed (× L²)")
        valid = s["nonresonant_valid"]
        xs = [xx for xx, v in zip(x, valid, strict=True) if v]
        if xs:
            ax.axvspan(min(xs), max(xs), color="#f5b041", alpha=0.3, lw=0, label="eq. 2.37 validity")
        ymax = max(s["integrated_force_exact_db"]) + 10
        ax.set_ylim(min(s["integrated_force_exact_db"]) - 25, ymax)
        ax.set_xlim(x[0], x[-1])
        ax.set_xlabel("Frequency [Hz]")
        ax.set_ylabel("$10\\log_{10}(\\Pi_F/S_q)$ [dB re 1 m$^{-2}$]")
        ax.legend(loc="lower left", fontsize=6.5)

    keys = ["integrated_force_exact_db", "integrated_force_light_damping_1975_db", "integrated_force_nonresonant_chained_db",
            "integrated_force_nonresonant_1975_db", "integrated_force_nonresonant_as_printed_1975_db"]
    cols = [Series("frequency_hz", x)] + [Series(k, s[k]) for k in keys]
    return _simple("slab-exact-vs-1975", "Exact model against the 1975 approximations",
                   "Integrated spectrum of the tunnel-floor force per unit force spectrum: the exact model and the 1975 "
                   "closed forms as published (with the repairs of docs/errata.md). Shaded: where the 1975 report's own "
                   "conditions for eq. 2.39 hold (ω_os < ω < ω_or and eq. 2.37).", draw, cols)


def slab_per_mode(results: dict) -> Figure | None:
    if not _has_slab(results):
        return None
    s = results["spectra"]
    x = s["frequency_hz"]
    pm = results["slab"]["per_mode_db"]

    def draw(f, ax):
        ax.semilogx(x, s["integrated_force_exact_db"], color="k", lw=2.0, label="total")
        cmap = plt.get_cmap("tab10")
        for m in pm:
            ax.semilogx(x, m["db"], color=cmap(m["index"]), lw=1.0, label=m["mode"])
        ax.semilogx(x, results["slab"]["rest_modes_db"], color="0.6", lw=0.8, ls=":", label="all higher modes")
        ax.set_ylim(min(s["integrated_force_exact_db"]) - 30, max(s["integrated_force_exact_db"]) + 5)
        ax.set_xlim(x[0], x[-1])
        ax.set_xlabel("Frequency [Hz]")
        ax.set_ylabel("$10\\log_{10}(\\Pi_{F_n}/S_q)$ [dB re 1 m$^{-2}$]")
        ax.legend(loc="lower left", fontsize=6.5)

    cols = [Series("frequency_hz", x), Series("total_db", s["integrated_force_exact_db"])] + [
        Series(f"mode_{m['index']}_db", m["db"]) for m in pm] + [Series("higher_modes_db", results["slab"]["rest_modes_db"])]
    return _simple("slab-per-mode", "Per-mode contributions to the integrated spectrum",
                   "Π_Fn/S_q of each cross-mode of the exact model (eq. 2.27). The rocking mode, driven by the off-centre "
                   "rail, is not in the 1975 mode set (eq. 2.4).", draw, cols)


def slab_vs_sdof(results: dict) -> Figure | None:
    if not _has_slab(results):
        return None
    s = results["spectra"]
    x = s["frequency_hz"]

    def draw(f, ax):
        ax.semilogx(x, s["insertion_loss_exact_db"], color=DESIGN_COLOR, lw=2.0, label="exact model: 10 log(Π_F,rigid/Π_F)")
        ax.semilogx(x, s["sdof_insertion_loss_db"], "--", color="k", lw=1.2, label="SDOF: −20 log T_F (eq. 2.47/2.49)")
        ax.semilogx(x, [-v for v in s["transmissibility_eq_2_53_db"]], ":", color="#1f618d", lw=1.2, label="mode 1, $k_x$=0: −20 log T (eq. 2.53)")
        ax.axhline(0, color="k", lw=0.5)
        ax.set_xlim(x[0], x[-1])
        lo = min(min(s["insertion_loss_exact_db"]), min(s["sdof_insertion_loss_db"]))
        ax.set_ylim(max(lo - 5, -40), max(s["sdof_insertion_loss_db"]) + 5)
        ax.set_xlabel("Frequency [Hz]")
        ax.set_ylabel("Insertion loss [dB]")
        ax.legend(loc="upper left", fontsize=7)

    cols = [Series("frequency_hz", x), Series("insertion_loss_exact_db", s["insertion_loss_exact_db"]),
            Series("sdof_insertion_loss_db", s["sdof_insertion_loss_db"]), Series("eq_2_53_insertion_loss_db", [-v for v in s["transmissibility_eq_2_53_db"]])]
    return _simple("slab-vs-sdof", "Insertion loss: exact model against the SDOF model",
                   "Exact-model insertion loss re rigid mounting (integrated floor-force spectrum of the same rail and "
                   "fasteners bonded to the floor over that of the floating slab) against the SDOF insertion loss of the "
                   "same design and the first-mode, zero-wavenumber result eq. 2.53.", draw, cols)


def slab_radiated_power(results: dict) -> Figure | None:
    if not _has_slab(results):
        return None
    s = results["spectra"]
    x = s["frequency_hz"]

    def draw(f, ax):
        ax.semilogx(x, s["radiated_power_per_force_db"], color=DESIGN_COLOR, lw=1.6)
        ax.axvspan(x[0], 70.0, color="0.85", alpha=0.6, lw=0, label="σ_rad = 1 assumed (upper bound)")
        ax.set_xlim(x[0], x[-1])
        ax.set_xlabel("Frequency [Hz]")
        ax.set_ylabel("$10\\log_{10}(W_{rad}/S_q)$ [dB re 1 W/N$^2$]")
        ax.legend(loc="lower right", fontsize=7)

    return _simple("slab-radiated-power", "Sound power radiated by the slab (eq. 2.46)",
                   f"W_rad/S_q = ρ₀c₀σ_rad ω² (Π_F/S_q)/(K_s²(1+δ_s²)) with ρ₀c₀ = {RHO0_C0:.0f} kg/(m² s) (air, 20 °C). σ_rad = 1 "
                   "above 70 Hz ([6] of the 1975 report); below 70 Hz σ_rad = 1 is kept as an upper bound (shaded).",
                   draw, [Series("frequency_hz", x), Series("radiated_power_per_force_db", s["radiated_power_per_force_db"])])




# --------------------------------------------------------------------------- excitation, ties, static


def excitation_roughness(results: dict) -> Figure | None:
    e = results.get("excitation")
    if not e:
        return None
    s = results["spectra"]
    x = s["frequency_hz"]

    def draw(f, ax):
        ax.semilogx(x, e["spectra"]["pi_f_over_phi_db"], color=DESIGN_COLOR, lw=1.8, label="exact, all modes")
        ax.semilogx(x, e["spectra"]["pi_f1_over_phi_db"], color="#1f618d", lw=1.0, label="exact, mode 1 (translation)")
        ax.set_xlim(x[0], x[-1])
        ax.set_xlabel("Frequency [Hz]")
        ax.set_ylabel("$10\\log_{10}(\\Pi_F/\\Phi_r)$ [dB re 1 N$^2$ s m$^{-5}$]")
        ax.legend(loc="lower right", fontsize=7)

    return _simple("excitation-pi-over-phi", "Integrated floor-force spectrum per unit roughness (cf. Figs. 2.14, 2.15)",
                   f"Π_F/Φ_r for the micro-roughness model (eq. 2.40–2.42, {e['model']}), train speed {e['speed_given']}, with the "
                   "exact coupled rail impedance: the impedance minima at the slab and rail resonances remove the sharp peaks of "
                   "the flat-force spectrum (§2.7). Φ_r: one-sided displacement roughness spectrum per rad/m.",
                   draw, [Series("frequency_hz", x), Series("pi_f_over_phi_db", e["spectra"]["pi_f_over_phi_db"]),
                          Series("pi_f1_over_phi_db", e["spectra"]["pi_f1_over_phi_db"])])


def excitation_bands(results: dict) -> Figure | None:
    e = results.get("excitation")
    if not e or not e.get("bands"):
        return None
    b = e["bands"]

    def draw(f, ax):
        xs = b["nominal_hz"]
        ax.semilogx(xs, b["rail_force_db_re_1n"], "-o", ms=3, color="k", label="force on the rail, S_q")
        ax.semilogx(xs, b["sdof_floor_force_db_re_1n"], "-s", ms=3, color="0.45", label="floor force, SDOF model")
        ax.semilogx(xs, b["integrated_floor_force_db_re_1n_per_m"], "-^", ms=3, color=DESIGN_COLOR,
                    label="integrated floor force Π_F, exact [dB re 1 N/m]")
        ax.set_xlabel("One-third-octave band [Hz]")
        ax.set_ylabel("Band level [dB re 1 N, or 1 N/m]")
        ax.legend(loc="lower left", fontsize=7)

    return _simple("excitation-bands", "Absolute force spectra for the roughness and speed of the scenario",
                   f"One-third-octave band levels for {e['roughness_source']} at {e['speed_given']}: the contact force on the rail "
                   "(eq. 2.40), the floor force of the SDOF model (T_F² S_q) and the exact integrated floor-force spectrum "
                   f"(Π_F; pressure² × area, so dB re 1 N/m). Bands only where the roughness data cover k = 2πf/S "
                   f"({e['covered_hz'][0]:.3g}–{e['covered_hz'][1]:.4g} Hz).",
                   draw, [Series(k, b[k]) for k in ("nominal_hz", "lower_hz", "upper_hz", "rail_force_db_re_1n",
                                                     "sdof_floor_force_db_re_1n", "integrated_floor_force_db_re_1n_per_m")])


def ties_exact_vs_1975(results: dict) -> Figure | None:
    if "ties" not in results:
        return None
    s = results["spectra"]
    x = s["frequency_hz"]

    def draw(f, ax):
        ax.semilogx(x, s["integrated_force_exact_db"], color=DESIGN_COLOR, lw=2.0, label="exact (all cross-modes)")
        ax.semilogx(x, s["integrated_force_eq_2_58_db"], "--", color="k", lw=1.0, label="eq. 2.58 as published (÷ L²)")
        ax.semilogx(x, s["integrated_force_eq_2_58_corrected_db"], "-.", color="#1f618d", lw=1.0, label="eq. 2.57 (exact integral)")
        ax.semilogx(x, s["integrated_force_eq_2_57_with_rocking_db"], ":", color="#117a65", lw=1.2, label="eq. 2.57 + rocking mode")
        ax.semilogx(x, s["integrated_force_eq_2_59_db"], "-", color="0.6", lw=0.9, label="eq. 2.59 (first mode)")
        ax.set_xlim(x[0], x[-1])
        ax.set_ylim(min(s["integrated_force_exact_db"]) - 25, max(s["integrated_force_exact_db"]) + 8)
        ax.set_xlabel("Frequency [Hz]")
        ax.set_ylabel("$10\\log_{10}(\\Pi_F/S_q)$ [dB re 1 m$^{-2}$]")
        ax.legend(loc="lower left", fontsize=6.5)

    keys = ["integrated_force_exact_db", "integrated_force_eq_2_58_db", "integrated_force_eq_2_58_corrected_db",
            "integrated_force_eq_2_57_with_rocking_db", "integrated_force_eq_2_59_db"]
    return _simple("ties-exact-vs-1975", "Floating ties: exact model against the 1975 chained results",
                   "Integrated spectrum of the tunnel-floor force per unit force spectrum for the smeared ties: exact "
                   "(rail coupled to every cross-mode, no along-track bending), and eq. 2.57–2.59 of §2.10 (rail on a rigid "
                   "base chained to the tie modes; printed normalisation divided by L² to give m⁻², docs/errata.md).",
                   draw, [Series("frequency_hz", x)] + [Series(k, s[k]) for k in keys])


def static_deflection(results: dict) -> Figure | None:
    st = results.get("static")
    if not st or "influence" not in st:
        return None
    inf = st["influence"]

    def draw(f, ax):
        ax.plot(inf["x_m"], [1e3 * st["wheel_load_n"] * v for v in inf["deflection_m_per_n"]], color=DESIGN_COLOR)
        ax.axhline(0, color="k", lw=0.5)
        ax.set_xlabel("Distance from the wheel [m]")
        ax.set_ylabel("Rail deflection [mm]")
        ax.invert_yaxis()

    return _simple("static-influence", "Static rail deflection under one wheel",
                   f"Deflection line of the rail under one static wheel load ({st['wheel_load_n'] / 1e3:.3g} kN): {st['model']}. "
                   "The train's deflection is the superposition of these lines at every axle.",
                   draw, [Series("x_m", inf["x_m"]), Series("deflection_m_per_n", inf["deflection_m_per_n"])])


@dataclass(frozen=True)
class FigureSpec:
    """One entry of the figure registry: where the figure goes, what draws it, what it reads."""

    slot: str  #: "section:place" in the report's templates
    model: str  #: the model whose presence it needs ("any_track": slab or ties)
    builder: Callable[[dict], Figure | None]  #: returns None when its data are absent
    needs: tuple[str, ...]  #: the results keys it reads (dotted paths)


#: The figure registry of the design report, in report order (the order of the sections).
REGISTRY = [
    FigureSpec("sdof:spectra", "sdof", sdof_family, ("derived", "sdof.family")),
    FigureSpec("sdof:spectra", "sdof", sdof_spectrum, ("derived", "sdof.asymptote_equation", "spectra")),
    FigureSpec("slab:free-waves", "floating_slab", slab_rail_dispersion, ("slab.dispersion",)),
    FigureSpec("slab:free-waves", "floating_slab", slab_dispersion, ("slab.dispersion",)),
    FigureSpec("slab:free-waves", "floating_slab", slab_coupled_dispersion, ("derived.coincidence_hz", "slab.dispersion")),
    FigureSpec("slab:free-waves", "floating_slab", slab_mode_shapes, ("slab.mode_shapes",)),
    FigureSpec("slab:impedance", "floating_slab", slab_rail_impedance, ("spectra",)),
    FigureSpec("slab:impedance", "floating_slab", slab_transmissibility, ("slab.transmissibility",)),
    FigureSpec("slab:floor-force", "floating_slab", slab_bands_5hz, ("slab.bands_5hz",)),
    FigureSpec("slab:floor-force", "floating_slab", slab_exact_vs_1975, ("spectra",)),
    FigureSpec("ties:exact-vs-1975", "floating_ties", ties_exact_vs_1975, ("spectra",)),
    FigureSpec("track:per-mode", "any_track", slab_per_mode, ("slab.per_mode_db", "slab.rest_modes_db", "spectra")),
    FigureSpec("track:vs-sdof", "any_track", slab_vs_sdof, ("spectra",)),
    FigureSpec("slab:radiated-power", "floating_slab", slab_radiated_power, ("spectra",)),
    FigureSpec("excitation:roughness", "any_track", excitation_roughness, ("excitation", "spectra")),
    FigureSpec("excitation:bands", "any_track", excitation_bands, ("excitation",)),
    FigureSpec("static:influence", "sdof", static_deflection, ("static",)),
    FigureSpec("passage:frequencies", "sdof", passage_figure, ("passage",)),
    FigureSpec("field:insertion-loss", "field", field_insertion_loss, ("field",)),
    FigureSpec("field:claims", "field", field_claim, ("field",)),
]

#: Every slot of the design report.
SLOTS = list(dict.fromkeys(spec.slot for spec in REGISTRY))
