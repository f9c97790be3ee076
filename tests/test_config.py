"""The config loader (thesislib.config) and the config sections read by thesislib.simulate and
thesislib.figures: YAML 1.2 numbers, malformed or mis-shaped files, unknown keys at every level."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from thesislib import config, figures
from thesislib.config import ConfigError, Loader, load_config, loads
from thesislib.models.avalanche2d import Avalanche2DParams
from thesislib.simulate import run_names, run_params, simulations

ROOT = Path(__file__).resolve().parents[1]
CONFIGS = sorted((ROOT / "config").glob("*.yaml"))


@pytest.mark.parametrize(
    "text, value",
    [("1e-4", 1e-4), ("1.0e-4", 1e-4), ("2E5", 2e5), ("-3e+2", -300.0), ("+1e0", 1.0), (".5", 0.5),
     ("1.5", 1.5), ("7", 7), ("1_000", 1000)],
)
def test_numbers_are_read_as_yaml_1_2_reads_them(text, value):
    # PyYAML's YAML 1.1 rules read "1e-4" as the string "1e-4"; YAML 1.2 reads a float
    got = loads(f"x: {text}")["x"]
    assert got == value and type(got) is type(value)


def test_non_numbers_stay_strings():
    d = loads("a: 1.2.3\nb: e5\nc: 1e\nd: sand\n")
    assert d == {"a": "1.2.3", "b": "e5", "c": "1e", "d": "sand"}


@pytest.mark.parametrize("path", CONFIGS, ids=lambda p: p.name)
def test_the_repository_configs_read_as_before(path):
    # the YAML 1.2 floats change nothing in the committed configs
    assert load_config([str(path)]) == yaml.safe_load(path.read_text())
    assert yaml.load(path.read_text(), Loader=Loader) == yaml.safe_load(path.read_text())


def test_dt_max_1e_4_reaches_the_parameters_as_a_float(tmp_path):
    cfg = tmp_path / "c.yaml"
    cfg.write_text("ch03:\n  simulations:\n    defaults: {dt_max: 1e-4}\n    runs:\n      a: {t_end: 1.0}\n")
    p = Avalanche2DParams.from_dict(run_params(load_config([str(cfg)]), "avalanche2d", "a"))
    assert p.dt_max == 1e-4


def test_missing_file_is_one_line_naming_it(tmp_path):
    with pytest.raises(ConfigError, match=r"config file .*nope.yaml does not exist") as e:
        load_config([str(tmp_path / "nope.yaml")])
    assert "\n" not in str(e.value)
    with pytest.raises(ConfigError, match="is a directory"):
        load_config([str(tmp_path)])


def test_malformed_yaml_names_the_file_and_the_line(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("figures:\n  ch02:\n    n_points: [1, 2\n")
    with pytest.raises(ConfigError, match=r"bad.yaml: malformed YAML at line \d+, column \d+") as e:
        load_config([str(bad)])
    assert "\n" not in str(e.value)


@pytest.mark.parametrize(
    "text, match",
    [("- a\n- b\n", r"must be a mapping of sections"),
     ("figures: 3\n", r"figures: must be a mapping of chapters"),
     ("figures:\n  ch02: [1]\n", r"figures: ch02: must be a mapping of options"),
     ("ch03: 5\n", r"ch03: must be a mapping"),
     ("ch03:\n  simulations: [a]\n", r"ch03: simulations: must be a mapping"),
     ("ch03:\n  simulations:\n    defaults: 1\n", r"defaults: must be a mapping of parameters"),
     ("ch03:\n  simulations:\n    runs: [a, b]\n", r"runs: must be a mapping of run names"),
     ("ch03:\n  simulations:\n    runs:\n      a: 3\n", r"runs: a: must be a mapping of parameters")],
)
def test_yaml_of_the_wrong_shape_is_refused(tmp_path, text, match):
    f = tmp_path / "c.yaml"
    f.write_text(text)
    with pytest.raises(ConfigError, match=match):
        load_config([str(f)])


def test_an_empty_file_is_an_empty_config(tmp_path):
    f = tmp_path / "empty.yaml"
    f.write_text("# nothing\n")
    assert load_config([str(f)]) == {}


def test_simulations_default_typo_is_refused_naming_the_valid_keys():
    # `default:` (for `defaults:`) used to fall back in silence to the dataclass defaults: the 1000 x 300 grid
    cfg = {"ch03": {"simulations": {"default": {"nx": 50}, "runs": {"a": {}}}}}
    with pytest.raises(ConfigError, match=r"unknown key\(s\) \['default'\] under ch03: simulations:.*"
                                          r"valid: \['defaults', 'runs'\]"):
        run_params(cfg, "avalanche2d", "a")
    with pytest.raises(ConfigError, match="default"):
        run_names(cfg, "avalanche2d")


def test_undefined_run_names_the_defined_ones():
    cfg = {"ch03": {"simulations": {"runs": {"a": {}, "b": None}}}}
    with pytest.raises(ValueError, match=r"run 'c' is not defined .* \(defined: \['a', 'b'\]\)"):
        run_params(cfg, "avalanche2d", "c")
    assert run_params(cfg, "avalanche2d", "b") == {"name": "b"}


def test_simulations_lists_each_models_runs_in_registry_and_config_order():
    # the workflow's simulation jobs and table summary/paper_runs: (chapter, model, run) of every
    # `<chapter>: <section>: runs:` entry; a study's runs (listed by its own rule) are not among them
    cfg = {"ch05": {"simulations": {"runs": {"w2": {}, "w1": {}}}},
           "ch03": {"simulations": {"runs": {"b": {}, "a": None}},
                    "scheme_study": {"runs": {"ss": {}}}},
           "ch04": {"simulations_cone2d": {"runs": {"q10": {}}}}}
    got = simulations(cfg)
    assert sorted(got) == sorted([("ch03", "avalanche2d", "b"), ("ch03", "avalanche2d", "a"),
                                  ("ch04", "cone2d", "q10"), ("ch05", "rollwaves1d", "w2"),
                                  ("ch05", "rollwaves1d", "w1")])
    for chapter in ("ch03", "ch05"):  # config order within a model
        assert [r for c, _, r in got if c == chapter] == list(cfg[chapter]["simulations"]["runs"])
    assert simulations({}) == []
    with pytest.raises(ConfigError, match=r"unknown key\(s\) \['run'\] under ch05: simulations:"):
        simulations({"ch05": {"simulations": {"run": {"w": {}}}}})
    # the merged config/paper.yaml: as many runs as its `simulations*: runs:` sections name, counted
    # here without the registry (54: table summary/paper_runs)
    paper = load_config([str(ROOT / "config" / "config.yaml"), str(ROOT / "config" / "paper.yaml")])
    n = sum(len((sec or {}).get("runs") or {}) for ch in paper.values() if isinstance(ch, dict)
            for key, sec in ch.items() if key.startswith("simulations") and isinstance(sec, dict))
    assert len(simulations(paper)) == n == 54


def test_unknown_figure_options_and_chapters_are_refused():
    with pytest.raises(ValueError, match=r"unknown figure option\(s\) \['n_point'\] under figures: ch02:; "
                                         r"valid: \['n_points'\]"):
        figures.check_options({"figures": {"ch02": {"n_point": 10}}})
    with pytest.raises(ValueError, match=r"unknown chapter 'ch3' under figures:.*valid: \['ch02', 'ch03', 'ch05'\]"):
        figures.check_options({"figures": {"ch3": {"n_branch": 10}}})
    with pytest.raises(ValueError, match=r"figures: ch03: n_branch must be an integer >= 1, got 'many'"):
        figures.check_options({"figures": {"ch03": {"n_branch": "many"}}})
    with pytest.raises(ValueError, match=r"figures: ch03: Q_max_sand must be a finite number"):
        figures.check_options({"figures": {"ch03": {"Q_max_sand": True}}})
    figures.check_options({})
    figures.check_options({"figures": {"ch05": {"fig5_9_Q2_ratios": [0.5, 1.0], "phase_fmax_hz": 5}}})


@pytest.mark.parametrize("path", CONFIGS, ids=lambda p: p.name)
def test_the_repository_figure_options_are_all_known(path):
    figures.check_options(load_config([str(ROOT / "config/config.yaml"), str(path)]))


def test_scheme_study_runs_are_the_base_runs_with_the_switches_and_grid():
    """ch03: scheme_study: of config/config.yaml with config/scheme_study_default.yaml expands to runs
    ss_<base>_<scheme>_<grid> that thesislib simulate finds: the base run's entry, the overrides, the
    scheme's switches, the grid.  (config/config.yaml alone lists no study run: they are not part of
    the default workflow.)"""
    from thesislib.config import scheme_study_jobs

    assert scheme_study_jobs(load_config([str(ROOT / "config" / "config.yaml")])) == {}
    cfg = load_config([str(ROOT / "config" / "config.yaml"), str(ROOT / "config" / "scheme_study_default.yaml")])
    jobs = scheme_study_jobs(cfg)
    assert {n for n, j in jobs.items() if j[2] == "default"} == {
        f"ss_{b}_{s}_default" for b in ("qm16", "qm85") for s in ("rules", "slowoff", "heldoff", "kt")}
    d = run_params(cfg, "avalanche2d", "ss_qm16_kt_default")
    base = run_params(cfg, "avalanche2d", "qm16")
    assert d["schedule_gs"] == base["schedule_gs"] and d["probes"] == base["probes"]
    assert (d["held_face"], d["slow_face"], d["nx"], d["ny"], d["t_end"]) == (False, False, 250, 75, 200.0)
    p = Avalanche2DParams.from_dict(run_params(cfg, "avalanche2d", "ss_qm16_slowoff_default"))
    assert (p.held_face, p.slow_face) == (True, False)
    assert "ss_qm85_heldoff_default" in run_names(cfg, "avalanche2d")
    cfg2 = load_config([str(ROOT / "config" / "config.yaml"), str(ROOT / "config" / "scheme_study_2x.yaml")])
    assert run_params(cfg2, "avalanche2d", "ss_qm16_rules_2x")["nx"] == 500
    bad = {"ch03": {**cfg["ch03"], "scheme_study": {**cfg["ch03"]["scheme_study"],
                                                    "grids": {"default": {"qm16": ["nope"]}}}}}
    with pytest.raises(ConfigError, match="unknown scheme 'nope'"):
        scheme_study_jobs(bad)


def test_the_notebook_cell_timeout_comes_from_the_config():
    """notebook_cell_timeout_s (rule notebook, thesislib render-notebook --timeout): 1800 s by default,
    7200 s in config/paper.yaml (the thesis-grid creep check of the chapter-3 notebook); a value
    that is not a positive number is refused in one line naming the key."""
    assert config.notebook_timeout({}) == config.NOTEBOOK_TIMEOUT_DEFAULT_S == 1800.0
    assert config.notebook_timeout(config.load_config([str(ROOT / "config/config.yaml")])) == 1800.0
    paper = config.load_config([str(ROOT / "config/config.yaml"), str(ROOT / "config/paper.yaml")])
    assert config.notebook_timeout(paper) == 7200.0
    for bad in (0, -5, "long", True, float("nan")):
        with pytest.raises(config.ConfigError, match=r"notebook_cell_timeout_s must be a number of seconds > 0"):
            config.notebook_timeout({"notebook_cell_timeout_s": bad})
