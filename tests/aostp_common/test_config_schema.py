"""The one configuration schema (aostp_common.config_schema): every error kind is one
ConfigError naming file, key path and the expected unit/range; units and ranges sit in the
field metadata; every YAML file of the project loads through it; the shared constants are
defined once (cell_constants.yaml) and reach every loader; MassModel has no hidden alpha."""

from __future__ import annotations

import dataclasses
import shutil
import typing
from collections.abc import Callable, Mapping
from pathlib import Path

import pytest
import yaml

from aostp_common.config_schema import (
    CONSTANTS_FILE,
    CellConstants,
    ConfigError,
    Invalid,
    Range,
    build,
    cell_constants,
    check_instance,
    describe,
    load_cell_constants,
    setting,
)

REPO = Path(__file__).resolve().parents[2]
PACKAGES = REPO / "packages"


# -- a small schema of its own -----------------------------------------------------------------
@dataclasses.dataclass(frozen=True)
class Inner:
    gain: float = setting("1/s", Range(0.0, None, lo_open=True))
    mode: str = setting(choices=("a", "b"))


@dataclasses.dataclass(frozen=True)
class Outer:
    t_1: float = setting("s", shared="t_1_s")
    rate_hz: float = setting("Hz", Range(1.0, 1000.0), key="timing.rate_hz")
    count: int = setting("", Range(1, None), key="timing.count")
    limits: tuple[float, float, float] = setting("N m", Range(0.0, None, lo_open=True))
    inner: Inner = setting()
    table: Mapping[int, bool] = setting(keys=(1, 2))
    extra: str = setting(optional=True, default="none")

    def check_config(self) -> None:
        if self.count > 10 and self.inner.mode == "a":
            raise Invalid("count", "must be <= 10 in mode 'a'")


GOOD = {"timing": {"rate_hz": 500.0, "count": 3}, "limits": [1.0, 2.0, 3.0],
        "inner": {"gain": 2.0, "mode": "a"}, "table": {1: True, 2: False}}


def _broken(change: Callable[[dict], None]) -> dict:
    data = yaml.safe_load(yaml.safe_dump(GOOD))
    change(data)
    return data


def test_a_good_mapping_builds_the_tree_with_the_shared_constant() -> None:
    out = build(Outer, GOOD, root="demo", source="demo.yaml")
    assert out.t_1 == cell_constants().t_1_s
    assert out.rate_hz == 500.0 and out.count == 3
    assert out.limits == (1.0, 2.0, 3.0) and isinstance(out.limits, tuple)
    assert out.inner == Inner(2.0, "a") and dict(out.table) == {1: True, 2: False}
    assert out.extra == "none"
    other = dataclasses.replace(cell_constants(), t_1_s=0.3)
    assert build(Outer, GOOD, constants=other).t_1 == 0.3


@pytest.mark.parametrize(("change", "path", "expected"), [
    # unknown keys, at the top, in a dotted section and in a nested dataclass
    (lambda d: d.update(speed=1.0), "demo.speed", "is not a known parameter"),
    (lambda d: d["timing"].update(jitter=1), "demo.timing.jitter", "is not a known parameter"),
    (lambda d: d["inner"].update(gian=1), "demo.inner.gian", "is not a known parameter"),
    # missing keys
    (lambda d: d["timing"].pop("count"), "demo.timing.count",
     r"is missing \(expected an integer in \[1, inf\)\)"),
    (lambda d: d.pop("inner"), "demo.inner", "is missing"),
    # wrong types
    (lambda d: d["timing"].update(count=2.5), "demo.timing.count", "must be an integer"),
    (lambda d: d["timing"].update(rate_hz="fast"), "demo.timing.rate_hz",
     r"must be a number in \[1, 1000\] \[Hz\], got 'fast'"),
    (lambda d: d["timing"].update(rate_hz=True), "demo.timing.rate_hz", "must be a number"),
    (lambda d: d.update(limits=[1.0, 2.0]), "demo.limits",
     r"must be a list of 3 numbers in \(0, inf\) \[N m\]"),
    (lambda d: d.update(limits=[1.0, "x", 3.0]), r"demo.limits\[1\]", "must be a number"),
    (lambda d: d.update(inner=[1, 2]), "demo.inner", "must be a mapping"),
    (lambda d: d["table"].update({1: "yes"}), "demo.table.1", "must be true or false"),
    # out of range / not a choice
    (lambda d: d["timing"].update(rate_hz=2000.0), "demo.timing.rate_hz",
     r"must be a number in \[1, 1000\] \[Hz\], got 2000"),
    (lambda d: d["inner"].update(gain=0.0), "demo.inner.gain",
     r"must be a number in \(0, inf\) \[1/s\], got 0.0"),
    (lambda d: d.update(limits=[1.0, 2.0, -3.0]), r"demo.limits\[2\]",
     r"must be a number in \(0, inf\) \[N m\], got -3.0"),
    (lambda d: d["inner"].update(mode="c"), "demo.inner.mode", "must be one of 'a', 'b'"),
    (lambda d: d["table"].pop(2), "demo.table", "must have every key 1, 2; missing 2"),
    (lambda d: d["table"].update({3: True}), "demo.table", "has the key 3"),
    # a shared constant repeated in the file
    (lambda d: d.update(t_1=0.2), "demo.t_1", "is a shared constant, defined once as 't_1_s' "
     "in cell_constants.yaml"),
    # a rule between fields (check_config)
    (lambda d: d["timing"].update(count=11), "demo.timing.count", "must be <= 10 in mode 'a'"),
])
def test_each_error_kind_is_one_config_error_naming_file_and_key(change, path, expected) -> None:
    with pytest.raises(ConfigError, match=rf"config parameter '{path}' {expected}") as info:
        build(Outer, _broken(change), root="demo", source="/some/where/demo.yaml")
    assert type(info.value) is ConfigError and isinstance(info.value, ValueError)
    assert str(info.value).endswith("(/some/where/demo.yaml)")


def test_file_problems(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="missing"):
        load_cell_constants(tmp_path / "nope.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("t_1_s: [unclosed\n")
    with pytest.raises(ConfigError, match="not valid YAML"):
        load_cell_constants(bad)
    bad.write_text("- 1\n- 2\n")
    with pytest.raises(ConfigError, match="must hold a mapping"):
        load_cell_constants(bad)


def test_check_instance_applies_the_schema_to_objects_built_in_code() -> None:
    good = build(Outer, GOOD)
    check_instance(good, root="demo")
    with pytest.raises(ConfigError, match=r"'demo.inner.gain' must be a number in \(0, inf\)"):
        check_instance(dataclasses.replace(good, inner=Inner(-1.0, "a")), root="demo")
    from aostp_planner.config import default_config

    config = default_config()
    with pytest.raises(ConfigError, match=r"'limits.tau_max\[2\]'"):
        config.with_limits(tau_max=(1.0, 2.0, -3.0))
    with pytest.raises(ConfigError, match=r"'problem.weights.k_t' and 'k_e' must sum to 1"):
        config.with_problem(k_t=0.5)
    with pytest.raises(ConfigError, match=r"'problem.chance.alpha_tau' must be a number in "
                                          r"\(0, 1\)"):
        config.with_problem(alpha_tau=1.0)


# -- metadata -----------------------------------------------------------------------------------
def _schema_classes() -> list[type]:
    from aostp_estimator.config import EstimatorConfig
    from aostp_planner.config import AostpConfig
    from aostp_planner.database.spec import GridsFile
    from baggage_cell_sim.cycle import CellConfig
    from baggage_cell_sim.flights import CheckinConfig

    roots: list[type] = [CellConstants, EstimatorConfig, GridsFile, CellConfig, CheckinConfig,
                         *(typing.get_type_hints(AostpConfig)[f.name]
                           for f in dataclasses.fields(AostpConfig))]
    seen: list[type] = []

    def walk(tp) -> None:
        for arg in typing.get_args(tp):
            walk(arg)
        if dataclasses.is_dataclass(tp) and tp not in seen:
            seen.append(tp)
            for f in dataclasses.fields(tp):
                walk(typing.get_type_hints(tp)[f.name])

    for root in roots:
        walk(root)
    return seen


def test_every_field_of_every_schema_carries_unit_and_range() -> None:
    classes = _schema_classes()
    assert len(classes) >= 20
    for cls in classes:
        for f in dataclasses.fields(cls):
            assert "unit" in f.metadata and "range" in f.metadata, f"{cls.__name__}.{f.name}"
            rng = f.metadata["range"]
            assert rng is None or isinstance(rng, Range), f"{cls.__name__}.{f.name}"


def test_units_and_ranges_of_the_shared_constants() -> None:
    meta = {f.name: f.metadata for f in dataclasses.fields(CellConstants)}
    assert meta["t_1_s"]["unit"] == "s" and meta["t_1_s"]["range"][:2] == (0, None)
    assert meta["t_1_s"]["range"].lo_open
    assert meta["prior_mean_kg"]["unit"] == "kg" and meta["prior_sigma_kg"]["unit"] == "kg"
    assert meta["pickup_dwell_s"]["unit"] == "s"
    assert meta["u_max_v"]["unit"] == "V" and meta["max_mass_kg"]["unit"] == "kg"
    assert meta["alpha"]["range"] == Range(0.0, 1.0, True, True)
    assert str(meta["alpha"]["range"]) == "(0, 1)"
    assert describe(float, meta["u_max_v"]) == "a number in (0, inf) [V]"


def test_units_of_loader_fields() -> None:
    from aostp_estimator.config import MassEstimatorConfig
    from aostp_planner.config import Limits, RobotParameters
    from baggage_cell_sim.controller import StopSettings

    unit = lambda cls, name: {f.name: f.metadata for f in dataclasses.fields(cls)}[name]  # noqa
    assert unit(RobotParameters, "m_G2")["unit"] == "kg"
    assert unit(RobotParameters, "u_max")["shared"] == "u_max_v"
    assert unit(Limits, "tau_max")["unit"] == "N m"
    assert unit(MassEstimatorConfig, "window_samples")["range"] == Range(3, None)
    assert unit(MassEstimatorConfig, "window_samples")["key"] == "filter.window_samples"
    assert unit(StopSettings, "brake_gain")["unit"] == "1/s"


# -- every YAML file of the project --------------------------------------------------------------
def _loaders() -> dict[str, Callable[[Path], object]]:
    from aostp_bench.control_effort_gains import load_control_effort_config
    from aostp_bench.equal_guarantee import load_equal_guarantee_config
    from aostp_bench.study_as_published import load_as_published_config
    from aostp_bench.study_branches import load_branches_config
    from aostp_bench.study_families import load_families_config
    from aostp_bench.study_variants import load_variants_config
    from aostp_estimator.config import load_estimator_config
    from aostp_planner.config import load_config
    from aostp_planner.database.jump_curves import load_jump_curve_config
    from aostp_planner.database.spec import load_grids
    from aostp_planner.measured_state import load_settings as load_measured_state
    from aostp_planner.uniform_route import load_planner_settings
    from baggage_cell_sim.cycle import load_cell_config
    from baggage_cell_sim.flights import load_checkin_config

    planner = lambda path: load_config(path.parent)  # noqa: E731
    return {
        "aostp_common/aostp_common/config/cell_constants.yaml": load_cell_constants,
        "aostp_planner/aostp_planner/config/robot.yaml": planner,
        "aostp_planner/aostp_planner/config/limits.yaml": planner,
        "aostp_planner/aostp_planner/config/problem.yaml": planner,
        "aostp_planner/aostp_planner/config/grids.yaml": load_grids,
        "aostp_planner/aostp_planner/config/jump_curves.yaml": load_jump_curve_config,
        "aostp_planner/aostp_planner/config/measured_state.yaml": load_measured_state,
        "aostp_planner/aostp_planner/config/planner.yaml": load_planner_settings,
        "aostp_estimator/aostp_estimator/config/estimator.yaml": load_estimator_config,
        "baggage_cell_sim/baggage_cell_sim/config/cell.yaml": load_cell_config,
        "baggage_cell_sim/baggage_cell_sim/config/checkin.yaml": load_checkin_config,
        "aostp_bench/aostp_bench/config/equal_guarantee.yaml": load_equal_guarantee_config,
        "aostp_bench/aostp_bench/config/variants.yaml": load_variants_config,
        "aostp_bench/aostp_bench/config/families.yaml": load_families_config,
        "aostp_bench/aostp_bench/config/control_effort.yaml": load_control_effort_config,
        "aostp_bench/aostp_bench/config/as_published.yaml": load_as_published_config,
        "aostp_bench/aostp_bench/config/branches.yaml": load_branches_config,
    }


def _project_yaml_files() -> list[str]:
    return sorted(str(p.relative_to(PACKAGES)) for p in PACKAGES.rglob("*.yaml")
                  if "build" not in p.relative_to(PACKAGES).parts)


def test_every_yaml_file_of_the_project_has_a_schema_loader_and_loads() -> None:
    loaders = _loaders()
    assert _project_yaml_files() == sorted(loaders), "a YAML file without a schema loader"
    for rel, loader in loaders.items():
        assert loader(PACKAGES / rel) is not None, rel


@pytest.mark.parametrize("rel", [
    "aostp_common/aostp_common/config/cell_constants.yaml",
    "aostp_planner/aostp_planner/config/robot.yaml",
    "aostp_planner/aostp_planner/config/limits.yaml",
    "aostp_planner/aostp_planner/config/problem.yaml",
    "aostp_planner/aostp_planner/config/grids.yaml",
    "aostp_planner/aostp_planner/config/jump_curves.yaml",
    "aostp_planner/aostp_planner/config/measured_state.yaml",
    "aostp_planner/aostp_planner/config/planner.yaml",
    "aostp_estimator/aostp_estimator/config/estimator.yaml",
    "baggage_cell_sim/baggage_cell_sim/config/cell.yaml",
    "baggage_cell_sim/baggage_cell_sim/config/checkin.yaml",
])
def test_an_unknown_key_in_any_project_file_names_that_file(tmp_path: Path, rel: str) -> None:
    source = PACKAGES / rel
    folder = tmp_path / "config"
    shutil.copytree(source.parent, folder)
    target = folder / source.name
    target.write_text(target.read_text() + "\nsurplus_key: 1\n")
    with pytest.raises(ConfigError, match=rf"'\w+\.surplus_key' is not a known parameter.*"
                                          rf"{target.name}\)"):
        _loaders()[rel](target)


# -- the shared constants: defined once, read everywhere ------------------------------------------
SHARED_VALUES = {"t_1_s": 0.2, "prior_mean_kg": 7.5, "prior_sigma_kg": 2.5,
                 "pickup_dwell_s": 1.25, "u_max_v": 7.5, "max_mass_kg": 15.0,
                 "flight_weight_max_kg": 50.0, "alpha": 0.9973, "diagnostics_period_s": 1.0}


def test_the_shared_constants_are_the_dissertations() -> None:
    assert dataclasses.asdict(cell_constants()) == SHARED_VALUES
    assert yaml.safe_load(CONSTANTS_FILE.read_text()) == SHARED_VALUES


def test_no_other_yaml_file_repeats_a_shared_constant() -> None:
    """No key of another file is named like a shared constant or its old names."""
    old_names = {"t_1", "t_1_s", "prior_mean", "prior_sigma", "pickup_dwell_s", "u_max",
                 "u_max_v", "max_mass_kg", "alpha_tau", "mean", "sigma"} | set(SHARED_VALUES)

    def keys(node) -> set[str]:
        if isinstance(node, dict):
            return {str(k) for k in node} | set().union(*(keys(v) for v in node.values()))
        if isinstance(node, list):
            return set().union(*(keys(v) for v in node))
        return set()

    for rel in _project_yaml_files():
        if rel.endswith("cell_constants.yaml"):
            continue
        repeated = keys(yaml.safe_load((PACKAGES / rel).read_text())) & old_names
        assert not repeated, f"{rel} repeats {sorted(repeated)}"


def test_every_loader_takes_the_shared_constants_from_one_place() -> None:
    from aostp_estimator.config import load_estimator_config
    from aostp_planner.config import load_config
    from aostp_planner.database.spec import load_grids
    from baggage_cell_sim.cycle import load_cell_config
    from baggage_cell_sim.flights import load_checkin_config

    other = CellConstants(t_1_s=0.3, prior_mean_kg=8.0, prior_sigma_kg=2.0,
                          pickup_dwell_s=1.5, u_max_v=7.0, max_mass_kg=16.0,
                          flight_weight_max_kg=40.0, alpha=0.99)
    planner = load_config(constants=other)
    nominal = planner.problem.nominal
    assert (nominal.t_1, nominal.prior_mean, nominal.prior_sigma) == (0.3, 8.0, 2.0)
    assert planner.robot.u_max == 7.0 and planner.problem.alpha_tau == 0.99
    est = load_estimator_config(constants=other)
    assert (est.mass_estimator.t_1, est.mass_estimator.prior_mean,
            est.mass_estimator.prior_sigma) == (0.3, 8.0, 2.0)
    assert est.flight_statistics.max_weight == 40.0
    assert (est.flight_statistics.prior_mean, est.flight_statistics.prior_sigma) == (8.0, 2.0)
    cell = load_cell_config(constants=other)
    assert (cell.cycle.t_1_s, cell.cycle.pickup_dwell_s, cell.controller.u_max) == \
        (0.3, 1.5, 7.0)
    checkin = load_checkin_config(constants=other)
    assert checkin.max_mass_kg == 16.0
    assert (checkin.categories[3].mean_kg, checkin.categories[3].sigma_kg) == (8.0, 2.0)
    assert checkin.categories[1].mean_kg == 8.5          # its own value stays
    grids = load_grids(constants=other)
    assert (grids[5].reference.mass_mean, grids[5].reference.t_1) == (8.0, 0.3)
    assert dict(grids[7].fixed) == {"mass_mean": 8.0, "mass_sigma": 2.0}


def test_default_hashes_and_fingerprints_do_not_depend_on_where_a_value_is_written() -> None:
    """The solver cache key and the database fingerprints hash the loaded values; these are
    the values of before the move of the constants into cell_constants.yaml."""
    from aostp_planner.config import default_config
    from aostp_planner.database.spec import default_grids

    config = default_config()
    assert config.codegen_hash().startswith("6f41196b3e0bde4a")
    assert config.problem_hash().startswith("61643ae61fca4053")
    # the grid fingerprints leave the build settings out (they say how, not what is built)
    assert {k: g.fingerprint()[:16] for k, g in default_grids().items()} == {
        2: "c5b7e229b9e6a27c", 4: "9a6e5f1ef902d11c", 5: "3817a10953e5275f",
        6: "c9a26586ff693fcc", 7: "62a0b51c5a3da67d"}


# -- MassModel -------------------------------------------------------------------------------------
def test_mass_model_has_no_hidden_alpha() -> None:
    from aostp_planner.config import default_config
    from aostp_planner.mass_model import MassModel

    assert all(f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING
               for f in dataclasses.fields(MassModel))
    with pytest.raises(TypeError):
        MassModel(7.5, 2.5)  # type: ignore[call-arg]
    config = default_config()
    mass = config.mass_model(7.5, 2.5)
    assert mass == MassModel(7.5, 2.5, "normal", 0.9973)
    assert mass == MassModel(7.5, 2.5, config.problem.distribution, config.problem.alpha_tau)
    assert mass.alpha == cell_constants().alpha == config.problem.alpha_tau
    assert config.mass_model(3.0) == MassModel(3.0, 0.0, "normal", 0.9973)
    assert config.mass_model(3.0, 1.0, "uniform").distribution == "uniform"
    other = load_config_with_alpha(0.95)
    assert other.mass_model(7.5, 2.5).alpha == 0.95


def load_config_with_alpha(alpha: float):
    from aostp_planner.config import load_config

    return load_config(constants=dataclasses.replace(cell_constants(), alpha=alpha))
