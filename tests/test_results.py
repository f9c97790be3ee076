"""Result files as self-describing NetCDF (thesislib.results): a written run reads back bit for
bit with its dtypes, every variable and coordinate carries CF units and a long name, and the
run's records are global attributes."""

from __future__ import annotations

import json

import numpy as np
import pytest
import xarray as xr

from thesislib import results
from thesislib.models import avalanche2d as av
from thesislib.models import cone
from thesislib.models import rollwaves1d as rw1


def _runs():
    return {
        "avalanche2d": (av, av.Avalanche2DParams.from_dict({
            "material": "sand", "zeta_deg": 32.0, "Lx": 0.3, "Ly": 0.2, "nx": 30, "ny": 20, "x0": 0.06,
            "schedule_gs": [[0, 40]], "t_end": 0.4, "output_times": [0.2, 0.4], "probes": [[0.1, 0.0], [0.12, 0.02]],
            "name": "tiny"})),
        "cone": (cone, cone.ConeParams.from_dict({"Q_cm3s": 37, "nr": 200, "t_end": 0.4, "output_times": [0.2, 0.4],
                                                  "output_dtype": "float32"})),
        "rollwaves1d": (rw1, rw1.RollWaves1DParams(nx=200, Lx=1.0, t_end=0.6, output_times=(0.3, 0.6), tracer_t=0.2,
                                                   tracer_x=(0.2, 0.3), particles_x=(0.1,), probes=(0.5, 0.7),
                                                   spacetime_start=0.1, spacetime_every=0.1, spacetime_x=(0.4, 1.0))),
    }


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    out = {}
    for name, (mod, p) in _runs().items():
        path = tmp_path_factory.mktemp(name) / f"{name}.nc"
        res = mod.run(p, out=path, progress=False)
        out[name] = (mod, p, res, path)
    return out


@pytest.mark.parametrize("name", ["avalanche2d", "cone", "rollwaves1d"])
def test_round_trip_is_bit_for_bit_with_dtypes(written, name):
    mod, p, res, path = written[name]
    back = results.load(path)
    arrays = {k: v for k, v in res.items() if isinstance(v, np.ndarray)}
    assert sorted(k for k in back if k != "info") == sorted(arrays)
    for k, a in arrays.items():
        assert back[k].dtype == a.dtype, k
        assert back[k].shape == a.shape, k
        assert np.array_equal(back[k], a, equal_nan=True), k
    assert back["info"] == json.loads(res["params"])
    assert back["info"]["params"] == p.to_json()
    assert mod.load(path)["info"]["nsteps"] == res["info"]["nsteps"]


@pytest.mark.parametrize("name", ["avalanche2d", "cone", "rollwaves1d"])
def test_file_is_self_describing(written, name):
    mod, p, res, path = written[name]
    with xr.open_dataset(path) as ds:
        for n, v in ds.variables.items():
            assert "units" in v.attrs and v.attrs["long_name"], n
        assert "time" in ds.dims and ds["time"].attrs["units"] == "s"
        assert json.loads(ds.attrs["params"]) == p.to_json()
        assert ds.attrs["thesislib_version"] and ds.attrs["git_revision"]
        assert np.array_equal(ds["time"].values, res["t"])
    ds2 = results.open_dataset(path)
    assert set(ds2.data_vars) == set(xr.open_dataset(path).data_vars)


def test_named_dimensions_of_each_model(written):
    ds = results.open_dataset(written["avalanche2d"][3])
    assert ds["h"].dims == ("time", "x", "y") and ds["h"].attrs["units"] == "m"
    assert ds["probe_hu"].dims == ("probe_time", "probe") and ds["probe_hu"].attrs["units"] == "m2 s-1"
    ds = results.open_dataset(written["cone"][3])
    assert ds["h"].dims == ("time", "r") and ds["h"].dtype == np.float32
    assert ds["diag_Fr_min"].dims == ("diag_time",)
    ds = results.open_dataset(written["rollwaves1d"][3])
    assert ds["phi"].dims == ("time", "x") and ds["phi"].attrs["units"] == "1"
    assert ds["probe_u"].dims == ("probe_time", "probe") and ds["probe_u"].attrs["units"] == "m s-1"
    # the stacked result array is the parts in order: frames[:, 1] is hu
    assert np.array_equal(ds["hu"].values, written["rollwaves1d"][2]["frames"][:, 1])


def test_write_is_atomic_and_refuses_undescribed_arrays(tmp_path):
    out = tmp_path / "r.nc"
    with pytest.raises(KeyError, match="schema"):
        results.write(out, {"x": np.zeros(3), "mystery": np.zeros(2)}, {"params": {}},
                      {"x": results.Var(("x",), "m", "position")})
    assert not out.exists() and list(tmp_path.iterdir()) == []


def test_result_path_and_missing_run(tmp_path, monkeypatch):
    monkeypatch.setenv("THESISLIB_ROOT", str(tmp_path))
    assert results.SUFFIX == ".nc"
    assert str(results.result_path("ch04", "cone", "q37", relative=True)) == "results/ch04/cone/q37.nc"
    with pytest.raises(results.MissingResultError, match="snakemake results/ch04/cone/q37.nc"):
        results.load_run("ch04", "cone", "q37")


def test_revision_ignores_only_the_named_files(tmp_path):
    """results.revision_of: -dirty with a changed tracked file, unless that file is ignored (a committed
    summary being remade, removed first by Snakemake); another change still counts."""
    import subprocess

    from thesislib import results

    def git(*a):
        subprocess.run(["git", "-C", str(tmp_path), *a], check=True, capture_output=True)

    git("init", "-q")
    (tmp_path / "reproduced").mkdir()
    (tmp_path / "reproduced" / "s.csv").write_text("a\n")
    (tmp_path / "code.py").write_text("x = 1\n")
    git("add", "-A")
    git("-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "init")
    rev = results.revision_of(tmp_path)
    assert len(rev) == 40
    (tmp_path / "reproduced" / "s.csv").unlink()
    assert results.revision_of(tmp_path) == rev + "-dirty"
    assert results.revision_of(tmp_path, ignore=["reproduced/s.csv"]) == rev
    assert results.revision_of(tmp_path, ignore=[tmp_path / "reproduced" / "s.csv"]) == rev
    assert results.revision_of(tmp_path, ignore=["/elsewhere/s.csv"]) == rev + "-dirty"
    # a simulation's result: a summary under reproduced/ does not count, a source change does
    assert results.revision_of(tmp_path, ignore=results.RESULT_REVISION_IGNORE) == rev
    (tmp_path / "code.py").write_text("x = 2\n")
    assert results.revision_of(tmp_path, ignore=["reproduced/s.csv"]) == rev + "-dirty"
    assert results.revision_of(tmp_path, ignore=results.RESULT_REVISION_IGNORE) == rev + "-dirty"
