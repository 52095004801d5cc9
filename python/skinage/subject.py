"""The high-level description of a person's skin patch: the first stage of the pipeline.

Public objects
--------------
Subject      frozen, validated: age, sex, Fitzpatrick skin type, body site, exposure xi
AGE_RANGE_YEARS, SEXES, SKIN_TYPES, SITES   the accepted values
PAPER_SITES, FINER_SITES                    the sites of [IG15] Table 3, and the finer ones with the Table 3 site each lies in

References
----------
[IG15] Iglesias-Guitian, Aliaga, Jarabo, Gutierrez (2015). A Biophysically-Based Model of the Optical
       Properties of Skin Aging. Comput. Graph. Forum 34(2). Section 4 (inputs), Eq. 4 (xi), Table 3, Fig. 12.
[Lu25] Lu, Y. et al. (2025) The International Skin Spectra Archive (ISSA). Scientific Data,
       doi:10.1038/s41597-025-04857-5 (its twelve body sites).
"""

from __future__ import annotations

import math
import numbers
from dataclasses import asdict, dataclass

from skinage.errors import SkinageValueError

__all__ = ["AGE_RANGE_YEARS", "FINER_SITES", "PAPER_SITES", "SEXES", "SITES", "SKIN_TYPES", "Subject"]

# The aging data the model rests on span ages 20-80 ([IG15] sections 4.1-4.4: DEJ 20-80 [GGF*10],
# collagen 30-80 [BBF*91], Rz and sebum "young" to "elderly"). The laws start at the age-30 base
# values of Table 1 and hold them below 30 (docs/science-notes.md §4); past 80 nothing is calibrated.
AGE_RANGE_YEARS = (20.0, 80.0)
SEXES = ("female", "male")
SKIN_TYPES = ("I", "II", "III", "IV", "V", "VI")  # Fitzpatrick scale [Fit88], [IG15] Fig. 12
PAPER_SITES = ("face", "forearm", "hand-back", "palm")  # the body sites of [IG15] Table 3
# The archive's finer sites [Lu25] that Table 3's do not name, each with the Table 3 site whose structure it has (a
# judgement, docs/model.md): in the paper's model a finer site is that site in every value; the calibrated model
# fits its own melanin and blood factors. The archive's cheek, inner arm and back of hand are Table 3's face,
# forearm and back of the hand.
FINER_SITES = {"cheekbone": "face", "chin": "face", "ear-lobe": "face", "forehead": "face", "neck": "face",
               "nose": "face", "outer-arm": "forearm", "finger": "hand-back"}
SITES = PAPER_SITES + tuple(FINER_SITES)


@dataclass(frozen=True)
class Subject:
    """
    A skin patch described by the person it belongs to ([IG15] section 4).

    The defaults are the consolidated default subject of docs/science-notes.md §9b (a 30-year-old woman's
    forearm, type II, xi = 0.5).

    Parameters
    ----------
    age_years
        Age in years, within ``AGE_RANGE_YEARS`` (20-80). Below 30 the age-30 values hold.
    sex
        ``'female'`` or ``'male'``; it changes only the sebum curve ([IG15] section 4.2, [PSD79]).
    skin_type
        Fitzpatrick type ``'I'`` ... ``'VI'``; it sets the age-30 melanin fraction ([IG15] Fig. 12).
    site
        ``'face'``, ``'forearm'``, ``'hand-back'`` or ``'palm'`` ([IG15] Table 3), or one of the finer sites of
        ``FINER_SITES`` ([Lu25]): ``'cheekbone'``, ``'chin'``, ``'ear-lobe'``, ``'forehead'``, ``'neck'``,
        ``'nose'``, ``'outer-arm'``, ``'finger'`` (the ring finger).
    xi
        Exposure to external aging agents in [0, 1], the xi of [IG15] Eq. 4 (0 none, 1 full); Table 3
        calls it "skin care". It has no effect at age 30 and below.

    Raises
    ------
    SkinageValueError
        If a value is outside its accepted range or set; the message names the parameter.

    References
    ----------
    [IG15] section 4, Eq. 4, Table 3, Fig. 12; docs/science-notes.md §§0, 7, 9b.
    """

    age_years: float = 30.0
    sex: str = "female"
    skin_type: str = "II"
    site: str = "forearm"
    xi: float = 0.5

    def __post_init__(self) -> None:
        lo, hi = AGE_RANGE_YEARS
        _check_number("age_years", self.age_years, lo, hi, "years (the range of the aging data)")
        _check_choice("sex", self.sex, SEXES)
        _check_choice("skin_type", self.skin_type, SKIN_TYPES)
        _check_choice("site", self.site, SITES)
        _check_number("xi", self.xi, 0.0, 1.0, "(exposure to external aging agents, Eq. 4)")

    def to_dict(self) -> dict[str, object]:
        """The five inputs as a JSON-ready dict, keyed by field name."""
        return asdict(self)


def _check_number(name: str, value: object, lo: float, hi: float, what: str) -> None:
    ok = isinstance(value, numbers.Real) and not isinstance(value, bool) and math.isfinite(value)
    if not (ok and lo <= value <= hi):
        raise SkinageValueError(name, value, f"[{lo:g}, {hi:g}] {what}")


def _check_choice(name: str, value: object, choices: tuple[str, ...]) -> None:
    if value not in choices:
        raise SkinageValueError(name, value, "one of " + ", ".join(choices))
