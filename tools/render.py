#!/usr/bin/env python3
"""Side-by-side Phong renders and error maps (docs/render.md), from `normgen render` CSVs or, with
--surface and --size, rendered here through the Python module normgen (docs/python.md) with no CSV.

One render: top row, the shades of the truth (analytic normal; absent for a mesh), exact slerp, the
device at the CSV's configuration, Gouraud and linear interpolation + renormalisation; bottom row,
error maps in 8-bit shade LSB, the device against exact slerp, then every method against the
truth, each with its maximum in the title.
Several (CSVs, or --width/--cos-width lists: one surface at several widths): one column each, the
device's shade above its error against exact slerp.
--panel NAME: one panel of one render alone at full resolution, one image pixel per rendered pixel
(truth, exact, device, gouraud, linear-renorm; or error, the device against exact slerp, on the
error colour map from 0 to max(worst, 0.5) LSB), with no axes or titles."""
import argparse
import os
import sys

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "plots"))
import style  # noqa: E402

SHADES = [
    ("shade_truth", "truth (analytic normal)"),
    ("shade_exact", "exact slerp (double)"),
    ("shade_device", "device"),
    ("shade_gouraud", "Gouraud"),
    ("shade_linear_renorm", "linear + renormalisation"),
]
# (method, reference, title): error maps |method - reference|
ERRORS = [
    ("shade_device", "shade_exact", "device vs exact slerp"),
    ("shade_device", "shade_truth", "device vs truth"),
    ("shade_exact", "shade_truth", "exact slerp vs truth"),
    ("shade_gouraud", "shade_truth", "Gouraud vs truth"),
    ("shade_linear_renorm", "shade_truth", "linear + renorm vs truth"),
]


def read_render_csv(path):
    """Header keys and a dict of image name -> size x size array (NaN where no span drew)."""
    with open(path) as f:
        header = dict(line[2:].rstrip("\n").partition("=")[::2] for line in f if line.startswith("# "))
    try:
        table = pd.read_csv(path, comment="#", dtype=float)
    except pd.errors.EmptyDataError:
        table = pd.DataFrame()
    if table.empty:
        raise ValueError(f"{path}: no rows")
    for required in ("px", "py", "shade_exact", "shade_device", "err_shade8_lsb"):
        if required not in table.columns:
            raise ValueError(f"{path}: no column {required}")
    size = int(header["size"])
    py, px = table["py"].to_numpy().astype(int), table["px"].to_numpy().astype(int)
    images = {}
    for name in table.columns:
        image = np.full((size, size), np.nan)
        image[py, px] = table[name].to_numpy()
        images[name] = image
    return header, images


def render_module(surface, size, form, width, cos_width, rounding, carry_in, specular_exp):
    """The same through the module, no CSV: header keys as the CSV's (those drawn) and the images."""
    import normgen  # only here: CSV input needs no module

    result = normgen.render(surface, size, form=form, width=width, cos_width=cos_width, rounding=rounding,
                            carry_in=carry_in, specular_exp=specular_exp)
    info = result.info
    header = {"surface": info["surface"], "size": str(info["size"]), "form": info["form"], "width": str(info["width"]),
              "specular_exp": f"{info['specular_exp']:g}"}
    for key in ("cos_width", "rounding", "carry_in"):
        header[key] = "" if info[key] is None else str(info[key])
    return header, result.images


def configuration(header):
    text = f"form {header.get('form')}, W={header.get('width')}"
    for key, label in (("cos_width", "C="), ("rounding", ""), ("carry_in", "carry-in ")):
        if header.get(key):
            text += f", {label}{header[key]}"
    return text


def colour_maps():
    return style.colour_map(style.SHADE_CMAP), style.colour_map(style.ERROR_CMAP)


def draw_error(fig, axis, image, title, heat):
    worst = float(np.nanmax(image))
    shown = axis.imshow(image, cmap=heat, vmin=0, vmax=max(worst, 0.5), interpolation="nearest")
    axis.set_title(f"{title}\nmax {worst:.3g} LSB", fontsize=9)
    fig.colorbar(shown, ax=axis, fraction=0.046, pad=0.02)


def draw_methods(header, images):
    size = int(header["size"])
    has_truth = not np.all(np.isnan(images["shade_truth"]))
    shades = [s for s in SHADES if has_truth or s[0] != "shade_truth"]
    errors = [e for e in ERRORS if has_truth or e[1] != "shade_truth"]
    panels = max(len(shades), len(errors))
    fig, axes = plt.subplots(2, panels, figsize=(3.2 * panels, 6.9), squeeze=False)
    grey, heat = colour_maps()
    for axis, (column, title) in zip(axes[0], shades):
        axis.imshow(images[column], cmap=grey, vmin=0, vmax=255, interpolation="nearest")
        axis.set_title(title, fontsize=9)
    for axis, (method, reference, title) in zip(axes[1], errors):
        draw_error(fig, axis, np.abs(images[method] - images[reference]), title, heat)
    for row, used in ((axes[0], len(shades)), (axes[1], len(errors))):
        for axis in row[used:]:
            axis.axis("off")
    fig.suptitle(f"normgen render: {header.get('surface')} {size}x{size}, {configuration(header)}, "
                 f"specular exponent {header.get('specular_exp')} (errors in 8-bit shade LSB)")
    return fig, axes


def draw_row(renders):
    fig, axes = plt.subplots(2, len(renders), figsize=(3.4 * len(renders), 6.9), squeeze=False)
    grey, heat = colour_maps()
    for column, (header, images) in enumerate(renders):
        axes[0][column].imshow(images["shade_device"], cmap=grey, vmin=0, vmax=255, interpolation="nearest")
        axes[0][column].set_title(f"device\n{configuration(header)}", fontsize=9)
        draw_error(fig, axes[1][column], images["err_shade8_lsb"], "device vs exact slerp", heat)
    first = renders[0][0]
    fig.suptitle(f"normgen render: {first.get('surface')} {first.get('size')}x{first.get('size')}, specular exponent "
                 f"{first.get('specular_exp')} (errors in 8-bit shade LSB)")
    return fig, axes


# --panel NAME -> the image it shows
PANELS = {"truth": "shade_truth", "exact": "shade_exact", "device": "shade_device", "gouraud": "shade_gouraud",
          "linear-renorm": "shade_linear_renorm", "error": "err_shade8_lsb"}


def save_panel(images, name, output):
    """One panel at the render's own size: each rendered pixel one image pixel."""
    column = PANELS[name]
    if column not in images or np.all(np.isnan(images[column])):
        raise ValueError(f"--panel {name}: the render has no {column} values (a mesh has no truth)")
    image = images[column]
    grey, heat = colour_maps()
    if name == "error":
        plt.imsave(output, image, cmap=heat, vmin=0, vmax=max(float(np.nanmax(image)), 0.5))
    else:
        plt.imsave(output, image, cmap=grey, vmin=0, vmax=255)


def int_list(text):
    return [int(v) for v in text.split(",")]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("csv", nargs="*", help="per-pixel CSVs written by normgen render --csv (none with --surface)")
    parser.add_argument("output", help="image to write (.png or .svg)")
    parser.add_argument("--panel", choices=sorted(PANELS), help="one panel of one render at full resolution, nothing else")
    module = parser.add_argument_group("rendered here through the module normgen (normgen render's options)")
    module.add_argument("--surface", help="sphere, torus, bulb or icosphere: render it here instead of reading CSVs")
    module.add_argument("--size", type=int, default=256, help="image width and height, pixels (default 256)")
    module.add_argument("--form", default="patent", help="form computing the spans (default patent)")
    module.add_argument("--width", type=int_list, default=[24], help="W, bits; a list draws one column each (default 24)")
    module.add_argument("--cos-width", type=int_list, default=None, help="C, bits, a list as --width (default: W)")
    module.add_argument("--rounding", default="nearest", help="truncate or nearest (default nearest)")
    module.add_argument("--carry-in", type=int, default=1, help="0 or 1 (default 1)")
    module.add_argument("--specular-exp", type=float, default=20.0, help="Phong specular exponent (default 20)")
    args = parser.parse_args(argv)
    if bool(args.surface) == bool(args.csv):
        parser.error("give CSV files or --surface, not both or neither")
    if args.panel and (len(args.csv) > 1 or len(args.width) > 1):
        parser.error("--panel draws one render")
    style.use()
    try:
        if args.surface:
            cos_widths = args.cos_width or args.width
            if len(cos_widths) != len(args.width):
                raise ValueError("--cos-width needs as many widths as --width")
            renders = [render_module(args.surface, args.size, args.form, w, c, args.rounding, args.carry_in,
                                     args.specular_exp) for w, c in zip(args.width, cos_widths)]
        else:
            renders = [read_render_csv(path) for path in args.csv]
        for header, _ in renders:
            int(header["size"])
    except (OSError, ValueError, KeyError) as e:
        print(f"render: error: {e}", file=sys.stderr)
        return 2
    if args.panel:
        try:
            save_panel(renders[0][1], args.panel, args.output)
        except ValueError as e:
            print(f"render: error: {e}", file=sys.stderr)
            return 2
        print(f"render: wrote {args.output}")
        return 0
    fig, axes = draw_methods(*renders[0]) if len(renders) == 1 else draw_row(renders)
    for axis in axes.flat:
        axis.set_xticks([])
        axis.set_yticks([])
    fig.tight_layout()
    fig.savefig(args.output, dpi=100)  # the panels are many: a smaller raster than style.DPI
    print(f"render: wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
