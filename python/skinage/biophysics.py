"""Biophysics of a skin patch at a given age: layer structure, chromophores, DEJ, collagen, surface.

Every value starts from its age-30 base (``Baseline``: [IG15] Tables 1, 2 and the Table 4 caption, with
the body-site and skin-type defaults of docs/science-notes.md §7); the user may override any of them
(``Overrides``), and the aging laws of [IG15] section 4 carry them to the subject's age.

Public objects
--------------
BASE_AGE_YEARS     30: the age of the base values; they hold below it (docs/science-notes.md §4)
Accepted           an accepted numeric range, printed in error messages
Baseline           frozen, validated: every age-30 value and every aging rate
Overrides          frozen, validated: the same fields, each optional (None = model default)
SkewNormal         a collagen fibre-diameter distribution ([IG15] Eq. 8)
LayerBiophysics    one layer at the subject's age
Dej                dermo-epidermal junction amplitude and period ([IG15] Eq. 1)
Biophysics         the whole patch at the subject's age; ``to_dict()`` is ``skinage describe --json``
MODELS             "paper" (as published) and "calibrated" (fitted to measured skin: skinage.calibration)
baseline_for       the age-30 defaults for a subject's skin type and site, in one of the MODELS
biophysics         Subject (+ Overrides) -> Biophysics, 5 layers or the 3-layer model of [IG15] section 6.1

Aging laws (t in decades after 30, t = max(age - 30, 0) / 10):
    thickness   d(t) = d30 (1 - r)^t                   [IG15] Table 1 "p.d."; compounding, docs/science-notes.md §4 (B)
    melanin     theta(t) = theta30 (1 - t r_m)         [IG15] Eq. 3, linear from the base (docs/science-notes.md §0)
    blood       theta(t) = theta30 (1 - t (r_i + xi r_e))   [IG15] Eq. 4, same convention; Fig. 10 proves it
    DEJ         A(t) = A30 (1 - t f)                   [IG15] section 4.1 "decreases linearly" [GGF*10]
    Rz          Rz(t) = Rz30 + t k                     [IG15] Fig. 5, linear 83 -> 151 um (docs/science-notes.md §5)
    sebum       women: s30 to age 50, linear to 0.563 s30 at 70, constant after; men: s30 [PSD79]
    collagen    location, scale, shape linear in age   [IG15] section 4.4 [BBF*91]
The linear declines stop at 0 (docs/science-notes.md §0); with the default rates they never reach it by 80.

References
----------
[IG15] Iglesias-Guitian, Aliaga, Jarabo, Gutierrez (2015). A Biophysically-Based Model of the Optical
       Properties of Skin Aging. Comput. Graph. Forum 34(2). Sections 4.1-4.4, 6.1, Tables 1-4, Figs. 5, 10, 12.
[GS79] Gilchrest et al. (1979), melanocyte decline ~8 %/decade, via [IG15].
[CYL*02] Chang et al. (2002), haemoglobin decline, via [IG15].
[GGF*10] Giangreco et al. (2010), rete-ridge depth 100 um at 20 -> ~0 at 80, via [IG15].
[PSD79] Pochi, Strauss & Downing (1979) J. Invest. Dermatol. 73:108, sebum by age and sex.
[EHM03] Edwards, Heggie & Marks (2003), Rz 83 -> 151 um.
[BBF*91] Branchet et al. (1991) Arch. Gerontol. Geriatr. 13:1, collagen bundles by age.
[MM02] Meglinski & Matcher (2002) Physiol. Meas. 23:741, blood fractions and the DEJ surface.
[Azz85] Azzalini (1985) Scand. J. Statist. 12:171, the skew-normal distribution.
[Tho55] Thomson (1955) J. Physiol. 127:236, melanin in the stratum corneum of pigmented skin.
[WPW89] Wyman, Patterson & Wilson (1989) J. Comput. Phys. 81:137, the similarity relation mu_s (1 - g).
"""

from __future__ import annotations

import dataclasses
import math
import numbers
from collections.abc import Mapping
from dataclasses import asdict, dataclass, field, replace
from typing import TYPE_CHECKING

from skinage.errors import SkinageValueError
from skinage.subject import FINER_SITES, Subject
from skinage.surface import Surface, surface

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray

__all__ = [
    "BASE_AGE_YEARS",
    "Accepted",
    "Baseline",
    "Biophysics",
    "Dej",
    "LayerBiophysics",
    "MODELS",
    "Overrides",
    "SkewNormal",
    "baseline_for",
    "biophysics",
    "check_model",
]

BASE_AGE_YEARS = 30.0  # [IG15] Table 1: "base values for t = 30"
LAYER_COUNTS = (5, 3)
DEJ_MAX_FILL = 0.9  # A_pk <= 0.9 min(d_LE, d_PD): the corrugated DEJ stays inside both layers (docs/science-notes.md §6)

# Sebum of women [PSD79] via docs/science-notes.md §5: flat to 50, linear to 1.69/3.0 of the young value at 70, flat after.
SEBUM_WOMEN_AGES_YEARS = (50.0, 70.0)
SEBUM_WOMEN_ELDERLY_RATIO = 1.69 / 3.0  # [IG15] section 4.2: 3 um young -> 1.69 um elderly [PSD79]


@dataclass(frozen=True)
class Accepted:
    """A numeric range [lo, hi] (an end excluded when ``*_open``) with its unit, for checks and messages."""

    lo: float
    hi: float
    unit: str = ""
    lo_open: bool = False
    hi_open: bool = False

    def __contains__(self, value: object) -> bool:
        if not isinstance(value, numbers.Real) or isinstance(value, bool) or not math.isfinite(value):
            return False
        above = value > self.lo if self.lo_open else value >= self.lo
        below = value < self.hi if self.hi_open else value <= self.hi
        return above and below

    def __str__(self) -> str:
        left, right = "(" if self.lo_open else "[", ")" if self.hi_open else "]"
        return f"{left}{self.lo:g}, {self.hi:g}{right} {self.unit}".rstrip()

    def check(self, name: str, value: object) -> None:
        """Raise SkinageValueError naming ``name`` unless ``value`` is a finite number inside the range."""
        if value not in self:
            raise SkinageValueError(name, value, str(self))


THICKNESS = Accepted(0.0, 50.0, "mm", lo_open=True)
ETA = Accepted(1.0, 2.0, "(refractive index)")
FRACTION = Accepted(0.0, 1.0, "(volume fraction)")
THINNING = Accepted(0.0, 1.0, "(fraction of thickness lost per decade)", hi_open=True)
DECLINE = Accepted(0.0, 0.2, "(fraction of the age-30 value lost per decade)")
CHANGE = Accepted(-0.2, 0.2, "(fraction of the age-30 value lost per decade; negative: gained)")
ANISOTROPY = Accepted(0.0, 0.95, "(Henyey-Greenstein g)")
CONCENTRATION = Accepted(0.0, 1000.0, "g/L")
SATURATION = Accepted(0.0, 1.0, "(oxygen saturation)")
DIAMETER = Accepted(1.15, 35.0, "um (fibre diameters of the gamma(d) law [ZD09])")
SPREAD = Accepted(0.0, 35.0, "um", lo_open=True)
SHAPE = Accepted(-10.0, 10.0, "(skew-normal shape)")
PER_DECADE_UM = Accepted(0.0, 10.0, "um per decade")
PER_DECADE = Accepted(0.0, 10.0, "per decade")


def _param(default: float, accepted: Accepted) -> float:
    return field(default=default, metadata={"accepted": accepted})


@dataclass(frozen=True)
class Baseline:
    """
    Every age-30 value and aging rate of the model; the defaults are a type II forearm.

    Field names end in the layer they belong to: sc, le, pd, rd, hd ([IG15] section 4.1). Each field
    carries its accepted range in ``dataclasses.fields(Baseline)[i].metadata['accepted']``.
    Use :func:`baseline_for` for the defaults of another skin type or site.

    Raises
    ------
    SkinageValueError
        If a value is not a finite number inside its accepted range.

    References
    ----------
    [IG15] Tables 1, 2, Table 4 caption, Eqs. 1, 3, 4, 8, sections 4.2, 4.4; docs/science-notes.md §§0-7, 9b.
    docs/model.md lists every field with its source.
    """

    # Layer thickness at 30, mm, and its loss per decade (compounding) [IG15] Table 1; SC: "n.a.".
    # Rates at the low end of each range (docs/science-notes.md §4 default): LE 6.4 %, PD/RD 6 % [WM05], HD 30 % [BGP66].
    thickness_sc_mm: float = _param(0.02, THICKNESS)  # [LATO*97]
    thickness_le_mm: float = _param(0.08, THICKNESS)  # [WM05]
    thickness_pd_mm: float = _param(0.18, THICKNESS)  # [WM05]
    thickness_rd_mm: float = _param(1.82, THICKNESS)  # [WM05]
    thickness_hd_mm: float = _param(5.9, THICKNESS)  # [BGP66]
    thinning_sc_per_decade: float = _param(0.0, THINNING)
    thinning_le_per_decade: float = _param(0.064, THINNING)
    thinning_pd_per_decade: float = _param(0.06, THINNING)
    thinning_rd_per_decade: float = _param(0.06, THINNING)
    thinning_hd_per_decade: float = _param(0.30, THINNING)
    # Refractive index [IG15] Table 1.
    eta_sc: float = _param(1.53, ETA)
    eta_le: float = _param(1.34, ETA)
    eta_pd: float = _param(1.395, ETA)
    eta_rd: float = _param(1.39, ETA)
    eta_hd: float = _param(1.44, ETA)
    # Water volume fraction [IG15] Table 2 and Table 4 caption ("5, 20, 50, 70, 70"); constant with age (docs/science-notes.md §1).
    water_fraction_sc: float = _param(0.05, FRACTION)
    water_fraction_le: float = _param(0.20, FRACTION)
    water_fraction_pd: float = _param(0.50, FRACTION)
    water_fraction_rd: float = _param(0.70, FRACTION)
    water_fraction_hd: float = _param(0.70, FRACTION)
    # Melanosome volume fraction in LE (type II: 4 %, docs/science-notes.md §7 in [IG15] Fig. 12's 3-5 %) and its content,
    # [IG15] Table 4 caption: eumelanin 80 g/L, pheomelanin 12 g/L; decline 8 %/decade, Eq. 3 [GS79] (a negative
    # rate, a gain, is accepted for the calibrated mode).
    melanin_fraction: float = _param(0.04, FRACTION)
    eumelanin_g_per_l: float = _param(80.0, CONCENTRATION)
    pheomelanin_g_per_l: float = _param(12.0, CONCENTRATION)
    melanin_decline_per_decade: float = _param(0.08, CHANGE)
    # Melanin in the SC as a share of LE's fraction (the melanin that keratinocytes carry up into the horny layer
    # of pigmented skin [Tho55]); [IG15] Table 2 puts melanin in LE only, so 0 is the paper's reading.
    melanin_share_sc: float = _param(0.0, FRACTION)
    # Henyey-Greenstein g of SC and LE, with mu_s = mu_s' / (1 - g) [WPW89]; the paper gives mu_s' only, and g = 0,
    # mu_s = mu_s' is the paper's reading (docs/science-notes.md §2). The dermis and hypodermis keep g = 0.
    anisotropy_epidermis: float = _param(0.0, ANISOTROPY)
    # Blood volume fraction: forearm PD 5 %, RD 4 % [MM02] (docs/science-notes.md §7), HD 5 % fixed ([IG15] Table 4 caption);
    # blood content [IG15] Table 4 caption; Eq. 4 rates r_i = 6 %, r_e = 10 % per decade [CYL*02].
    blood_fraction_pd: float = _param(0.05, FRACTION)
    blood_fraction_rd: float = _param(0.04, FRACTION)
    blood_fraction_hd: float = _param(0.05, FRACTION)
    hb_g_per_l: float = _param(150.0, CONCENTRATION)
    oxygen_saturation: float = _param(0.75, SATURATION)
    hb_decline_intrinsic_per_decade: float = _param(0.06, DECLINE)
    hb_decline_extrinsic_per_decade: float = _param(0.10, DECLINE)
    # Bilirubin and beta-carotene [IG15] Table 2 and Table 4 caption: in the blood of PD and RD; carotene also in SC/LE tissue.
    c_bilirubin_g_per_l: float = _param(0.05, CONCENTRATION)
    c_carotene_blood_g_per_l: float = _param(7.0e-5, CONCENTRATION)
    c_carotene_epidermis_g_per_l: float = _param(2.1e-4, CONCENTRATION)
    # DEJ [IG15] Eq. 1: peak amplitude 50 um (80 - 30)/60 = 41.7 um at 30 (100 um rete-ridge depth at 20 read as
    # peak-to-valley, [GGF*10]), flat at 80; period 0.15 mm from 84 papillae/mm^2 (docs/science-notes.md §6).
    dej_amplitude_mm: float = _param(0.05 * 50.0 / 60.0, Accepted(0.0, 0.5, "mm"))
    dej_period_mm: float = _param(0.15, Accepted(0.0, 10.0, "mm", lo_open=True))
    dej_flattening_per_decade: float = _param(0.2, DECLINE)
    # Surface [IG15] Fig. 5: Rz 83 um young -> 151 um elderly [EHM03], linear over 30-80; sebum film 3 um young [PSD79].
    rz_um: float = _param(83.0, Accepted(0.0, 960.0, "um", lo_open=True))
    rz_increase_um_per_decade: float = _param((151.0 - 83.0) / 5.0, Accepted(0.0, 100.0, "um per decade"))
    sebum_um: float = _param(3.0, Accepted(0.0, 100.0, "um"))
    # Collagen fibre diameters, skew-normal (location um, scale um, shape) [IG15] Eq. 8, linear in age 30-80 [BBF*91].
    # No published values exist: the docs/science-notes.md §3 proposal, PD (2.5, 1, 0) -> (3.5, 2, 3), RD (10, 3, 0) -> (14, 6, 3).
    collagen_pd_location_um: float = _param(2.5, DIAMETER)
    collagen_pd_scale_um: float = _param(1.0, SPREAD)
    collagen_pd_shape: float = _param(0.0, SHAPE)
    collagen_rd_location_um: float = _param(10.0, DIAMETER)
    collagen_rd_scale_um: float = _param(3.0, SPREAD)
    collagen_rd_shape: float = _param(0.0, SHAPE)
    collagen_pd_location_um_per_decade: float = _param(0.2, PER_DECADE_UM)
    collagen_pd_scale_um_per_decade: float = _param(0.2, PER_DECADE_UM)
    collagen_pd_shape_per_decade: float = _param(0.6, PER_DECADE)
    collagen_rd_location_um_per_decade: float = _param(0.8, PER_DECADE_UM)
    collagen_rd_scale_um_per_decade: float = _param(0.6, PER_DECADE_UM)
    collagen_rd_shape_per_decade: float = _param(0.6, PER_DECADE)

    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):
            f.metadata["accepted"].check(f.name, getattr(self, f.name))


def _check_overrides(self: object) -> None:
    for f in dataclasses.fields(Baseline):
        value = getattr(self, f.name)
        if value is not None:
            f.metadata["accepted"].check(f.name, value)


def _given(self: object) -> dict[str, float]:
    """The overridden fields only, as {name: value}."""
    return {f.name: getattr(self, f.name) for f in dataclasses.fields(self) if getattr(self, f.name) is not None}


def _from_mapping(cls: type, values: Mapping[str, float]) -> object:
    """Overrides from {name: value}; an unknown name raises SkinageValueError listing the known ones."""
    known = [f.name for f in dataclasses.fields(Baseline)]
    for name in values:
        if name not in known:
            raise SkinageValueError("override", name, "one of " + ", ".join(known))
    return cls(**values)


# Overrides has exactly Baseline's fields, each ``float | None`` (None: keep the model's default), and
# checks every given value against Baseline's accepted range.
Overrides = dataclasses.make_dataclass(
    "Overrides",
    [(f.name, float | None, field(default=None)) for f in dataclasses.fields(Baseline)],
    frozen=True,
    namespace={
        "__doc__": "User overrides of age-30 baseline values: Baseline's fields, each optional (None keeps the "
        "default). Overrides(melanin_fraction=0.03); Overrides.from_mapping({...}). Raises SkinageValueError.",
        "__post_init__": _check_overrides,
        "given": _given,
        "__repr__": lambda self: "Overrides(" + ", ".join(f"{k}={v!r}" for k, v in self.given().items()) + ")",
        "from_mapping": classmethod(_from_mapping),
        "__module__": __name__,
    },
)


@dataclass(frozen=True)
class SiteDefaults:
    """Multipliers of the forearm's age-30 values for one body site (docs/science-notes.md §7)."""

    thickness_sc: float = 1.0
    thickness_le: float = 1.0
    melanin: float = 1.0
    blood: float = 1.0
    sebum: float = 1.0


# [IG15] section 6: the palm's outer layers are 4-5 times thicker [EHT07, WE73]; the rest is docs/science-notes.md §7 [CHOICE]:
# face Hb x1.5; palm melanin x0.3 (lightly pigmented), Hb x1.2, no sebaceous glands. Sebum of other sites as the
# forehead data [PSD79] (docs/science-notes.md §9b keeps 3 um on the forearm).
SITE_DEFAULTS = {
    "forearm": SiteDefaults(),
    "face": SiteDefaults(blood=1.5),
    "hand-back": SiteDefaults(),
    "palm": SiteDefaults(thickness_sc=4.5, thickness_le=4.5, melanin=0.3, blood=1.2, sebum=0.0),
}
SITE_DEFAULTS.update({site: SITE_DEFAULTS[within] for site, within in FINER_SITES.items()})  # the paper knows four sites

# Representative LE melanosome fraction per Fitzpatrick type, inside [IG15] Fig. 12's ranges (docs/science-notes.md §7).
MELANIN_FRACTION_BY_TYPE = {"I": 0.02, "II": 0.04, "III": 0.10, "IV": 0.20, "V": 0.30, "VI": 0.40}


# The paper's model as published, and the choices it leaves open fitted to measured skin (docs/model.md).
MODELS = ("paper", "calibrated")


def check_model(model: str) -> str:
    """``model`` if it is one of :data:`MODELS`; else SkinageValueError naming ``model``."""
    if model not in MODELS:
        raise SkinageValueError("model", model, " or ".join(MODELS))
    return model


def baseline_for(subject: Subject, model: str = "paper") -> Baseline:
    """
    The age-30 defaults for a subject's skin type and body site.

    Parameters
    ----------
    subject
        Only ``skin_type`` and ``site`` are used.
    model
        ``"paper"`` or ``"calibrated"`` (:mod:`skinage.calibration`: the paper's values with the fitted
        choices it leaves open replaced).

    Returns
    -------
    Baseline
        Forearm values of [IG15] Tables 1, 2 with the type's melanin fraction and the site's multipliers.

    References
    ----------
    [IG15] Fig. 12, section 6; docs/science-notes.md §7.
    """
    check_model(model)
    forearm = Baseline()
    site = SITE_DEFAULTS[subject.site]
    paper = replace(
        forearm,
        thickness_sc_mm=forearm.thickness_sc_mm * site.thickness_sc,
        thickness_le_mm=forearm.thickness_le_mm * site.thickness_le,
        melanin_fraction=MELANIN_FRACTION_BY_TYPE[subject.skin_type] * site.melanin,
        blood_fraction_pd=forearm.blood_fraction_pd * site.blood,
        blood_fraction_rd=forearm.blood_fraction_rd * site.blood,
        sebum_um=forearm.sebum_um * site.sebum,
    )
    if model == "paper":
        return paper
    from skinage.calibration import calibrated_baseline

    return calibrated_baseline(paper, subject)


@dataclass(frozen=True)
class SkewNormal:
    """
    Collagen fibre-diameter distribution h(d) = (2/w) phi((d - x)/w) Phi(a (d - x)/w), [IG15] Eq. 8.

    Read in Azzalini's standard form (docs/science-notes.md §3): ``location_um`` x is the paper's d-bar (a location,
    the mean only when ``shape`` a = 0), ``scale_um`` w its sigma, ``shape`` a its skew factor zeta.
    """

    location_um: float
    scale_um: float
    shape: float

    def density_per_um(self, d_um: ArrayLike) -> NDArray:
        """
        h(d) in 1/um: 2/w phi(z) Phi(a z), z = (d - x)/w, the skew-normal density [Azz85] ([IG15] Eq. 8).

        phi is the standard normal density, Phi its distribution function (``scipy.special.ndtr``).
        """
        import numpy as np  # numpy and scipy load with the optics, not with describe
        from scipy.special import ndtr

        z = (np.asarray(d_um, dtype=float) - self.location_um) / self.scale_um
        return 2.0 / self.scale_um * np.exp(-0.5 * z * z) / math.sqrt(2.0 * math.pi) * ndtr(self.shape * z)


@dataclass(frozen=True)
class LayerBiophysics:
    """
    One layer at the subject's age.

    Attributes
    ----------
    name
        ``stratum_corneum``, ``living_epidermis``, ``papillary_dermis``, ``reticular_dermis``, ``hypodermis``
        (3-layer model: ``epidermis``, ``dermis``, ``hypodermis``).
    thickness_mm
        Thickness d in mm.
    eta
        Refractive index.
    melanin_fraction
        Volume fraction of melanosomes, theta_m.
    blood_fraction
        Volume fraction of whole blood, theta_Hb.
    water_fraction
        Volume fraction of water, f_H2O.
    c_bilirubin_g_per_l
        Bilirubin in the layer's blood, g/L.
    c_carotene_blood_g_per_l
        beta-carotene in the layer's blood, g/L.
    c_carotene_g_per_l
        beta-carotene in the layer's bloodless tissue (SC, LE), g/L.
    collagen
        Fibre-diameter distribution (PD and RD of the 5-layer model), else None.
    """

    name: str
    thickness_mm: float
    eta: float
    melanin_fraction: float
    blood_fraction: float
    water_fraction: float
    c_bilirubin_g_per_l: float
    c_carotene_blood_g_per_l: float
    c_carotene_g_per_l: float
    collagen: SkewNormal | None


@dataclass(frozen=True)
class Dej:
    """Dermo-epidermal junction of [IG15] Eq. 1: peak amplitude A_pk = Ax Ay (Ay = 1) and period 2 pi / omega, mm."""

    amplitude_mm: float
    period_mm: float


@dataclass(frozen=True)
class Biophysics:
    """
    A skin patch at the subject's age: the input of :func:`skinage.optics.optical_stack`.

    Attributes
    ----------
    subject
        The subject described.
    layers
        Layers in depth order, top first.
    dej
        The corrugation of the LE/PD interface (amplitude 0 for the 3-layer model).
    surface
        Roughness and sebum of the outer surface.
    baseline
        The age-30 values used (defaults with the user's overrides); blood and melanosome content
        (``hb_g_per_l``, ``oxygen_saturation``, ``eumelanin_g_per_l``, ``pheomelanin_g_per_l``) do not age.
    model
        Whose defaults: ``"paper"`` or ``"calibrated"`` (:data:`MODELS`).
    """

    subject: Subject
    layers: tuple[LayerBiophysics, ...]
    dej: Dej
    surface: Surface
    baseline: Baseline
    model: str = "paper"

    def to_dict(self) -> dict[str, object]:
        """Everything as a JSON-ready dict: the output of ``skinage describe --json``."""
        out = asdict(self)
        out["layers"] = list(out["layers"])
        return out


def _decades_after_base(age_years: float) -> float:
    # Time since the age-30 base in decades; the base values hold below 30 (docs/science-notes.md §4).
    return max(age_years - BASE_AGE_YEARS, 0.0) / 10.0


def _thinned(d30_mm: float, rate_per_decade: float, decades: float) -> float:
    # [IG15] Table 1 thickness decrease per decade, compounding (docs/science-notes.md §4, reading B).
    return d30_mm * (1.0 - rate_per_decade) ** decades


def _declined(value30: float, rate_per_decade: float, decades: float) -> float:
    # [IG15] Eqs. 3 and 4: v' = v - dt r v, linear from the age-30 value (docs/science-notes.md §0), stopping at 0.
    return value30 * max(0.0, 1.0 - decades * rate_per_decade)


def _sebum_um(b: Baseline, subject: Subject) -> float:
    # [PSD79] via docs/science-notes.md §5: men's output is unchanged to 80; women's falls between 50 and 70.
    if subject.sex == "male":
        return b.sebum_um
    start, end = SEBUM_WOMEN_AGES_YEARS  # linear between them, flat outside
    fraction = min(1.0, max(0.0, (subject.age_years - start) / (end - start)))
    return b.sebum_um * (1.0 + fraction * (SEBUM_WOMEN_ELDERLY_RATIO - 1.0))


def _collagen(b: Baseline, layer: str, decades: float, age_years: float) -> SkewNormal:
    # [IG15] section 4.4: location, scale and skew rise linearly over 30-80 [BBF*91]; the aged values must stay
    # inside the accepted ranges of the base values.
    aged = {}
    for part in ("location_um", "scale_um", "shape"):
        name = f"collagen_{layer}_{part}"
        value = getattr(b, name) + decades * getattr(b, f"{name}_per_decade")
        _accepted(name).check(f"{name} (aged to {age_years:g} y)", value)
        aged[part] = value
    return SkewNormal(**aged)


def _accepted(name: str) -> Accepted:
    return Baseline.__dataclass_fields__[name].metadata["accepted"]


def _five_layers(b: Baseline, subject: Subject, decades: float) -> tuple[LayerBiophysics, ...]:
    # Chromophores per layer as [IG15] Table 2: melanin in LE; blood (with bilirubin and carotene) in PD, RD;
    # HD blood only, "always set to 5 %" (Table 4 caption); carotene in the SC and LE tissue.
    def layer(key: str, name: str, *, melanin=0.0, blood=0.0, in_blood=False, carotene=0.0, collagen=None):
        return LayerBiophysics(
            name=name,
            thickness_mm=_thinned(getattr(b, f"thickness_{key}_mm"), getattr(b, f"thinning_{key}_per_decade"), decades),
            eta=getattr(b, f"eta_{key}"),
            melanin_fraction=melanin,
            blood_fraction=blood,
            water_fraction=getattr(b, f"water_fraction_{key}"),
            c_bilirubin_g_per_l=b.c_bilirubin_g_per_l if in_blood else 0.0,
            c_carotene_blood_g_per_l=b.c_carotene_blood_g_per_l if in_blood else 0.0,
            c_carotene_g_per_l=carotene,
            collagen=collagen,
        )

    melanin = _declined(b.melanin_fraction, b.melanin_decline_per_decade, decades)  # [IG15] Eq. 3
    hb_rate = b.hb_decline_intrinsic_per_decade + subject.xi * b.hb_decline_extrinsic_per_decade  # [IG15] Eq. 4
    return (
        layer("sc", "stratum_corneum", melanin=b.melanin_share_sc * melanin, carotene=b.c_carotene_epidermis_g_per_l),
        layer("le", "living_epidermis", melanin=melanin, carotene=b.c_carotene_epidermis_g_per_l),
        layer("pd", "papillary_dermis", blood=_declined(b.blood_fraction_pd, hb_rate, decades), in_blood=True,
              collagen=_collagen(b, "pd", decades, subject.age_years)),
        layer("rd", "reticular_dermis", blood=_declined(b.blood_fraction_rd, hb_rate, decades), in_blood=True,
              collagen=_collagen(b, "rd", decades, subject.age_years)),
        layer("hd", "hypodermis", blood=b.blood_fraction_hd),
    )


def _three_layers(five: tuple[LayerBiophysics, ...]) -> tuple[LayerBiophysics, ...]:
    # [IG15] section 6.1: the epidermis has LE's composition over SC + LE; the dermis has RD's over PD + RD,
    # with "a constant collagen fiber density" (no collagen aging: optics uses a fixed gamma); HD unchanged.
    sc, le, pd, rd, hd = five
    epidermis = replace(le, name="epidermis", thickness_mm=sc.thickness_mm + le.thickness_mm)
    dermis = replace(rd, name="dermis", thickness_mm=pd.thickness_mm + rd.thickness_mm, collagen=None)
    return (epidermis, dermis, hd)


def biophysics(subject: Subject, overrides: Overrides | None = None, n_layers: int = 5, model: str = "paper") -> Biophysics:
    """
    The biophysical description of a subject's skin patch at its age.

    Parameters
    ----------
    subject
        Age, sex, skin type, site and exposure xi.
    overrides
        Age-30 values that replace the defaults of :func:`baseline_for` (the aging laws then apply to them).
    n_layers
        5 (SC, LE, PD, RD, HD; [IG15] section 4.1) or 3 (the simplified model of [IG15] section 6.1).
    model
        ``"paper"`` or ``"calibrated"``: whose defaults :func:`baseline_for` gives.

    Returns
    -------
    Biophysics
        Layers in depth order, DEJ, surface, and the age-30 values used.

    Raises
    ------
    SkinageValueError
        If ``n_layers`` is not 3 or 5, or an aged value leaves its accepted range: the collagen parameters,
        or a DEJ amplitude above 0.9 min(d_LE, d_PD) (the junction would cross a neighbouring interface).

    References
    ----------
    [IG15] sections 4.1-4.4, 6.1, Eqs. 1, 3, 4; docs/science-notes.md §§0, 4-7.

    Examples
    --------
    >>> bio = biophysics(Subject(age_years=80, skin_type="I", xi=0.0), Overrides(blood_fraction_pd=0.084))
    >>> round(bio.layers[2].blood_fraction, 4)  # [IG15] Fig. 10: 8.4 % -> 5.9 %
    0.0588
    """
    if n_layers not in LAYER_COUNTS:
        raise SkinageValueError("n_layers", n_layers, "5 or 3")
    base = baseline_for(subject, model)
    if overrides is not None:
        base = replace(base, **overrides.given())
    decades = _decades_after_base(subject.age_years)
    five = _five_layers(base, subject, decades)
    amplitude = _declined(base.dej_amplitude_mm, base.dej_flattening_per_decade, decades)  # [IG15] section 4.1
    room = DEJ_MAX_FILL * min(five[1].thickness_mm, five[2].thickness_mm)
    if n_layers == 5 and amplitude > room:
        raise SkinageValueError(
            f"dej_amplitude_mm (aged to {subject.age_years:g} y)", amplitude, f"[0, {room:.4g}] mm = 0.9 min(d_LE, d_PD)"
        )
    rz = base.rz_um + decades * base.rz_increase_um_per_decade  # [IG15] Fig. 5, linear in age
    return Biophysics(
        subject=subject,
        layers=five if n_layers == 5 else _three_layers(five),
        dej=Dej(amplitude_mm=amplitude if n_layers == 5 else 0.0, period_mm=base.dej_period_mm),
        surface=surface(rz_um=rz, sebum_um=_sebum_um(base, subject)),
        baseline=base,
        model=model,
    )
