"""
The axes of a profile database, its cells, and the seeds derived from their keys.

A database is the grid skin_type x age x xi x sex x site (:class:`Axes`); a cell is one point of it
(:class:`Cell`). Axis specs are parsed here from the command line's text (``I-VI``, ``20:80:10``,
``0,0.5,1``, ``female,male``); every value is checked by :class:`skinage.subject.Subject`.

Seeds (module contract): every random choice of a build is a pure function of the build seed and a
key, :func:`derived_seed`, so a cell does not depend on the order of the work, on the worker that
computed it, or on whether the build was resumed. The key is text; the seed is the first 8 bytes of
SHA-256(build seed, key) read little-endian (a keyed hash of the key: any change of key gives an
unrelated stream; SHA-256 is FIPS 180-4).
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass

from skinage.errors import SkinageValueError
from skinage.subject import AGE_RANGE_YEARS, SEXES, SITES, SKIN_TYPES, Subject

__all__ = ["AXES", "AXIS_FLAGS", "Axes", "Cell", "derived_seed", "parse_axis"]

AXES = ("skin_type", "age", "xi", "sex", "site")  # the cell dimensions, in store order
AXIS_FLAGS = {"skin_type": "--skin-types", "age": "--ages", "xi": "--xi", "sex": "--sexes", "site": "--sites"}


@dataclass(frozen=True)
class Cell:
    """One point of the grid; ``key`` names it in seeds, file names and messages."""

    skin_type: str
    age: float
    xi: float
    sex: str
    site: str

    @property
    def subject(self) -> Subject:
        return Subject(age_years=self.age, sex=self.sex, skin_type=self.skin_type, site=self.site, xi=self.xi)

    @property
    def key(self) -> str:
        """``type-III_age-55_xi-0.5_female_forearm``: stable text, safe as a file name."""
        return f"type-{self.skin_type}_age-{self.age:g}_xi-{self.xi:g}_{self.sex}_{self.site}"


@dataclass(frozen=True)
class Axes:
    """The grid's axes, each a tuple of distinct values in the order given."""

    skin_type: tuple[str, ...] = SKIN_TYPES
    age: tuple[float, ...] = (20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0)
    xi: tuple[float, ...] = (0.0, 0.5, 1.0)
    sex: tuple[str, ...] = ("female",)
    site: tuple[str, ...] = ("forearm",)

    def __post_init__(self) -> None:
        for name in AXES:
            values = getattr(self, name)
            if len(values) == 0:
                raise SkinageValueError(AXIS_FLAGS[name], values, "at least one value")
            if len(set(values)) != len(values):
                raise SkinageValueError(AXIS_FLAGS[name], ",".join(map(str, values)), "distinct values")
        for name in ("age", "xi"):
            values = getattr(self, name)
            if list(values) != sorted(values):
                raise SkinageValueError(
                    AXIS_FLAGS[name], ",".join(f"{v:g}" for v in values), "increasing values (interpolation needs them sorted)"
                )
        for cell in self.cells():
            cell.subject  # noqa: B018 - checks every value against the model's ranges

    @property
    def shape(self) -> tuple[int, ...]:
        return tuple(len(getattr(self, name)) for name in AXES)

    def cells(self) -> list[Cell]:
        """Every cell, in store (C) order."""
        return [
            Cell(t, a, x, s, p)
            for t in self.skin_type
            for a in self.age
            for x in self.xi
            for s in self.sex
            for p in self.site
        ]

    def index(self, cell: Cell) -> tuple[int, ...]:
        """The cell's position along each axis."""
        return tuple(getattr(self, name).index(getattr(cell, name)) for name in AXES)

    def to_dict(self) -> dict[str, list]:
        return {name: list(getattr(self, name)) for name in AXES}


_ROMAN = {t: i for i, t in enumerate(SKIN_TYPES)}


def _numbers(flag: str, text: str, lo: float, hi: float) -> tuple[float, ...]:
    """``A,B,C`` or ``START:STOP:STEP`` (inclusive) as floats within [lo, hi]; refused with the text as typed."""
    form = "START:STOP:STEP (STOP included, STEP > 0) or A,B,C"
    try:
        if ":" in text:
            start, stop, step = (float(p) for p in text.split(":"))
        else:
            values = tuple(float(p) for p in text.split(","))
    except ValueError:
        raise SkinageValueError(flag, text, f"{form}, numbers within [{lo:g}, {hi:g}]") from None
    if ":" in text:
        if not (step > 0 and start <= stop):  # NaN fails too
            raise SkinageValueError(flag, text, f"{form} with START <= STOP, within [{lo:g}, {hi:g}]")
        n = int(round((stop - start) / step)) if (stop - start) / step < 1e6 else 10**6
        if abs(start + n * step - stop) > 1e-9 * max(1.0, abs(stop)):
            raise SkinageValueError(flag, text, f"{form} with STOP reached from START in whole STEPs")
        if n >= 10_000:
            raise SkinageValueError(flag, text, f"{form}, at most 10000 values")
        values = tuple(round(start + k * step, 10) for k in range(n + 1))
    if not all(lo <= v <= hi for v in values):  # NaN fails too
        raise SkinageValueError(flag, text, f"values within [{lo:g}, {hi:g}]")
    _distinct(flag, text, values)
    if list(values) != sorted(values):
        raise SkinageValueError(flag, text, "increasing values (interpolation needs them sorted)")
    return values


def _distinct(flag: str, text: str, values) -> None:
    if len(set(values)) != len(values):
        raise SkinageValueError(flag, text, "distinct values (each at most once)")


def parse_axis(name: str, text: str) -> tuple:
    """
    One axis from its command-line text: skin types as ``I-VI`` or ``I,III,V``; ages and xi as
    ``20:80:10`` or ``30,55,80``; sexes and sites as comma lists. The values are checked by the model.
    """
    flag = AXIS_FLAGS[name]
    if name == "age":
        return _numbers(flag, text, *AGE_RANGE_YEARS)
    if name == "xi":
        return _numbers(flag, text, 0.0, 1.0)
    parts = [p.strip() for p in text.split(",")]
    if name == "skin_type":
        out: list[str] = []
        for part in parts:
            first, sep, last = part.partition("-")
            if sep and first in _ROMAN and last in _ROMAN and _ROMAN[first] <= _ROMAN[last]:
                out.extend(SKIN_TYPES[_ROMAN[first] : _ROMAN[last] + 1])
            elif part in _ROMAN:
                out.append(part)
            else:
                raise SkinageValueError(flag, text, "Fitzpatrick types I-VI as a range (I-VI) or a list (I,III,V)")
        _distinct(flag, text, out)
        return tuple(out)
    choices = SEXES if name == "sex" else SITES
    for part in parts:
        if part not in choices:
            raise SkinageValueError(flag, text, "a comma list of " + ", ".join(choices))
    _distinct(flag, text, parts)
    return tuple(parts)


def derived_seed(build_seed: int, key: str) -> int:
    """The seed in [0, 2^64) for ``key`` under ``build_seed`` (module notes)."""
    digest = hashlib.sha256(f"{build_seed}|{key}".encode()).digest()
    return int.from_bytes(digest[:8], "little")
