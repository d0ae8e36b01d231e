"""Bad input: ValueError with the command's one-line message, its options written as keywords,
so the message names the keyword that was wrong."""
import pytest

import normgen
from conftest import cli_error

CASES = [
    # (call, the same input on the command line, the keyword the message must name)
    (lambda: normgen.DeviceConfig(width=5), ["ref", "--width", "5"], "width"),
    (lambda: normgen.DeviceConfig(cos_width=49), ["ref", "--cos-width", "49"], "cos_width"),
    (lambda: normgen.DeviceConfig(rounding="round"), ["ref", "--rounding", "round"], "rounding"),
    (lambda: normgen.DeviceConfig(carry_in=2), ["ref", "--carry-in", "2"], "carry_in"),
    (lambda: normgen.DeviceConfig(counter_width=1), ["ref", "--counter-width", "1"], "counter_width"),
    (lambda: normgen.DeviceConfig("literal"), ["ref", "--variant", "literal"], "variant"),
    (lambda: normgen.DeviceConfig(ff_set="floating"), ["ref", "--ff-set", "floating"], "ff_set"),
    (lambda: normgen.DeviceConfig(counter_load="n-4"), ["ref", "--counter-load", "n-4"], "counter_load"),
    (lambda: normgen.reference_line(pixels=2), ["ref", "--pixels", "2"], "pixels"),
    (lambda: normgen.reference_line(pixels=70000), ["ref", "--pixels", "70000"], "pixels"),
    (lambda: normgen.reference_line(na=(0, 0, 0)), ["ref", "--na", "0.0,0.0,0.0"], "na"),
    (lambda: normgen.reference_line(na=(1, 0, 0), nb=(-1, 0, 0)), ["ref", "--na", "1,0,0", "--nb", "-1,0,0"], "nb"),
    (lambda: normgen.reference_line(nb="1,2"), ["ref", "--nb", "1,2"], "nb"),
    (lambda: normgen.reference_line(setup_guard_bits=3), ["ref", "--setup-guard-bits", "3"], "setup_guard_bits"),
    (lambda: normgen.sweep(widths="5..7"), ["sweep", "--widths", "5..7"], "widths"),
    (lambda: normgen.sweep(forms="nope"), ["sweep", "--forms", "nope"], "forms"),
    (lambda: normgen.sweep(psi_deg=180), ["sweep", "--psi-deg", "180"], "psi_deg"),
    (lambda: normgen.sweep(psi_deg=float("nan")), ["sweep", "--psi-deg", "nan"], "psi_deg"),
    (lambda: normgen.sweep(psi_deg=10, random_pairs=3), ["sweep", "--psi-deg", "10", "--random-pairs", "3"], "psi_deg"),
    (lambda: normgen.sweep(seed=3), ["sweep", "--seed", "3"], "seed"),
    (lambda: normgen.sweep(threads=0), ["sweep", "--threads", "0"], "threads"),
    (lambda: normgen.sweep(shard="3/2"), ["sweep", "--shard", "3/2"], "shard"),
    (lambda: normgen.sweep(pixels=[2]), ["sweep", "--pixels", "2"], "pixels"),
    (lambda: normgen.widths(pixels=[2]), ["widths", "--pixels", "2"], "pixels"),
    (lambda: normgen.widths(pixels=[256], min_pixels=300), ["widths", "--pixels", "256", "--min-pixels", "300"], "min_pixels"),
    (lambda: normgen.widths(pixels=[64], target_shade8=0), ["widths", "--pixels", "64", "--target-shade8", "0"], "target_shade8"),
    (lambda: normgen.widths(pixels=[64], psi_min_deg=100, psi_max_deg=50),
     ["widths", "--pixels", "64", "--psi-min-deg", "100", "--psi-max-deg", "50"], "psi_min_deg"),
    (lambda: normgen.widths(pixels="3..16384"), ["widths", "--pixels", "3..16384"], "pixels"),
    (lambda: normgen.widths(pixels=[64], setup_error_lsb=5), ["widths", "--pixels", "64", "--setup-error-lsb", "5"], "setup_error_lsb"),
    (lambda: normgen.render("cube", 64), ["render", "--surface", "cube", "--size", "64", "--csv", "/dev/null"], "surface"),
    (lambda: normgen.render("sphere", 4), ["render", "--surface", "sphere", "--size", "4", "--csv", "/dev/null"], "size"),
    (lambda: normgen.render(form="nope"), ["render", "--surface", "sphere", "--size", "256", "--form", "nope", "--csv", "/dev/null"], "form"),
    (lambda: normgen.render(specular_exp=0), ["render", "--surface", "sphere", "--size", "256", "--specular-exp", "0", "--csv", "/dev/null"], "specular_exp"),
    (lambda: normgen.render(width=50), ["render", "--surface", "sphere", "--size", "256", "--width", "50", "--csv", "/dev/null"], "width"),
]


@pytest.mark.parametrize("call, argv, keyword", CASES, ids=[" ".join(c[1][:3]) for c in CASES])
def test_bad_input_raises_the_commands_message(call, argv, keyword):
    expected = cli_error(*argv)
    with pytest.raises(ValueError) as raised:
        call()
    message = str(raised.value)
    assert message == expected
    assert keyword in message and "--" not in message


def test_too_many_pixel_rows_name_per_pixel():
    expected = cli_error("sweep", "--widths", "6..48", "--pixels", "1048576", "--per-pixel-csv", "/dev/null")
    with pytest.raises(ValueError) as raised:
        normgen.sweep(widths="6..48", pixels=[1 << 20], per_pixel=True)
    assert str(raised.value) == expected.replace("per_pixel_csv", "per_pixel")  # the keyword of --per-pixel-csv


def test_a_form_other_than_the_device_is_refused_by_reference_line():
    with pytest.raises(ValueError, match="form must be patent"):
        normgen.reference_line(config=normgen.DeviceConfig(form="reinsch"))


def test_a_value_of_no_kind_raises_type_error():
    with pytest.raises(TypeError, match="width"):
        normgen.DeviceConfig(width={"w": 5})
