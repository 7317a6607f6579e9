"""Database variants (section 8.3): k_t / k_e, t_1 and axes replaced, their own hash, clear
errors for bad values, and the ``aostp db build`` / ``jumps`` options."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import pytest

from aostp_planner.config import default_config
from aostp_planner.database.spec import default_grids
from aostp_planner.database.storage import DatabaseError, database_hash, load_database
from aostp_planner.database.variants import (
    add_variant_arguments,
    from_arguments,
    make_variant,
    parse_axis,
    variant_config,
    variant_spec,
)
from aostp_planner.errors import InputError


def test_k_t_sets_k_e_to_one_minus_k_t_and_t_1_both_places() -> None:
    base, spec = default_config(), default_grids()[5]
    config, vspec = make_variant(base, spec, k_t=0.99, t_1=0.05)
    assert config.problem.k_t == 0.99
    assert math.isclose(config.problem.k_e, 0.01, rel_tol=1e-9)
    assert config.problem.nominal.t_1 == 0.05 == vspec.reference.t_1
    assert base.problem.k_t == 0.9 and spec.reference.t_1 == 0.2   # the originals unchanged
    assert vspec.axes == spec.axes and vspec.build == spec.build


def test_every_change_gives_another_database_hash() -> None:
    base, spec = default_config(), default_grids()[5]
    hashes = {database_hash(base, spec),
              database_hash(*make_variant(base, spec, k_t=0.99)),
              database_hash(*make_variant(base, spec, t_1=0.05)),
              database_hash(*make_variant(base, spec, k_t=0.99, t_1=0.05)),
              database_hash(*make_variant(base, spec,
                                          axes={"mass_sigma": (0.04, 0.04, 0.01)}))}
    assert len(hashes) == 5
    # the shipped values themselves give the shipped hash
    assert database_hash(*make_variant(base, spec, k_t=0.9, t_1=0.2)) == database_hash(base,
                                                                                    spec)
    assert variant_config(base) is base


def test_axis_override_replaces_one_axis() -> None:
    spec = variant_spec(default_grids()[4], axes={"mass_sigma": (1.5, 2.4, 0.1)})
    names = spec.axis_names
    sigma = spec.axes[names.index("mass_sigma")]
    assert sigma.size == 10 and sigma.values[0] == 1.5
    assert spec.axes[names.index("mass_mean")] == default_grids()[4].axes[0]
    assert spec.size == 10 * default_grids()[4].axes[0].size


@pytest.mark.parametrize("kwargs, words", [
    ({"k_t": 1.5}, "k_t must lie in (0, 1]"),
    ({"k_t": 0.0}, "k_t must lie in (0, 1]"),
    ({"k_t": float("nan")}, "k_t"),
    ({"t_1": -0.1}, "t_1 must lie in"),
    ({"t_1": 2.0}, "t_1 must lie in"),
    ({"axes": {"mass": (0.1, 1.0, 0.1)}}, "no axis mass"),
    ({"axes": {"mass_mean": (9.0, 6.0, 0.1)}}, "stop >= start"),
    ({"axes": {"mass_mean": (6.0, 9.0, 0.0)}}, "step > 0"),
])
def test_bad_values_give_one_clear_error(kwargs, words) -> None:
    with pytest.raises(InputError) as err:
        make_variant(default_config(), default_grids()[4], **kwargs)
    assert words in str(err.value)


def test_axis_option_parsing() -> None:
    assert parse_axis("mass_sigma=1.5:2.4:0.1") == ("mass_sigma", (1.5, 2.4, 0.1))
    for bad in ("mass_sigma", "mass_sigma=1:2", "mass_sigma=a:b:c"):
        with pytest.raises(InputError, match="NAME=START:STOP:STEP"):
            parse_axis(bad)
    parser = argparse.ArgumentParser()
    add_variant_arguments(parser)
    args = parser.parse_args(["--k-t", "0.99", "--t1", "0.05", "--axis",
                              "mass_sigma=0.04:0.04:0.01"])
    config, spec = from_arguments(args, default_config(), default_grids()[5])
    assert config.problem.k_t == 0.99 and spec.reference.t_1 == 0.05 and spec.shape[1] == 1


def test_a_database_loads_only_under_its_own_variant(tiny, tiny_file: Path) -> None:
    spec, _, _ = tiny
    load_database(tiny_file, spec, default_config())
    config, vspec = make_variant(default_config(), spec, k_t=0.99)
    with pytest.raises(DatabaseError, match="another problem definition"):
        load_database(tiny_file, vspec, config)


def test_cli_refuses_a_variant_without_output(capsys) -> None:
    from aostp_planner.cli.main import main

    assert main(["db", "build", "--scenario", "2", "--k-t", "0.99"]) == 2
    assert "needs --output" in capsys.readouterr().err
    assert main(["db", "build", "--scenario", "2", "--k-t", "7", "--output", "x.npz"]) == 2
    assert "k_t must lie in" in capsys.readouterr().err
