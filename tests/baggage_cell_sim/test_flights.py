"""The check-in simulation: truncated-normal bag masses, tags, BSMs, scenarios, config."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from aostp_common.bsm import parse_bsm
from aostp_common.config_schema import ConfigError
from baggage_cell_sim.flights import (
    CHECKIN_CONFIG,
    Bag,
    bsm_for_bag,
    default_checkin_config,
    generate_flight,
    load_checkin_config,
    truncated_normal,
)

N = 20_000


def _theory(mean: float, sigma: float, low: float, high: float) -> tuple[float, float]:
    """Mean and standard deviation of N(mean, sigma^2) truncated to [low, high] (kg)."""
    a, b = (low - mean) / sigma, (high - mean) / sigma
    pdf = [math.exp(-z * z / 2) / math.sqrt(2 * math.pi) for z in (a, b)]
    z = 0.5 * (math.erf(b / math.sqrt(2)) - math.erf(a / math.sqrt(2)))
    shift = (pdf[0] - pdf[1]) / z
    var = sigma**2 * (1 + (a * pdf[0] - b * pdf[1]) / z - shift**2)
    return mean + sigma * shift, math.sqrt(var)


def test_config_values_and_assumptions() -> None:
    cfg = load_checkin_config()
    assert cfg.max_mass_kg == 15.0
    assert {k: (c.mean_kg, c.sigma_kg) for k, c in cfg.categories.items()} == {
        1: (8.5, 2.0), 2: (6.5, 1.8), 3: (7.5, 2.5)}
    assert [s for s, known in cfg.weight_in_bsm.items() if known] == [1, 2, 4, 8]
    assert cfg.airline_prefix == "220" and cfg.default_flight.flight == "LH400"
    assert "ASSUMPTION" in CHECKIN_CONFIG.read_text()


@pytest.mark.parametrize(("category", "mean", "sigma"),
                         [(1, 8.5, 2.0), (2, 6.5, 1.8), (3, 7.5, 2.5)])
def test_category_masses_follow_the_truncated_normal(category: int, mean: float,
                                                     sigma: float) -> None:
    bags = generate_flight(np.random.default_rng(category), "LH400", N, category, scenario=5)
    masses = np.array([b.true_mass_kg for b in bags])
    assert masses.min() >= 0.0 and masses.max() <= 15.0
    mu, sd = _theory(mean, sigma, 0.0, 15.0)
    assert abs(masses.mean() - mu) < 4 * sd / math.sqrt(N)
    assert abs(masses.std(ddof=1) - sd) < 5 * sd / math.sqrt(2 * N)
    assert {b.category for b in bags} == {category}


@pytest.mark.parametrize(("mean", "sigma", "max_mass"), [(12.0, 5.0, 15.0), (1.0, 3.0, 15.0),
                                                         (7.5, 2.5, 10.0)])
def test_heavy_truncation_matches_theory(mean: float, sigma: float, max_mass: float) -> None:
    bags = generate_flight(7, "LH400", N, 3, mean, sigma, max_mass, scenario=1)
    masses = np.array([b.true_mass_kg for b in bags])
    assert masses.min() >= 0.0 and masses.max() <= max_mass
    mu, sd = _theory(mean, sigma, 0.0, max_mass)
    assert abs(mu - mean) > 0.5 or max_mass < 15.0  # the truncation matters here
    assert abs(masses.mean() - mu) < 4 * sd / math.sqrt(N)
    assert abs(masses.std(ddof=1) - sd) < 5 * sd / math.sqrt(2 * N)


def test_truncated_normal_rejects_hopeless_or_bad_parameters() -> None:
    rng = np.random.default_rng(0)
    with pytest.raises(ValueError, match="probability"):
        truncated_normal(rng, 100.0, 1.0, 0.0, 15.0, 10)
    with pytest.raises(ValueError, match="sigma"):
        truncated_normal(rng, 7.5, 0.0, 0.0, 15.0, 10)
    with pytest.raises(ValueError, match="low < high"):
        truncated_normal(rng, 7.5, 2.5, 15.0, 0.0, 10)
    assert truncated_normal(rng, 7.5, 2.5, 0.0, 15.0, 0).shape == (0,)


def test_tags_are_unique_ten_digit_plates_of_the_airline() -> None:
    bags = generate_flight(3, "LH400", 2000, 2, scenario=5)
    tags = [b.tag_number for b in bags]
    assert len(set(tags)) == len(tags)
    assert all(len(t) == 10 and t.isdigit() and t.startswith("0220") for t in tags)
    fixed = generate_flight(3, "LH400", 3, 2, first_serial=999_997)
    assert [b.tag_number for b in fixed] == ["0220999997", "0220999998", "0220999999"]
    with pytest.raises(ValueError, match="first_serial"):
        generate_flight(3, "LH400", 4, 2, first_serial=999_997)


def test_same_seed_same_flight_and_defaults_from_config() -> None:
    assert generate_flight(11, n_bags=5) == generate_flight(11, n_bags=5)
    assert generate_flight(11, n_bags=5) != generate_flight(12, n_bags=5)
    bag = generate_flight(11, n_bags=1)[0]
    info = default_checkin_config().default_flight
    assert (bag.flight, bag.flight_date, bag.destination, bag.category) == (
        info.flight, info.date, info.destination, info.category)
    other = generate_flight(11, "DE1234", 1, 1, flight_date="01JUL", destination="PMI")[0]
    assert (other.flight, other.flight_date, other.destination) == ("DE1234", "01JUL", "PMI")


def test_bsm_of_a_bag_parses_back() -> None:
    for bag in generate_flight(5, "DE1234", 50, 1, scenario=1, flight_date="01JUL",
                               destination="PMI"):
        msg = parse_bsm(bsm_for_bag(bag, include_weight=True))
        assert (msg.tag_numbers, msg.flight, msg.flight_date, msg.destination) == (
            (bag.tag_number,), "DE1234", "01JUL", "PMI")
        assert (msg.weight_unit, msg.pieces) == ("K", 1)
        assert msg.weight_kg == pytest.approx(bag.true_mass_kg, abs=0.05 + 1e-9)
        assert msg.weight_kg == round(bag.true_mass_kg, 1)
        bare = parse_bsm(bsm_for_bag(bag, include_weight=False))
        assert bare.weight_kg is None and not any(c == "W" for c, _ in bare.elements)
        assert bare.tag_number == bag.tag_number


def test_bsm_weight_edge_cases() -> None:
    light = Bag("0220000001", "LH400", "15MAR", "JFK", 3, 0.03, True)
    assert parse_bsm(bsm_for_bag(light)).weight_kg == 0.1  # never a rejected zero weight
    full = Bag("0220000002", "LH400", "15MAR", "JFK", 3, 15.0, True)
    msg = parse_bsm(bsm_for_bag(full))
    assert msg.weight_kg == 15.0 and not msg.exceeds(15.0)
    text = bsm_for_bag(full, line_ending="\n")
    assert "\r" not in text and ".W/K/1/15\n" in text


@pytest.mark.parametrize("scenario", range(1, 8))
def test_scenario_decides_whether_the_bsm_has_the_weight(scenario: int) -> None:
    bags = generate_flight(scenario, "LH400", 5, 3, scenario=scenario)
    expected = scenario in (1, 2, 4)
    assert all(b.weight_known_in_bsm is expected for b in bags)
    assert all(parse_bsm(bsm_for_bag(b)).weight_known is expected for b in bags)


def test_invalid_arguments() -> None:
    with pytest.raises(ValueError, match="scenario"):
        generate_flight(1, "LH400", 5, 3, scenario=9)
    with pytest.raises(ValueError, match="category"):
        generate_flight(1, "LH400", 5, 4)
    with pytest.raises(ValueError, match="n_bags"):
        generate_flight(1, "LH400", -1, 3)


@pytest.mark.parametrize(
    ("old", "new", "parameter"),
    [
        ("2: {name: scheduled shuttle, mean_kg: 6.5, sigma_kg: 1.8}",
         "2: {name: scheduled shuttle, mean_kg: 6.5, sigma_kg: -1.8}", "categories.2.sigma_kg"),
        ("1: {name: charter, mean_kg: 8.5, sigma_kg: 2.0}",
         "1: {name: charter, mean_kg: seven, sigma_kg: 2.0}", "categories.1.mean_kg"),
        ("3: {name: other}", "3: {name: other, sigma_kg: 0}", "categories.3.sigma_kg"),
        ("3: {name: other}", "3: {name: other, weight: 2}", "categories.3.weight"),
        ("  7: false\n", "", "weight_in_bsm"),
        ("  5: false\n", "  5: no-way\n", "weight_in_bsm.5"),
        ('airline_prefix: "220"', "airline_prefix: 220", "airline_prefix"),
        ("station: FRA", "max_mass_kg: 15.0\nstation: FRA", "max_mass_kg"),  # shared
        ("  category: 3\n", "  category: 4\n", "default_flight.category"),
        ("  date: 15MAR", "  date: 15-03", "default_flight.date"),
        ("  DE: 1", "  DE: 9", "flight_categories.DE"),
    ],
)
def test_config_errors_name_the_parameter(tmp_path: Path, old: str, new: str,
                                          parameter: str) -> None:
    text = CHECKIN_CONFIG.read_text()
    assert old in text
    path = tmp_path / "checkin.yaml"
    path.write_text(text.replace(old, new))
    with pytest.raises(ConfigError, match=f"'checkin.{parameter}'"):
        load_checkin_config(path)


def test_config_file_problems(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="missing"):
        load_checkin_config(tmp_path / "nope.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("categories: [unclosed\n")
    with pytest.raises(ConfigError, match="not valid YAML"):
        load_checkin_config(bad)
