"""Bad input raises skateproof.InputError with the program's exit-2 line; internal errors are
RuntimeError; a dict's messages name it."""
import glob

import pytest

import skateproof
from conftest import run_cli

REG = "tests/fuzz/regressions"
SCEN = "data/scenarios/paper-section5.toml"


def cli_line(*args):
    code, _, err = run_cli(*args)
    assert code == 2, (args, code, err)
    lines = err.strip().splitlines()
    assert len(lines) == 1
    return lines[0]


CASES = [
    (("certify", "data/params/invalid/malformed.toml"),
     lambda: skateproof.certify("data/params/invalid/malformed.toml")),
    (("table", "checks/bad-grid.toml", "--out", "/tmp"),
     lambda: skateproof.table("checks/bad-grid.toml")),
    (("map", "checks/bad-slice.toml", "--no-plots", "--out", "/tmp/x"),
     lambda: skateproof.map("checks/bad-slice.toml")),
    (("certify", "data/params/no-such-file.toml"),
     lambda: skateproof.certify("data/params/no-such-file.toml")),
    (("bounds", "data/params/paper-section5.toml", "--reference", "checks/bad-grid.toml"),
     lambda: skateproof.bounds("data/params/paper-section5.toml", "checks/bad-grid.toml")),
    (("control", SCEN, "--state", "data/params/paper-section5.toml"),
     lambda: skateproof.control(SCEN, "data/params/paper-section5.toml")),
    (("montecarlo", "data/params/paper-section5.toml", "--out", "/tmp/never"),
     lambda: skateproof.montecarlo("data/params/paper-section5.toml")),
]
for kind, fn in (("params", "certify"), ("grid", "table"), ("slice", "map"),
                 ("scenario", "simulate")):
    for f in sorted(glob.glob(f"{REG}/{kind}/deep-*.toml")):
        extra = {"table": ["--out", "/tmp"], "map": ["--no-plots", "--out", "/tmp/x"],
                 "simulate": ["--no-plots", "--out", "/tmp/never"]}.get(fn, [])
        CASES.append(((fn, f, *extra), lambda fn=fn, f=f: getattr(skateproof, fn)(f)))


@pytest.mark.parametrize("args,call", CASES, ids=[" ".join(c[0][:2]) for c in CASES])
def test_bad_input_raises_the_cli_line(args, call):
    want = cli_line(*args)
    with pytest.raises(skateproof.InputError) as e:
        call()
    assert str(e.value) == want
    assert isinstance(e.value, ValueError)
    file, key, problem = e.value.file, e.value.key, e.value.problem
    assert want == f"{file}: {key}: {problem}"


def test_dict_messages_name_the_dict():
    with pytest.raises(skateproof.InputError) as e:
        skateproof.certify({"plant": {"m": "heavy"}})
    assert str(e.value) == "<params dict>: plant.m: expected a number"
    assert e.value.file == "<params dict>" and e.value.key == "plant.m"
    with pytest.raises(skateproof.InputError, match=r"^<params dict>: bogus: unknown key$"):
        skateproof.certify({"bogus": 1})
    with pytest.raises(skateproof.InputError, match=r"^<params dict>: plant.m: a Python object"):
        skateproof.certify({"plant": {"m": object()}})
    with pytest.raises(skateproof.InputError, match=r"^<state dict>: "):
        skateproof.control(SCEN, {"t": "soon"})


def test_options_are_checked_as_the_cli_does():
    _, _, err = run_cli("certify", "data/params/paper-section5.toml", "--tolerance", "0")
    assert "must be >= 1e-09 and <= 1, got 0" in err
    with pytest.raises(skateproof.InputError, match=r"^tolerance: must be a number >= 1e-09 "
                                                    r"and <= 1, got 0$"):
        skateproof.certify("data/params/paper-section5.toml", tolerance=0)
    with pytest.raises(skateproof.InputError, match="threads: must be a whole number"):
        skateproof.certify("data/params/paper-section5.toml", threads=-1)
    with pytest.raises(TypeError):
        skateproof.certify(42)


@pytest.mark.parametrize("in_worker", [False, True])
def test_internal_error_is_runtime_error_not_abort(in_worker):
    # The module's test hook throws std::logic_error (a bug, the program's exit 4), on the
    # caller's thread or on a long call's worker thread: a RuntimeError, and Python goes on.
    with pytest.raises(RuntimeError, match=r"^skateproof: internal error: boom$") as e:
        skateproof._core.test_internal_error("boom", in_worker)
    assert not isinstance(e.value, skateproof.InputError)
    assert skateproof.certify("data/params/paper-section5.toml").verdict == "certified"
