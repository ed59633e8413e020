"""`mjship hydrostatics` command."""
import json

import numpy as np
import pytest

from mjship.cli import main
from mjship.assets_path import asset_root

BOX = asset_root() / "ships" / "box_barge.toml"


def test_cli_json_box_barge(capsys):
    assert main(["hydrostatics", str(BOX), "--heel", "0:90:30", "--json"]) == 0
    res = json.loads(capsys.readouterr().out)
    u = res["upright"]
    L, B, T, KG = 100.0, 16.0, 6.0, 5.0
    assert u["gm_t"] == pytest.approx(T / 2 + B ** 2 / (12 * T) - KG, rel=1e-12)
    assert u["volume"] == pytest.approx(L * B * T, rel=1e-12)
    g = res["gz_curve"]
    assert g["heel_deg"] == [0.0, 30.0, 60.0, 90.0]
    assert g["draft"][-1] is None                       # undefined at 90 deg: strict JSON null
    C = np.array(res["stiffness_about_G"])
    assert C[3, 3] == pytest.approx(1025 * 9.81 * L * B * T * u["gm_t"], rel=1e-12)


def test_cli_table_and_bad_heel(capsys):
    assert main(["hydrostatics", str(BOX), "--heel", "0,10"]) == 0
    out = capsys.readouterr().out
    assert "GM_T 1.5556 m" in out and "GZ curve" in out
    assert main(["hydrostatics", str(BOX), "--heel", "0:x"]) == 2
    assert "--heel" in capsys.readouterr().err
