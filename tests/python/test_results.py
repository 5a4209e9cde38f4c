"""The module's results equal the program's JSON and CSV, bit for bit (docs/python.md)."""
import csv
import io
import json
import os
import tomllib

import numpy as np
import pytest

import skateproof
from skateproof import _core
from conftest import run_cli, without_seconds

PAPER = "data/params/paper-section5.toml"


@pytest.mark.parametrize("params,extra", [
    (PAPER, []), (PAPER, ["--no-constants"]), ("data/params/proven-regime.toml", []),
    ("data/params/invalid/sign-change.toml", []), (PAPER, ["--tolerance", "0.05"])])
def test_certify_equals_cli_json(params, extra):
    code, out, _ = run_cli("certify", params, "--json", *extra)
    kw = {}
    if "--no-constants" in extra:
        kw["constants"] = False
    if "--tolerance" in extra:
        kw["tolerance"] = float(extra[extra.index("--tolerance") + 1])
    r = skateproof.certify(params, **kw)
    cli = json.loads(out)
    assert without_seconds(r.to_dict()) == without_seconds(cli)
    assert r.exit_code == code
    assert r.verdict == cli["verdict"]
    # seconds are there, keys and types as the program's
    assert set(r.to_dict()) == set(cli)


def test_certify_violated_is_a_result():
    r = skateproof.certify("data/params/invalid/sign-change.toml")
    assert r.verdict == "violated" and r.exit_code == 1
    assert r.det_Hg["witness"] is not None


def test_certify_dict_equals_file():
    with open(PAPER, "rb") as f:
        d = tomllib.load(f)
    a, b = skateproof.certify(d).to_dict(), skateproof.certify(PAPER).to_dict()
    assert a["params"] == "<params dict>" and b["params"] == PAPER
    a.pop("params"), b.pop("params")
    assert without_seconds(a) == without_seconds(b)


def test_certify_dict_of_numpy_values_equals_file():
    # a sweep's values are often numpy scalars and arrays: the same TOML, the same result
    with open(PAPER, "rb") as f:
        d = tomllib.load(f)
    t = d["transverse"]
    d["transverse"] = {**t, "eps3": np.float64(t["eps3"]), "mu": np.array(t["mu"]),
                       "sign_switch": np.bool_(t["sign_switch"])}
    a, b = skateproof.certify(d).to_dict(), skateproof.certify(PAPER).to_dict()
    a.pop("params"), b.pop("params")
    assert without_seconds(a) == without_seconds(b)


def test_done_when_line():
    assert skateproof.certify(PAPER).verdict == "certified"


def test_bounds_equals_cli_json():
    args = ["data/params/proven-regime.toml", "--reference", "data/bounds/proven-regime.toml"]
    code, out, _ = run_cli("bounds", *args, "--json")
    r = skateproof.bounds(args[0], args[2])
    assert r.hypothesis1 == "certified" and r.exit_code == code == 0
    assert without_seconds(r.to_dict()) == without_seconds(json.loads(out))
    assert r.regime == "proven"


def read_csv(text):
    lines = [ln for ln in text.splitlines() if not ln.startswith("#")]
    return list(csv.reader(lines))


def test_table_equals_cli_csv(tmp_path):
    code, _, _ = run_cli("table", "data/grids/small.toml", "--out", str(tmp_path))
    assert code == 0
    rows = read_csv((tmp_path / "small.csv").read_text())
    a = skateproof.table("data/grids/small.toml")
    assert rows[0] == list(a.dtype.names[:-1])
    assert len(rows) - 1 == len(a) > 0
    yn = {True: "yes", False: "no"}
    for want, got in zip(rows[1:], a):
        mine = [_core.shortest(got[k]) for k in ("eps1", "eps2", "eps3", "eps4", "eps5", "eps6")]
        mine += [str(got["mu"]), yn[bool(got["sign_switch"])], _core.shortest(got["eta_lo"]),
                 _core.shortest(got["eta_hi"]), yn[bool(got["condition_38"])], got["verdict"]]
        mine += ["" if np.isnan(got["L"]) else _core.lower(got["L"], 9)]
        mine += ["" if np.isnan(got[k]) else _core.upper(got[k], 9) for k in ("U", "max_abs_det")]
        mine += [str(got["boxes"])]
        assert mine == want
        assert float(want[0]) == got["eps1"]  # parameters exactly, bounds outward
        if want[12]:
            assert float(want[12]) <= got["L"] and float(want[13]) >= got["U"]


def test_map_equals_cli_csv(tmp_path):
    prefix = str(tmp_path / "small")
    code, _, _ = run_cli("map", "data/slices/small.toml", "--out", prefix, "--no-plots")
    assert code == 0
    rows = read_csv(open(prefix + ".csv").read())
    m = skateproof.map("data/slices/small.toml")
    assert rows[0] == list(m.dtype.names[:14])
    assert len(rows) - 1 == len(m) > 0
    for want, got in zip(rows[1:], m):
        for i, k in enumerate(("x_lo", "x_hi", "y_lo", "y_hi")):
            assert float(want[i]) == got[k]  # %.17g: exact
        assert want[4] == got["status"] and int(want[5]) == got["depth"]
        assert want[6] == (str(got["sign"]) if got["status"] == "transverse" else "")
        assert got["sign"] != 0 or got["status"] != "transverse"
        assert int(want[9]) == got["boxes"]
        for i, k in ((7, "margin_N"), (8, "det_lower")):
            assert want[i] == ("" if np.isnan(got[k]) else _core.lower(got[k], 9))
        for i, k in enumerate(("a1_pos", "a2_pos", "a1_neg", "a2_neg")):
            assert (want[10 + i] == "") == bool(np.isnan(got[k]))
            if want[10 + i]:
                assert float(want[10 + i]) == got[k]
    assert m.info["x"] and m.info["boxes"] > 0


def test_simulate_equals_cli_csv(tmp_path):
    scen = "data/scenarios/paper-section5.toml"
    code, out, _ = run_cli("simulate", scen, "--out", str(tmp_path), "--t-end", "16",
                           "--no-plots")
    assert code == 0
    text = (tmp_path / "timeseries.csv").read_text().splitlines()
    tr = skateproof.simulate(scen, t_end=16)
    names = [h.split(" [")[0] for h in text[0].split(",")]
    assert names == list(tr.data.dtype.names)
    assert len(text) - 1 == len(tr)
    rows = [ln.split(",") for ln in text[1:]]
    cols = list(zip(*rows))
    for j, n in enumerate(names):
        assert list(cols[j]) == ["%.12g" % v for v in tr.data[n]], n
    # both one-sided rows at each jump, marked as in the CSV
    jumps = np.flatnonzero(tr.side == -1)
    assert len(jumps) > 0
    assert np.all(tr.side[jumps + 1] == 1) and np.all(tr.t[jumps + 1] == tr.t[jumps])
    # the printed summary is the program's, but for its wall time
    assert tr.summary.splitlines()[2:] == out.splitlines()[2:]
    # the phases are the printout's table: the part that ran, up to t = 16 (the right-limit row
    # at 16 does not open a phase [16, 26) the run never entered)
    shown = [ln for ln in out.splitlines() if ln.startswith("[")]
    assert len(tr.phases) == len(shown) == 4
    for ph, ln in zip(tr.phases, shown):
        assert "[%5.1f, %5.1f)  %9.4f  %9.4f  %9.4f  %9.4f" % tuple(ph) == ln


def test_simulate_views_without_copy():
    tr = skateproof.simulate("data/scenarios/paper-section5.toml")
    assert tr.t_final == 70 and len(tr) > 7000
    isz = _core.sample_size
    assert tr.t.strides == (isz,) and tr.state.strides == (isz, 8)
    assert not tr.data.flags.owndata
    for view in (tr.t, tr.state, tr.controls, tr.side):
        assert np.shares_memory(view, tr.data)
    base = tr.data.__array_interface__["data"][0]
    assert tr.state.__array_interface__["data"][0] - base == tr.data.dtype.fields["x"][1]
    assert tr.state.shape == (len(tr), 16)
    np.testing.assert_array_equal(tr.state[:, 13], tr.data["eta_bar"])
    assert tr.units["tau_psi"] == "N m"
    # the arrays outlive the trajectory object
    t = tr.t
    del tr
    assert t[-1] == 70.0


def test_control_equals_cli_json():
    scen, state = "data/scenarios/paper-section5.toml", "data/examples/state.json"
    _, out, _ = run_cli("control", scen, "--state", state)
    assert skateproof.control(scen, state) == json.loads(out)
    with open(state) as f:
        assert skateproof.control(scen, json.load(f)) == json.loads(out)


def test_montecarlo_equals_cli(tmp_path):
    camp = "checks/campaigns/short-proven.toml"
    code, _, _ = run_cli("montecarlo", camp, "--out", str(tmp_path / "cli"))
    res = skateproof.montecarlo(camp, out=str(tmp_path / "py"))
    assert res.exit_code == code == 0
    with open(tmp_path / "cli" / "summary.json") as f:
        assert res.summary == json.load(f)
    for name in ("summary.json", "runs.csv"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
    assert len(res.runs) == 4 and list(res.runs["index"]) == [0, 1, 2, 3]
    # The refereeing columns are runs.csv's, run by run.
    with open(tmp_path / "cli" / "runs.csv") as f:
        rows = list(csv.DictReader(f))
    names = ("x4_tilde", "x5_tilde", "z_g", "g_tilde")
    for run, row in zip(res.runs, rows):
        assert int(row["run"]) == run["index"]
        assert int(row["referee_levels"]) == run["referee_levels"]
        assert int(row["referee_steps"]) == run["referee_steps"]
        assert [row["verdict_" + n] for n in names] == list(run["verdict"])
        for key in ("referee_ratio", "referee_error"):
            for q, n in enumerate(names):
                cell = row[key + "_" + n]
                assert (np.isnan(run[key][q]) if cell == "" else float(cell) == run[key][q])
    again = skateproof.montecarlo(camp)  # a temporary folder
    assert again.summary == res.summary
    np.testing.assert_array_equal(again.runs["observed"], res.runs["observed"])


def test_verify_certificate_equals_cli():
    cert = "proofs/certificates/paper-section5.cert"
    code, out, _ = run_cli("verify-certificate", cert, "--params", PAPER)
    r = skateproof.verify_certificate(cert, params=PAPER)
    assert code == 0 and r["valid"] and r["exit_code"] == 0
    assert f"{r['cases']} cases, {r['boxes']} boxes, |det H_g_bar| >= {r['L'].hex()}" in out
    bad = skateproof.verify_certificate("data/params/paper-section5.toml")
    assert not bad["valid"] and bad["exit_code"] == 2 and bad["reason"]


def test_verify_certificate_with_reference_equals_cli():
    cert, ref = "proofs/certificates/paper-section5.cert", "data/bounds/paper-section5.toml"
    code, out, _ = run_cli("verify-certificate", cert, "--params", PAPER, "--reference", ref)
    r = skateproof.verify_certificate(cert, params=PAPER, reference=ref)
    assert code == r["exit_code"] == 0 and r["reference_bound"]
    lim = r["limsups"]
    assert not lim["proven"] and lim["z_g"] is None  # Sec. V's eps5 is outside the regime
    assert f"kappa |eps5| <= {_core.upper(lim['kappa_eps5_upper'], 6)}: not below 1" in out
    assert f"limsup |x4~| <= {_core.upper(lim['x4_tilde'], 6)}" in out
    assert "bit for bit" in out


def test_check_regime_gate_equals_cli():
    files = ["data/params/proven-regime.toml", "data/params/invalid/outside-regime.toml"]
    code, out, _ = run_cli("check", *files)
    r = skateproof.check(files)
    assert r["exit_code"] == code == 1
    *lines, counts = out.splitlines()  # the CLI closes with "N ok, M FAIL, ..."
    assert [o["message"] for o in r["outcomes"]] == lines
    assert counts == "1 ok, 1 FAIL, 0 undecided, 0 bad input"
    assert all(o["kappa_eps5_upper"] is not None for o in r["outcomes"])


def test_check_equals_cli():
    files = [PAPER, "data/params/invalid/sign-change.toml"]
    code, out, _ = run_cli("check", *files, "--certificates", "proofs/certificates")
    r = skateproof.check(files, certificates="proofs/certificates")
    assert r["exit_code"] == code == 1
    *lines, counts = out.splitlines()  # the CLI closes with "N ok, M FAIL, ..."
    assert [o["message"] for o in r["outcomes"]] == lines
    assert counts == "1 ok, 1 FAIL, 0 undecided, 0 bad input"
