"""Biophysics: the paper's tables and Fig. 10, the docs/science-notes.md §9b fixture, the aging trends, overrides."""

import dataclasses
import json
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from skinage.biophysics import Baseline, Overrides, baseline_for, biophysics
from skinage.errors import SkinageValueError
from skinage.subject import FINER_SITES, SEXES, SITES, SKIN_TYPES, Subject

NAMES_5 = ["stratum_corneum", "living_epidermis", "papillary_dermis", "reticular_dermis", "hypodermis"]


def _layer(bio, name):
    return next(layer for layer in bio.layers if layer.name == name)


class TestPaperTables:
    def test_table_1_at_age_30(self):
        bio = biophysics(Subject(age_years=30.0, site="forearm"))
        assert [layer.name for layer in bio.layers] == NAMES_5
        assert [layer.thickness_mm for layer in bio.layers] == pytest.approx([0.02, 0.08, 0.18, 1.82, 5.9])
        assert [layer.eta for layer in bio.layers] == pytest.approx([1.53, 1.34, 1.395, 1.39, 1.44])

    def test_table_2_and_table_4_caption(self):
        bio = biophysics(Subject(age_years=30.0))
        assert [layer.water_fraction for layer in bio.layers] == pytest.approx([0.05, 0.2, 0.5, 0.7, 0.7])
        sc, le, pd, rd, hd = bio.layers
        assert sc.c_carotene_g_per_l == le.c_carotene_g_per_l == pytest.approx(2.1e-4)
        assert pd.c_carotene_blood_g_per_l == rd.c_carotene_blood_g_per_l == pytest.approx(7.0e-5)
        assert pd.c_bilirubin_g_per_l == rd.c_bilirubin_g_per_l == pytest.approx(0.05)
        assert hd.blood_fraction == pytest.approx(0.05)
        assert sc.melanin_fraction == pd.melanin_fraction == 0.0 and sc.blood_fraction == le.blood_fraction == 0.0
        b = bio.baseline
        assert (b.eumelanin_g_per_l, b.pheomelanin_g_per_l, b.hb_g_per_l, b.oxygen_saturation) == (80.0, 12.0, 150.0, 0.75)

    @pytest.mark.parametrize("skin_type", SKIN_TYPES)
    def test_type_melanin_inside_fig_12_ranges(self, skin_type):
        # [IG15] Fig. 12: I < 3 %, II 3-5 %, III 5-15 %, IV 15-25 %, V 25-35 %, VI >= 35 %.
        ranges = {"I": (0, 0.03), "II": (0.03, 0.05), "III": (0.05, 0.15), "IV": (0.15, 0.25), "V": (0.25, 0.35),
                  "VI": (0.35, 1.0)}
        lo, hi = ranges[skin_type]
        theta = biophysics(Subject(skin_type=skin_type)).layers[1].melanin_fraction
        assert lo <= theta < hi
        # docs/science-notes.md §7's representative value inside each range: 2, 4, 10, 20, 30, 40 %.
        representative = {"I": 0.02, "II": 0.04, "III": 0.10, "IV": 0.20, "V": 0.30, "VI": 0.40}
        assert theta == pytest.approx(representative[skin_type], rel=1e-13)


class TestAgingLaws:
    def test_fig_10_blood_decline(self):
        # [IG15] Fig. 10: xi = 0, ages 30 -> 80: PD 8.4 % -> 5.9 %, RD 7.4 % -> 5.2 % (one decimal in %); exactly,
        # Eq. 4 over 5 decades at the intrinsic r = 6 %/decade: theta (1 - 5 * 0.06), rounding only.
        overrides = Overrides(blood_fraction_pd=0.084, blood_fraction_rd=0.074)
        old = biophysics(Subject(age_years=80.0, skin_type="I", site="forearm", xi=0.0), overrides)
        assert _layer(old, "papillary_dermis").blood_fraction == pytest.approx(0.059, abs=0.0005)
        assert _layer(old, "reticular_dermis").blood_fraction == pytest.approx(0.052, abs=0.0005)
        assert _layer(old, "papillary_dermis").blood_fraction == pytest.approx(0.084 * (1 - 5 * 0.06), rel=1e-13)
        assert _layer(old, "reticular_dermis").blood_fraction == pytest.approx(0.074 * (1 - 5 * 0.06), rel=1e-13)

    @pytest.mark.parametrize("skin_type", SKIN_TYPES)
    @pytest.mark.parametrize("sex", SEXES)
    @pytest.mark.parametrize("xi", [0.0, 1.0])
    def test_eq_3_melanin_at_80_is_60_percent(self, skin_type, sex, xi):
        # Eq. 3 with r = 8 %/decade over 5 decades, independent of sex and exposure [GS79]: 1 - 5 * 0.08 = 0.6,
        # an identity (rounding only).
        young = biophysics(Subject(age_years=30.0, sex=sex, skin_type=skin_type, xi=xi)).layers[1].melanin_fraction
        old = biophysics(Subject(age_years=80.0, sex=sex, skin_type=skin_type, xi=xi)).layers[1].melanin_fraction
        assert old == pytest.approx(0.6 * young, rel=1e-13)

    def test_eq_4_full_exposure_leaves_20_percent(self):
        # docs/science-notes.md §0: with xi = 1, 6 + 10 = 16 %/decade (Eq. 4) -> 20 % of the base value at 80 (not
        # 41.8 % compounded), an identity (rounding only); at xi = 0.5, 11 %/decade -> 45 %.
        for xi, left in ((1.0, 0.2), (0.5, 0.45)):
            young = biophysics(Subject(age_years=30.0, xi=xi))
            old = biophysics(Subject(age_years=80.0, xi=xi))
            for name in ("papillary_dermis", "reticular_dermis"):
                assert _layer(old, name).blood_fraction == pytest.approx(left * _layer(young, name).blood_fraction,
                                                                          rel=1e-13)  # fmt: skip
        old = biophysics(Subject(age_years=80.0, xi=1.0))
        assert _layer(old, "hypodermis").blood_fraction == pytest.approx(0.05)  # fixed, Table 4 caption

    def test_ages_below_30_hold_the_base_values(self):
        assert biophysics(Subject(age_years=20.0)).layers == biophysics(Subject(age_years=30.0)).layers

    def test_stratum_corneum_does_not_thin(self):
        # [IG15] section 3.1: the layers become slimmer "with the exception of the stratum corneum".
        assert biophysics(Subject(age_years=80.0)).layers[0].thickness_mm == pytest.approx(0.02)


# docs/science-notes.md §9b: the consolidated default subject (forearm, female, type II, xi = 0.5), derived by the
# brief's author from the section 0-7 defaults. Values as published (3-4 significant digits).
FIXTURE_9B = {
    30: dict(d=("0.080", "0.180", "1.82", "5.90"), theta_m=0.040, hb=(0.050, 0.040), dej_um=41.7, rz=83, alpha=0.0862,
             sebum=3.00, psi=0.773, alpha_s=0.0666, pd=(2.5, 1.0, 0), rd=(10, 3, 0)),
    55: dict(d=("0.0678", "0.154", "1.559", "2.42"), theta_m=0.032, hb=(0.03625, 0.029), dej_um=20.8, rz=117, alpha=0.1213,
             sebum=2.67, psi=0.833, alpha_s=0.1010, pd=(3.0, 1.5, 1.5), rd=(12, 4.5, 1.5)),
    80: dict(d=("0.0575", "0.132", "1.336", "0.99"), theta_m=0.024, hb=(0.0225, 0.018), dej_um=0.0, rz=151, alpha=0.1560,
             sebum=1.69, psi=0.896, alpha_s=0.1398, pd=(3.5, 2.0, 3.0), rd=(14, 6, 3.0)),
}


@pytest.mark.parametrize("age", sorted(FIXTURE_9B))
def test_consolidated_default_set(age):
    want = FIXTURE_9B[age]
    bio = biophysics(Subject(age_years=float(age), sex="female", skin_type="II", site="forearm", xi=0.5))
    sc, le, pd, rd, hd = bio.layers
    # Thicknesses as printed (2-4 significant digits): each within half a unit of its last printed digit.
    for value, printed in zip([le.thickness_mm, pd.thickness_mm, rd.thickness_mm, hd.thickness_mm], want["d"], strict=True):
        assert value == pytest.approx(float(printed), abs=0.5 * 10.0 ** -len(printed.split(".")[1])), printed
    assert le.melanin_fraction == pytest.approx(want["theta_m"])
    assert (pd.blood_fraction, rd.blood_fraction) == pytest.approx(want["hb"])
    assert bio.dej.amplitude_mm * 1000.0 == pytest.approx(want["dej_um"], abs=0.05)
    assert bio.dej.period_mm == pytest.approx(0.15)
    f = bio.surface
    assert f.rz_um == pytest.approx(want["rz"], abs=0.5)
    assert f.beckmann_alpha == pytest.approx(want["alpha"], abs=5e-5)
    assert f.sebum_um == pytest.approx(want["sebum"], abs=0.005)
    assert f.psi_s == pytest.approx(want["psi"], abs=5e-4)
    assert f.beckmann_alpha_sebum == pytest.approx(want["alpha_s"], abs=5e-5)
    for layer, params in ((pd, want["pd"]), (rd, want["rd"])):
        c = layer.collagen
        assert (c.location_um, c.scale_um, c.shape) == pytest.approx(params)


class TestSitesAndSex:
    def test_palm_outer_layers_are_4_5_times_thicker(self):
        # [IG15] section 6: "its outermost layers are 4-5 times thicker"; no sebaceous glands (docs/science-notes.md §7).
        # docs/science-notes.md §7 defaults: SC and LE x4.5, melanin x0.3, blood x1.2 (multipliers: rounding only).
        palm, forearm = biophysics(Subject(site="palm")), biophysics(Subject(site="forearm"))
        for i in (0, 1):
            assert 4.0 <= palm.layers[i].thickness_mm / forearm.layers[i].thickness_mm <= 5.0
            assert palm.layers[i].thickness_mm == pytest.approx(4.5 * forearm.layers[i].thickness_mm, rel=1e-13)
        assert palm.surface.sebum_um == 0.0
        assert palm.surface.beckmann_alpha_sebum == palm.surface.beckmann_alpha
        assert palm.layers[1].melanin_fraction == pytest.approx(0.3 * forearm.layers[1].melanin_fraction, rel=1e-13)
        for i in (2, 3):
            assert palm.layers[i].blood_fraction == pytest.approx(1.2 * forearm.layers[i].blood_fraction, rel=1e-13)

    def test_face_has_more_blood(self):
        # docs/science-notes.md §7 default: face Hb x1.5 of the forearm's (PD 5 %, RD 4 %); HD fixed at 5 %.
        face, forearm = biophysics(Subject(site="face")), biophysics(Subject(site="forearm"))
        assert (forearm.layers[2].blood_fraction, forearm.layers[3].blood_fraction) == pytest.approx((0.05, 0.04), rel=1e-13)
        for i in (2, 3):
            assert face.layers[i].blood_fraction == pytest.approx(1.5 * forearm.layers[i].blood_fraction, rel=1e-13)
        assert face.layers[4].blood_fraction == forearm.layers[4].blood_fraction == pytest.approx(0.05, rel=1e-13)

    @pytest.mark.parametrize(("site", "within"), sorted(FINER_SITES.items()))
    @pytest.mark.parametrize("skin_type", ["I", "VI"])
    def test_a_finer_site_is_its_table_3_site_in_the_papers_model(self, site, within, skin_type):
        # The paper describes four sites (Table 3); a finer one has every value of the site it lies in.
        for age in (30.0, 75.0):
            a = biophysics(Subject(age_years=age, skin_type=skin_type, site=site, xi=0.8))
            b = biophysics(Subject(age_years=age, skin_type=skin_type, site=within, xi=0.8))
            assert (a.baseline, a.layers, a.surface, a.dej) == (b.baseline, b.layers, b.surface, b.dej)

    @pytest.mark.parametrize("age", [30.0, 50.0, 60.0, 70.0, 80.0])
    def test_sebum_men_never_below_women(self, age):
        # [IG15] Fig. 5 right: sebum production "always greater in men than women" [PSD79] (equal before menopause here).
        men = biophysics(Subject(age_years=age, sex="male")).surface.sebum_um
        women = biophysics(Subject(age_years=age, sex="female")).surface.sebum_um
        assert men >= women
        assert men == pytest.approx(3.0)

    def test_sex_changes_only_the_surface(self):
        men, women = biophysics(Subject(age_years=80.0, sex="male")), biophysics(Subject(age_years=80.0, sex="female"))
        assert men.layers == women.layers and men.dej == women.dej


class TestThreeLayers:
    def test_section_6_1_aggregation(self):
        for age in (30.0, 80.0):
            five = biophysics(Subject(age_years=age), n_layers=5)
            three = biophysics(Subject(age_years=age), n_layers=3)
            sc, le, pd, rd, hd = five.layers
            epi, derm, hypo = three.layers
            assert [layer.name for layer in three.layers] == ["epidermis", "dermis", "hypodermis"]
            assert epi.thickness_mm == pytest.approx(sc.thickness_mm + le.thickness_mm)
            assert derm.thickness_mm == pytest.approx(pd.thickness_mm + rd.thickness_mm)
            assert (epi.melanin_fraction, epi.eta, epi.water_fraction) == (le.melanin_fraction, le.eta, le.water_fraction)
            assert (derm.blood_fraction, derm.eta, derm.water_fraction) == (rd.blood_fraction, rd.eta, rd.water_fraction)
            assert derm.collagen is None and hypo == hd
            assert three.dej.amplitude_mm == 0.0  # flat DEJ

    def test_layer_count_is_checked(self):
        with pytest.raises(SkinageValueError, match="n_layers"):
            biophysics(Subject(), n_layers=4)


class TestOverrides:
    def test_overrides_are_age_30_values_carried_by_the_laws(self):
        bio = biophysics(Subject(age_years=80.0), Overrides(melanin_fraction=0.10, thickness_hd_mm=3.0, rz_um=100.0))
        # The laws applied to the overrides are closed forms: rounding only (1e-13).
        assert bio.layers[1].melanin_fraction == pytest.approx(0.10 * (1 - 5 * 0.08), rel=1e-13)  # Eq. 3
        assert bio.layers[4].thickness_mm == pytest.approx(3.0 * 0.7**5, rel=1e-13)  # Table 1, 30 %/decade
        assert bio.surface.rz_um == pytest.approx(100.0 + 68.0, rel=1e-13)  # Fig. 5: +68 um over 30-80
        assert bio.baseline.melanin_fraction == 0.10

    def test_every_baseline_field_can_be_overridden(self):
        names = {f.name for f in dataclasses.fields(Baseline)}
        assert names == {f.name for f in dataclasses.fields(Overrides)}
        for name in names:
            value = getattr(Baseline(), name)
            assert getattr(biophysics(Subject(), Overrides(**{name: value})).baseline, name) == value

    @pytest.mark.parametrize(
        ("name", "value"),
        [("melanin_fraction", 1.01), ("melanin_fraction", -0.1), ("blood_fraction_pd", float("nan")),
         ("thickness_hd_mm", 0.0), ("eta_sc", 0.9), ("melanin_decline_per_decade", 0.3), ("rz_um", -1.0)],
    )
    def test_bad_override_names_the_parameter(self, name, value):
        with pytest.raises(SkinageValueError) as err:
            Overrides(**{name: value})
        assert err.value.parameter == name

    def test_unknown_name(self):
        with pytest.raises(SkinageValueError, match="override='melanin'"):
            Overrides.from_mapping({"melanin": 0.1})

    def test_dej_must_stay_inside_its_layers(self):
        # docs/science-notes.md §6: A_pk <= 0.9 min(d_LE, d_PD) = 72 um at 30; not clamped, rejected.
        with pytest.raises(SkinageValueError, match="dej_amplitude_mm"):
            biophysics(Subject(), Overrides(dej_amplitude_mm=0.08))

    def test_aged_collagen_must_stay_in_the_gamma_range(self):
        with pytest.raises(SkinageValueError, match=r"collagen_rd_location_um \(aged to 80 y\)"):
            biophysics(Subject(age_years=80.0), Overrides(collagen_rd_location_um=34.0))


def test_to_dict_has_the_describe_json_fields():
    out = json.loads(json.dumps(biophysics(Subject(age_years=80.0)).to_dict()))
    assert [layer["name"] for layer in out["layers"]] == NAMES_5
    for layer in out["layers"]:
        assert {"name", "thickness_mm", "eta", "melanin_fraction", "blood_fraction", "water_fraction"} <= set(layer)
    assert set(out["dej"]) == {"amplitude_mm", "period_mm"}
    assert {"rz_um", "sebum_um", "beckmann_alpha", "beckmann_alpha_sebum"} <= set(out["surface"])
    assert out["subject"]["age_years"] == 80.0
    assert set(out["baseline"]) == {f.name for f in dataclasses.fields(Baseline)}


def test_baseline_for_uses_type_and_site_only():
    assert baseline_for(Subject(age_years=80.0, sex="male", xi=1.0)) == baseline_for(Subject())


subjects = st.builds(
    Subject,
    age_years=st.floats(20.0, 80.0),
    sex=st.sampled_from(SEXES),
    skin_type=st.sampled_from(SKIN_TYPES),
    site=st.sampled_from(SITES),
    xi=st.floats(0.0, 1.0),
)


@settings(max_examples=150, deadline=None)
@given(subject=subjects, later=st.floats(0.0, 60.0))
def test_monotone_aging_trends(subject, later):
    # [IG15] section 3.1: thinner layers (not SC), less melanin and blood, flatter DEJ, rougher surface,
    # less sebum -- for every subject and any later age.
    older = dataclasses.replace(subject, age_years=min(80.0, subject.age_years + later))
    a, b = biophysics(subject), biophysics(older)
    assert b.layers[0].thickness_mm == a.layers[0].thickness_mm
    for young, old in zip(a.layers[1:], b.layers[1:], strict=True):
        assert old.thickness_mm <= young.thickness_mm
    assert b.layers[1].melanin_fraction <= a.layers[1].melanin_fraction
    assert b.layers[2].blood_fraction <= a.layers[2].blood_fraction
    assert b.layers[3].blood_fraction <= a.layers[3].blood_fraction
    assert b.dej.amplitude_mm <= a.dej.amplitude_mm
    assert b.surface.rz_um >= a.surface.rz_um
    assert b.surface.sebum_um <= a.surface.sebum_um
    assert b.surface.beckmann_alpha >= a.surface.beckmann_alpha
    if older.age_years - max(subject.age_years, 30.0) > 1e-6:  # strict once the laws act (beyond rounding)
        assert b.layers[1].thickness_mm < a.layers[1].thickness_mm
        assert b.layers[1].melanin_fraction < a.layers[1].melanin_fraction or a.layers[1].melanin_fraction == 0.0
        assert b.dej.amplitude_mm < a.dej.amplitude_mm
        assert b.surface.rz_um > a.surface.rz_um


def test_docs_list_every_baseline_field():
    # docs/model.md carries the parameter table (value at 30, law, source); it must not fall behind the code.
    text = (Path(__file__).parents[1] / "docs" / "model.md").read_text()
    missing = [f.name for f in dataclasses.fields(Baseline) if f"`{f.name}`" not in text]
    assert missing == []
