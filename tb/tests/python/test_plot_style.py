"""The plots' colours (tools/plots/style.py) come from the form table the module exposes: every form
of the table has a colour of its own, its other parameters shades of it, and the copy of the table
style.py falls back on without the built module is the table."""
import os
import subprocess
import sys

import normgen

PLOTS = os.path.join(os.path.dirname(__file__), "..", "..", "..", "tools", "plots")
sys.path.insert(0, PLOTS)
import style  # noqa: E402


def test_style_reads_the_modules_table_and_its_fallback_equals_it():
    assert style.FORMS == normgen.FORMS
    assert style.FALLBACK_FORMS == normgen.FORMS
    assert set(normgen.DEFAULT_WIDTHS_FORMS.split(",")) <= set(normgen.FORMS)


def test_without_the_module_the_plots_take_the_fallback():
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    done = subprocess.run([sys.executable, "-c", "import style; print(style.FORMS == style.FALLBACK_FORMS)"],
                          cwd=PLOTS, env=env, capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "True", done.stderr


def test_every_form_of_the_table_has_a_distinct_colour():
    names = [spec.split(":")[0] for spec in normgen.FORMS]
    assert set(names) <= set(style.FORM_COLOURS), "a form of the table without a colour of its own: extend FORM_PALETTE"
    colours = [style.form_colour(spec) for spec in normgen.FORMS]
    assert len(set(colours)) == len(colours), dict(zip(normgen.FORMS, colours))
    assert not set(colours) & set(style.SPARE_COLOURS)
    # The bare name and the documented example are the same form, one colour.
    assert [style.form_colour(name) for name in names] == colours


def test_other_parameters_are_distinct_shades_of_the_forms_colour():
    table = {style.form_colour(spec) for spec in normgen.FORMS}
    for spec in normgen.FORMS:
        name, _, example = spec.partition(":")
        if not example:
            continue
        others = [f"{name}:{p}" for p in (0, int(example) // 2, int(example) * 4, int(example) * 16) if p != int(example)]
        shades = [style.form_colour(f) for f in others]
        assert len(set(shades)) == len(shades), dict(zip(others, shades))
        assert not set(shades) & table, dict(zip(others, shades))
