"""normgen in Python: the exploration engine of the UA 18419 U normal generator (docs/python.md).

Each function is one `normgen` command, with its options as keywords (``--cos-width`` is
``cos_width``) and its defaults, computed in this process by the same C++ as the command (no
SystemC, no CSV file in between), except :func:`run`, which runs a simulation in a subprocess of the
``normgen`` binary (SystemC elaborates once per process).

=====================  ========================================
``normgen ref``         :func:`reference_line` (with :class:`DeviceConfig`)
``normgen sweep``       :func:`sweep`
``normgen widths``      :func:`widths`
``normgen render``      :func:`render`
``normgen run``         :func:`run`
=====================  ========================================

Bad input raises ``ValueError`` with the command's one-line message, its options written as the
keywords (``width must be an integer in [6, 48], got 5``). Long calls release the GIL; Ctrl-C
interrupts them (``KeyboardInterrupt``).
"""
import io
import numbers
import os
import shutil
import subprocess
import tempfile
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from . import _normgen
from ._normgen import __version__

__all__ = ["DeviceConfig", "reference_line", "sweep", "widths", "render", "RenderResult", "run", "RunResult",
           "read_sweep_csv", "read_widths_csv", "read_line_csv", "DEFAULT_WIDTHS_FORMS", "FORMS"]

# `normgen widths --forms` by default: the listed forms of the sweep with their documented parameters.
DEFAULT_WIDTHS_FORMS = _normgen.default_widths_forms
# Every form of the table (`normgen sweep --forms`), in its order; a parameterised one with its documented example.
FORMS = tuple(_normgen.forms)
_DEVICE_KEYWORDS = ("variant", "width", "cos_width", "rounding", "carry_in", "counter_width", "ff_set", "ff41_d",
                    "mux_select", "start_edge", "pin27_wiring", "counter_load")


def _text(keyword, value):
    """A keyword's value as the command line's text: lists comma-separated, reals exactly (repr)."""
    if isinstance(value, str):
        return value
    if isinstance(value, (bool, np.bool_)):
        return str(int(value))
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        return repr(float(value))
    if isinstance(value, (list, tuple, np.ndarray, range)):
        return ",".join(_text(keyword, v) for v in value)
    raise TypeError(f"{keyword}: expected a number, a string or a list of them, got {type(value).__name__}")


def _options(**keywords):
    """The given keywords (None: not given, the command's default) as {'--option': text}."""
    return {"--" + k.replace("_", "-"): _text(k, v) for k, v in keywords.items() if v is not None}


def _command(name, options):
    """The command line that gives the same result, for the CSV header key `command`."""
    return " ".join([f"normgen {name}"] + [f"{k} {v}" for k, v in options.items()])


def _frame(text, text_columns=(), int_columns=()):
    """A command's CSV text as a DataFrame: its `# key=value` lines into .attrs['header'], the
    text columns as strings, the integer columns nullable Int64 (an axis a form does not use is
    empty: <NA>)."""
    header, rows = {}, []
    for line in text.splitlines(keepends=True):
        if not line.startswith("#"):
            rows.append(line)
            continue
        key, equals, value = line[2:].rstrip("\n").partition("=")
        if equals:
            header[key] = value
    # Only an empty cell is missing: a note or a form name is never read as NaN.
    frame = pd.read_csv(io.StringIO("".join(rows)), dtype={c: "string" for c in text_columns}, keep_default_na=False,
                        na_values=[""])
    for column in set(int_columns).intersection(frame.columns):
        frame[column] = frame[column].astype("Int64")
    frame.attrs["header"] = header
    return frame


def _read(path):
    with open(path) as f:
        return f.read()


# The sweep's CSVs, as tools/plots/sweep_csv.py reads them.
_SWEEP_TEXT = ("form", "rounding", "na", "nb")
_SWEEP_INT = ("width", "cos_width", "carry_in", "pixels", "pair_seed", "first_pixel_over_threshold", "overflow_count",
              "multipliers", "adders", "register_bits", "table_bits", "pipeline_stages", "setup_normals", "t", "x_code",
              "y_code", "z_code", "overflow")
# The widths CSV: its configuration's axes are empty where no configuration qualifies.
_WIDTHS_TEXT = ("form", "kind", "rounding", "worst_na", "worst_nb", "note")
_WIDTHS_INT = ("pixels", "width", "cos_width", "carry_in", "multipliers", "adders", "register_bits", "table_bits",
               "lines_searched", "min_pixels", "worst_pixels", "bound_pixels", "setup_state_bits", "setup_coef_bits",
               "setup_coef_exp_bits", "setup_guard_bits", "setup_units", "setup_clocks")


def read_sweep_csv(path):
    """A `normgen sweep` CSV file (summary or per-pixel) as :func:`sweep` returns it."""
    return _frame(_read(path), _SWEEP_TEXT, _SWEEP_INT)


def read_widths_csv(path):
    """A `normgen widths` CSV file as :func:`widths` returns it."""
    return _frame(_read(path), _WIDTHS_TEXT, _WIDTHS_INT)


def read_line_csv(path):
    """A per-pixel line CSV file (`normgen ref --csv`, `normgen run --csv`) as :func:`reference_line` returns it."""
    frame = _frame(_read(path), ("overflow_blocks",))
    frame["overflow_blocks"] = frame["overflow_blocks"].fillna("").astype(object)
    return frame


class DeviceConfig:
    """The device: `normgen ref`/`run`'s device options, checked as the command checks them.

    variant: 'corrected' (default) or 'patent', the preset of every switch; width, cos_width: W and C,
    6..48 (24); rounding: 'truncate'|'nearest', carry_in: 0|1 (the preset's); counter_width: 2..32
    (16); ff_set, ff41_d, mux_select, start_edge, pin27_wiring, counter_load: the open-point
    switches (docs/open-points.md). form: the recurrence form of :func:`render` (default 'patent',
    the device; :func:`reference_line` computes the device only). A bad value raises ValueError
    naming its field. ``describe()`` is the `# key=value` header the CSVs carry.
    """

    def __init__(self, variant="corrected", *, form="patent", width=None, cos_width=None, rounding=None,
                 carry_in=None, counter_width=None, ff_set=None, ff41_d=None, mux_select=None, start_edge=None,
                 pin27_wiring=None, counter_load=None):
        given = dict(variant=variant, width=width, cos_width=cos_width, rounding=rounding, carry_in=carry_in,
                     counter_width=counter_width, ff_set=ff_set, ff41_d=ff41_d, mux_select=mux_select,
                     start_edge=start_edge, pin27_wiring=pin27_wiring, counter_load=counter_load)
        self._options = _options(**given)
        keys = _normgen._device_config(self._options)
        self.max_pixels = int(keys.pop("max_pixels"))
        self._describe = keys
        _normgen._check_form(_text("form", form))
        self.form = form
        self.variant = keys["variant"]
        self.width = int(keys["width"])
        self.cos_width = int(keys["cos_width"])
        self.rounding = keys["rounding"]
        self.carry_in = int(keys["carry_in"])
        self.counter_width = int(keys["counter_width"])

    def describe(self):
        """The configuration as the CSV headers' `# key=value` lines: {key: text}."""
        return dict(self._describe)

    def __repr__(self):
        return "DeviceConfig(" + ", ".join(f"{k}={v}" for k, v in self._describe.items()) + f", form={self.form})"


def reference_line(na=(0, 0, 1), nb=(1, 0, 0), pixels=16, config=None, *, setup="exact", setup_guard_bits=None):
    """`normgen ref --csv`: one line through the bit-accurate reference arithmetic.

    na, nb: the end normals (3 numbers each; normalised as the command does); pixels: n, 3 .. the
    line counter 14 holds; config: a :class:`DeviceConfig` (default: the corrected device);
    setup: 'exact' or 'device' (the set-up unit of docs/setup-unit.md) with setup_guard_bits.
    Returns a DataFrame with the columns of the per-pixel CSV (docs/csv-format.md), a row per t:
    codes as int64 (raw two's complement of W bits), decoded normal, ideal slerp, errors, overflow
    flags and wrapped blocks, err_shade8_lsb; ``.attrs['header']`` holds its `# key=value` header.
    Equal to the CSV cell for cell.
    """
    config = config if config is not None else DeviceConfig()
    if config.form != "patent":
        raise ValueError(f"reference_line computes the device (normgen ref): its config's form must be patent, "
                         f"got '{config.form}'")
    options = dict(config._options)
    options.update(_options(na=na, nb=nb, pixels=pixels, setup=setup, setup_guard_bits=setup_guard_bits))
    result = _normgen._reference_line(options)
    frame = pd.DataFrame(result["columns"])
    frame["overflow_blocks"] = frame["overflow_blocks"].astype(object)
    frame.attrs["header"] = dict(result["header"])
    return frame


def sweep(*, forms="patent", variant="corrected", widths=None, cos_widths=None, rounding=None, carry_in=None,
          pixels=256, psi_deg=None, random_pairs=None, lines=None, seed=None, threshold_shade8=0.5, threads=None,
          shard=None, setup="exact", setup_guard_bits=None, per_pixel=False, progress=None):
    """`normgen sweep`: accuracy and cost over a grid of forms x widths x lines (docs/exploration.md).

    Lists are Python lists or the command's text ('12..20', '12..24:4'). widths, cos_widths: W and C
    (default 24); rounding, carry_in: the variant's; pixels: 256; psi_deg: 45 (or random_pairs K
    with seed, or lines=FILE); threads: every core. progress: None or a callable
    ``progress(points_done, points_total, normals_done, seconds)``, called about 5 times a second.
    Returns the summary CSV's rows as a DataFrame (read as :func:`read_sweep_csv` reads the CSV),
    its header keys in ``.attrs['header']``; with per_pixel=True (`--per-pixel-csv`, at most 5e6
    pixel rows) a pair (summary, per-pixel rows).
    """
    options = _options(forms=forms, variant=variant, widths=widths, cos_widths=cos_widths, rounding=rounding,
                       carry_in=carry_in, pixels=pixels, psi_deg=psi_deg, random_pairs=random_pairs,
                       lines=None if lines is None else os.fspath(lines), seed=seed, threshold_shade8=threshold_shade8,
                       threads=threads, shard=shard, setup=setup, setup_guard_bits=setup_guard_bits)
    summary, pixels = _normgen._sweep(options, _command("sweep", options), bool(per_pixel), progress)
    if not per_pixel:
        return _frame(summary, _SWEEP_TEXT, _SWEEP_INT)
    return _frame(summary, _SWEEP_TEXT, _SWEEP_INT), _frame(pixels, _SWEEP_TEXT, _SWEEP_INT)


def widths(*, pixels, target_shade8=0.5, target_deg=None, min_pixels=3, setup_error_lsb=0.5,
           forms=DEFAULT_WIDTHS_FORMS, psi_min_deg=0.0, psi_max_deg=179.9, threads=None, seed=1, objective="area",
           progress=None):
    """`normgen widths`: per form, n and target, the cheapest configuration whose proven bound meets
    the target on every span of min_pixels..n (kind certified) and the cheapest the adversarial
    search cannot break (kind unbroken); docs/error-bound.md. objective: area (lowest total GE),
    rate (most normals/s) or area-per-rate, as `--objective`.

    pixels: n, a list (or '64,256', '3..16384' ranges); target_shade8 (and target_deg): lists, one
    answer each; threads: every core. progress: None or ``progress(form, n)`` before each step.
    Returns the widths CSV's rows as a DataFrame (as :func:`read_widths_csv` reads the CSV).
    """
    options = _options(pixels=pixels, target_shade8=target_shade8, target_deg=target_deg, min_pixels=min_pixels,
                       setup_error_lsb=setup_error_lsb, forms=forms, psi_min_deg=psi_min_deg, psi_max_deg=psi_max_deg,
                       threads=threads, seed=seed, objective=objective)
    return _frame(_normgen._widths(options, _command("widths", options), progress), _WIDTHS_TEXT, _WIDTHS_INT)


@dataclass
class RenderResult:
    """What :func:`render` draws: ``images[name]`` is a size x size array (row 0 at the top) for
    covered (bool), span_pixels, span_t (int64), shade_truth, shade_exact, shade_device,
    shade_linear_renorm, shade_gouraud (8-bit shades as reals), err_shade8_lsb (|device - exact|),
    err_normal_shade8_lsb; NaN (0 for the integers) where no span drew. ``info``: the
    configuration, the rasteriser's counts and each method's max and mean error (shade LSB)."""
    images: dict
    info: dict = field(default_factory=dict)

    def frame(self):
        """The covered pixels as the rows of `normgen render --csv`: px, py, then the columns."""
        py, px = np.nonzero(self.images["covered"])
        columns = {"px": px, "py": py}
        for name in ("span_pixels", "span_t", "shade_truth", "shade_exact", "shade_device", "shade_linear_renorm",
                     "shade_gouraud", "err_shade8_lsb", "err_normal_shade8_lsb"):
            columns[name] = self.images[name][py, px]
        return pd.DataFrame(columns)


def render(surface="sphere", size=256, *, form="patent", width=24, cos_width=24, rounding="nearest", carry_in=1,
           specular_exp=20.0, config=None, model="ref", binary=None):
    """`normgen render`: a procedural surface (sphere, torus, bulb, icosphere) with Phong shading,
    every span's normals through the form at the widths (docs/render.md).

    size: 8..2048; config: a :class:`DeviceConfig` whose form, width, cos_width, rounding and
    carry_in replace the keywords. model: 'ref' (the reference arithmetic, in this process) or
    'pin'/'tlm' (the SystemC models, in a subprocess of the normgen binary, as :func:`run`).
    Returns a :class:`RenderResult`.
    """
    if config is not None:
        form, width, cos_width, rounding, carry_in = (config.form, config.width, config.cos_width, config.rounding,
                                                      config.carry_in)
    options = _options(surface=surface, size=size, form=form, width=width, cos_width=cos_width, rounding=rounding,
                       carry_in=carry_in, specular_exp=specular_exp)
    if model == "ref":
        result = _normgen._render(options)
        return RenderResult(dict(result["images"]), dict(result["info"]))
    return _render_simulated(options, model, binary)


def _render_simulated(options, model, binary):
    with tempfile.TemporaryDirectory(prefix="normgen-render-") as scratch:
        path = os.path.join(scratch, "render.csv")
        _run_binary(binary, "render", dict(options, **{"--model": model, "--csv": path}), quiet=True)
        frame = _frame(_read(path))
    size = int(frame.attrs["header"]["size"])
    px, py = frame["px"].to_numpy(), frame["py"].to_numpy()
    images = {"covered": np.zeros((size, size), dtype=bool)}
    images["covered"][py, px] = True
    for name in ("span_pixels", "span_t"):
        images[name] = np.zeros((size, size), dtype=np.int64)
        images[name][py, px] = frame[name].to_numpy()
    for name in ("shade_truth", "shade_exact", "shade_device", "shade_linear_renorm", "shade_gouraud",
                 "err_shade8_lsb", "err_normal_shade8_lsb"):
        images[name] = np.full((size, size), np.nan)
        images[name][py, px] = frame[name].to_numpy(dtype=float)
    return RenderResult(images, dict(frame.attrs["header"]))


def _binary(binary):
    """The normgen binary: `binary`, $NORMGEN_BINARY, `normgen` on PATH, or the build this package came from."""
    candidates = [binary, os.environ.get("NORMGEN_BINARY"), shutil.which("normgen")]
    try:
        from . import _paths
        if _paths.binary_dir:
            candidates.append(os.path.join(_paths.binary_dir, "normgen"))
        candidates.append(os.path.join(_paths.source_dir, "build", "normgen"))
    except ImportError:
        pass
    for candidate in candidates:
        if candidate and os.path.isfile(candidate) and os.access(candidate, os.X_OK):
            return candidate
    raise FileNotFoundError("normgen binary not found: build it (cmake --build --preset default), put it on PATH, "
                            "set NORMGEN_BINARY or pass binary=")


def _keyword_text(message):
    """The command's one-line message with each --option as its keyword, as the module's errors are."""
    import re
    return re.sub(r"(^|[^A-Za-z0-9_-])--([a-z][a-z0-9-]*)", lambda m: m.group(1) + m.group(2).replace("-", "_"),
                  message)


def _run_binary(binary, command, options, quiet=False):
    argv = [_binary(binary), command]
    for name, value in options.items():
        argv += [name] if value is True else [name, value]
    if quiet:
        argv.append("--quiet")
    done = subprocess.run(argv, capture_output=True, text=True)
    if done.returncode == 2:  # bad input: one line `normgen CMD: error: ...`
        line = next((l for l in done.stderr.splitlines() if ": error: " in l), done.stderr.strip())
        raise ValueError(_keyword_text(line.split(": error: ", 1)[-1]))
    if done.returncode not in (0, 1):
        raise RuntimeError(f"normgen {command} exited {done.returncode}: {done.stderr.strip()}")
    return done


@dataclass
class RunResult:
    """What :func:`run` returns: ``frame``, the per-pixel rows of the (first) line as
    `normgen run --csv` writes them (as :func:`read_line_csv` reads them); ``findings``, the
    checkers' lines from standard error (``Error: normgen/handshake: ...``); ``exit_code``, 0 when
    every check held, 1 when a scoreboard or protocol check failed; ``report``, the text report."""
    frame: pd.DataFrame
    findings: list
    exit_code: int
    report: str

    @property
    def passed(self):
        return self.exit_code == 0


def run(na=(0, 0, 1), nb=(1, 0, 0), pixels=16, config=None, *, model="pin", binary=None, **options):
    """`normgen run`: one line through the pin-level model (model='pin'), the TLM model ('tlm') or
    the Verilated RTL ('rtl'), with the Fig. 5 driver and every checker, in a subprocess of the
    normgen binary (SystemC elaborates once per process; :func:`_binary` says where it is found).

    config: a :class:`DeviceConfig`; every other option of `normgen run` as a keyword (clock_ns,
    setup, misuse, misuse_after, delays, vcd, ...; True for a flag). Returns a :class:`RunResult`;
    bad input raises ValueError with the command's message.
    """
    config = config if config is not None else DeviceConfig()
    given = dict(config._options)
    given.update(_options(na=na, nb=nb, pixels=pixels, model=model))
    given.update({"--" + k.replace("_", "-"): (True if v is True else _text(k, v)) for k, v in options.items()
                  if v is not None and v is not False})
    with tempfile.TemporaryDirectory(prefix="normgen-run-") as scratch:
        path = os.path.join(scratch, "line.csv")
        done = _run_binary(binary, "run", dict(given, **{"--csv": path}))
        frame = read_line_csv(path)
    findings = [l for l in done.stderr.splitlines() if not l.startswith("normgen: wrote ")]
    return RunResult(frame, findings, done.returncode, done.stdout)
