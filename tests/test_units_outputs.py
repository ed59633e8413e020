"""Outputs a person reads: every plot axis and printed figure names its unit, every recorded
plugin output is plotted (nothing "not shown"), and RAO curves that are zero to round-off are
marked as such."""
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from mjship.assets_path import asset_root
from mjship.cli import main
from mjship.conventions import DOF_NAMES

ASSETS = asset_root()
UNIT = re.compile(r"\[[^\]]+\]")


def _figures(monkeypatch):
    """Capture every Figure mjship.plots saves (the figure objects, for their axes)."""
    import mjship.plots as plots

    saved = []
    real = plots._save

    def save(fig, path):
        saved.append((Path(path).name, fig))
        return real(fig, path)

    monkeypatch.setattr(plots, "_save", save)
    return saved


@pytest.fixture(scope="module")
def flooding_record(tmp_path_factory):
    """The DYNING pontoon flooding scenario, run for 2 s."""
    d = tmp_path_factory.mktemp("flood")
    text = (ASSETS / "scenarios" / "pontoon_flooding.toml").read_text()
    text = text.replace('"../', f'"{ASSETS.as_posix()}/')
    text = re.sub(r"(?m)^duration = .*$", "duration = 2.0", text)
    (d / "flood.toml").write_text(text)
    out = d / "run.nc"
    assert main(["simulate", str(d / "flood.toml"), "--out", str(out), "--no-video",
                 "--no-progress"]) == 0
    return out


def test_every_flooding_output_is_plotted_with_its_unit(flooding_record, tmp_path, monkeypatch):
    from mjship.io.records import load_record
    from mjship.plots import plot_record

    ds = load_record(flooding_record)
    wanted = {str(v) for v in ds.data_vars if str(v).startswith("out_flooding_")}
    assert len(wanted) > 12            # more than one page held before
    saved = _figures(monkeypatch)
    paths = plot_record(ds, tmp_path)
    assert all(p.exists() for p in paths)
    labels = [ax.get_ylabel() for name, fig in saved if name.startswith("outputs_flooding")
              for ax in fig.axes if ax.get_visible()]
    titles = [fig._suptitle.get_text() for _, fig in saved if fig._suptitle is not None]
    assert not any("not shown" in t for t in titles)
    for v in wanted:
        label = v[len("out_flooding_"):]
        units = ds[v].attrs["units"]
        hits = [lab for lab in labels if lab.split(" [")[0] == label]
        assert len(hits) == 1, (v, labels)
        assert UNIT.search(hits[0]), hits[0]
        if units not in ("1", ""):
            assert f"[{units}]" in hits[0], (v, hits[0])


def test_every_record_plot_axis_has_a_unit(tmp_path, monkeypatch):
    """An output recorded without units says so instead of a bare name; all other axes carry
    their unit in brackets."""
    from mjship.plots import plot_record

    t = np.arange(0.0, 10.0, 0.1)
    ds = xr.Dataset({"position": (("time", "dof"), np.zeros((t.size, 6))),
                     "force": (("time", "plugin", "dof"), np.ones((t.size, 1, 6))),
                     "out_damping_power": ("time", np.sin(t)),
                     "out_damping_ratio": ("time", np.cos(t), {"units": "1"})},
                    coords={"time": t, "dof": list(DOF_NAMES), "plugin": ["damping"]})
    saved = _figures(monkeypatch)
    plot_record(ds, tmp_path)
    for name, fig in saved:
        for ax in fig.axes:
            if not ax.get_visible():
                continue
            assert UNIT.search(ax.get_ylabel()), (name, ax.get_ylabel())
            if ax.get_xlabel():
                assert UNIT.search(ax.get_xlabel()), (name, ax.get_xlabel())
    labels = [ax.get_ylabel() for n, f in saved if n == "outputs_damping.png" for ax in f.axes]
    assert "power [units not recorded]" in labels and "ratio [-]" in labels


def test_many_outputs_go_on_further_pages(tmp_path):
    from mjship.plots import plot_outputs

    t = np.arange(0.0, 5.0, 0.1)
    ds = xr.Dataset({f"out_x_v{i}": ("time", t * i, {"units": "m"}) for i in range(30)},
                    coords={"time": t})
    items = [(f"v{i}", f"out_x_v{i}") for i in range(30)]
    paths = plot_outputs(ds, "x", items, tmp_path / "outputs_x.png", per_page=12)
    assert [p.name for p in paths] == ["outputs_x.png", "outputs_x_2.png", "outputs_x_3.png"]
    assert all(p.exists() for p in paths)


def test_rao_plot_marks_dofs_zero_to_roundoff(tmp_path):
    """Head seas on the Wigley hull (symmetric): sway, roll and yaw are 0 to round-off."""
    from mjship.hydrodb import merge_complex_values
    from mjship.commands.rao import plot_rao

    nc = tmp_path / "rao.nc"
    assert main(["rao", str(ASSETS / "ships" / "wigley.toml"), "--omega", "0.5", "2.0", "4",
                 "--heading", "180", "--out", str(nc)]) == 0
    out = merge_complex_values(xr.open_dataset(nc, engine="h5netcdf").load())
    fig = plot_rao(out, tmp_path / "rao.png")
    assert (tmp_path / "rao.png").stat().st_size > 5000
    by_dof = {ax.get_title().split(":")[0]: ax for ax in fig.axes}
    for dof in ("Sway", "Roll", "Yaw"):
        ax = by_dof[dof]
        assert "0 to round-off" in ax.get_title()
        legend = [t.get_text() for t in ax.get_legend().get_texts()]
        assert legend and all("0 to round-off" in t for t in legend)
        assert ax.get_ylim()[1] >= 0.1         # not an autoscaled 1e-16 axis
    for dof in ("Heave", "Pitch"):
        assert "round-off" not in by_dof[dof].get_title()
    for ax in fig.axes:
        assert UNIT.search(ax.get_ylabel())


def _out(capsys, argv):
    assert main(argv) == 0
    return capsys.readouterr().out


def test_section_table_names_units(capsys):
    text = _out(capsys, ["section", "--circle", "2", "--omega", "1.0"])
    head = next(ln for ln in text.splitlines() if "A_33" in ln)
    for col in ("omega [rad/s]", "A_22 [kg/m]", "A_33 [kg/m]", "A_44 [kg m]", "A_24 [kg]",
                "B_22 [N s/m^2]", "B_33 [N s/m^2]", "B_44 [N s]", "B_24 [N s/m]"):
        assert col in head, (col, head)


def test_waves_spectrum_table_names_units(capsys):
    text = _out(capsys, ["waves", "spectrum", "--hs", "3", "--tp", "9"])
    rows = {ln.split()[0]: ln for ln in text.splitlines() if ln and not ln.startswith("#")}
    assert "m^2 s/rad" in text                       # the spectral density
    assert rows["m0"].endswith(" m^2") and rows["m2"].endswith(" m^2 (rad/s)^2")
    assert rows["hs"].endswith(" m") and rows["tz"].endswith(" s")
    assert rows["s_peak"].endswith(" m^2 s/rad")
    for k, ln in rows.items():
        if k != "spectrum":
            assert len(ln.split()) >= 3, ln          # a value and its unit


def test_decay_names_units(capsys, tmp_path):
    t = np.arange(0, 150, 0.05)
    w, z = 0.6, 0.03
    phi = np.radians(15) * np.exp(-z * w * t) * np.cos(w * np.sqrt(1 - z * z) * t)
    f = tmp_path / "decay.csv"
    np.savetxt(f, np.c_[t, phi], delimiter=",", header="time,roll", comments="")
    text = _out(capsys, ["decay", str(f)])
    assert re.search(r"b1 \[1/s\] = \S+", text) and re.search(r"b2 \[1/rad\] = \S+", text)
    assert re.search(r"a \[-\] = \S+", text)
    assert "give --c44 [N m/rad]" in text
    text = _out(capsys, ["decay", str(f), "--c44", "1e8", "--cubic"])
    assert re.search(r"B1 \[N m s/rad\] = \S+", text)
    assert re.search(r"B2 \[N m s\^2/rad\^2\] = \S+", text)
    assert re.search(r"B3 \[N m s\^3/rad\^3\] = \S+", text)
    assert re.search(r"b3 \[s/rad\^2\] = \S+", text)


def test_hydrostatics_table_names_units(capsys):
    text = _out(capsys, ["hydrostatics", str(ASSETS / "ships" / "box_barge.toml"),
                         "--heel", "0,10"])
    assert "GM_T 1.5556 m" in text and "KB 3.0000 m" in text
    assert re.search(r"C33\s+\S+ N/m\b", text) and re.search(r"C44\s+\S+ N m/rad", text)
    assert re.search(r"C55\s+\S+ N m/rad", text) and re.search(r"C34\s+\S+ N/rad", text)
    assert re.search(r"C43\s+\S+ N\b", text)
