"""Subject: the accepted input space and its one clear error."""

import dataclasses

import numpy as np
import pytest

from skinage.errors import SkinageValueError
from skinage.subject import AGE_RANGE_YEARS, FINER_SITES, PAPER_SITES, SEXES, SITES, SKIN_TYPES, Subject


def test_defaults_are_the_consolidated_default_subject():
    # docs/science-notes.md §9b: forearm, female, type II, xi = 0.5, at 30.
    assert Subject() == Subject(age_years=30.0, sex="female", skin_type="II", site="forearm", xi=0.5)


def test_accepted_values():
    assert AGE_RANGE_YEARS == (20.0, 80.0)
    assert SKIN_TYPES == ("I", "II", "III", "IV", "V", "VI")
    assert PAPER_SITES == ("face", "forearm", "hand-back", "palm")  # [IG15] Table 3
    # The archive's other sites [Lu25], each within a Table 3 site.
    assert set(FINER_SITES) == {"cheekbone", "chin", "ear-lobe", "forehead", "neck", "nose", "outer-arm", "finger"}
    assert set(FINER_SITES.values()) <= set(PAPER_SITES)
    assert SITES == PAPER_SITES + tuple(FINER_SITES)
    assert set(SEXES) == {"female", "male"}


@pytest.mark.parametrize("age", [20, 20.0, 55.5, 80, np.float64(42.0), np.int64(60)])
def test_ages_inside_the_range(age):
    assert Subject(age_years=age).age_years == age


@pytest.mark.parametrize(
    ("field", "value"),
    [
        ("age_years", 19.99),
        ("age_years", 80.01),
        ("age_years", float("nan")),
        ("age_years", float("inf")),
        ("age_years", "30"),
        ("age_years", True),
        ("sex", "other"),
        ("sex", "Female"),
        ("skin_type", "VII"),
        ("skin_type", 3),
        ("site", "knee"),
        ("xi", -0.01),
        ("xi", 1.01),
        ("xi", float("nan")),
    ],
)
def test_bad_input_names_parameter_value_and_range(field, value):
    with pytest.raises(SkinageValueError) as err:
        Subject(**{field: value})
    assert err.value.parameter == field
    assert str(err.value).startswith(f"{field}=")
    assert err.value.accepted


def test_frozen():
    with pytest.raises(dataclasses.FrozenInstanceError):
        Subject().age_years = 40.0  # type: ignore[misc]


def test_to_dict_round_trips():
    s = Subject(age_years=80.0, sex="male", skin_type="III", site="face", xi=0.5)
    assert Subject(**s.to_dict()) == s
