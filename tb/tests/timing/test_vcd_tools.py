"""tools/vcd on a small VCD of `normgen run` (n = 6): the edges and the Fig. 5 diagram's data
agree with the run's own record (its CSV), the .gtkw session names only signals the VCD has (under
patent aliases, in fixed point, opening on the first line), and the WaveDrom export follows the VCD."""
import contextlib
import csv
import io
import json
import os
import re
import subprocess
import sys
import unittest

TOOLS = os.environ["NORMGEN_TOOLS"]
OUT = os.environ["NORMGEN_OUT"]
sys.path.insert(0, TOOLS)

import fig5  # noqa: E402
from normgen_vcd import DeviceVcd, handshake_edges  # noqa: E402

PIXELS = 6
CLOCK_NS = 100


class VcdTools(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        base = os.path.join(OUT, "vcd_tools")
        cls.vcd_path, cls.csv_path, cls.gtkw_path = base + ".vcd", base + ".csv", base + ".gtkw"
        subprocess.run([os.environ["NORMGEN"], "run", "--pixels", str(PIXELS), "--na", "0.6,0,0.8", "--nb", "0,0.6,0.8",
                        "--clock-ns", str(CLOCK_NS), "--vcd", cls.vcd_path, "--csv", cls.csv_path, "--rows", "0"],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        cls.vcd = DeviceVcd(cls.vcd_path)
        with open(cls.csv_path) as f:
            lines = f.read().splitlines()
        cls.header = dict(l[2:].split("=", 1) for l in lines if l.startswith("# ") and "=" in l)
        cls.rows = list(csv.DictReader(l for l in lines if not l.startswith("#")))

    def strobed_rows(self):
        return [r for r in self.rows if int(r["t"]) >= 2]

    def test_edges_match_the_run_record(self):
        edges = handshake_edges(self.vcd)
        strobes = edges["strobes"]["rise_ps"]
        self.assertEqual(len(strobes), len(self.strobed_rows()))  # one strobe per normal N(2)..N(n-1)
        self.assertEqual(len(edges["lines"]), 1)
        line = edges["lines"][0]
        self.assertEqual(line["strobes"], len(strobes))
        self.assertTrue(line["busy_rise_ps"] < strobes[0] and strobes[-1] < line["busy_fall_ps"])
        self.assertEqual({b - a for a, b in zip(strobes, strobes[1:])}, {CLOCK_NS * 1000})

    def test_pins_24_26_at_each_strobe_are_the_csv_codes(self):
        strobes = handshake_edges(self.vcd)["strobes"]["rise_ps"]
        for row, t in zip(self.strobed_rows(), strobes):
            for pin, column in (("pin_24_x", "x_code"), ("pin_25_y", "y_code"), ("pin_26_z", "z_code")):
                self.assertEqual(self.vcd.value_at(pin, t, signed=True), int(row[column]), (pin, row["t"]))

    def test_edges_cli_writes_json(self):
        out = os.path.join(OUT, "vcd_tools_edges.json")
        subprocess.run([sys.executable, os.path.join(TOOLS, "edges.py"), self.vcd_path, "--out", out], check=True)
        with open(out) as f:
            data = json.load(f)
        self.assertEqual(data["strobes"]["count"], len(self.strobed_rows()))

    def test_fig5_renders_and_its_data_follow_the_recurrence(self):
        png, data_path = os.path.join(OUT, "vcd_tools_fig5.png"), os.path.join(OUT, "vcd_tools_fig5.json")
        with contextlib.redirect_stdout(io.StringIO()) as said:
            self.assertEqual(fig5.main([self.vcd_path, "--out", png, "--json", data_path]), 0)
        self.assertEqual(said.getvalue(), f"fig5: wrote {png}\nfig5: wrote {data_path}\n")
        with open(png, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        with open(data_path) as f:
            ordered = json.load(f)["traces"]
        traces = {t["name"]: t for t in ordered}
        self.assertEqual([t["label"].split()[0] for t in ordered[:11]],
                         ["33", "27", "28", "29", "30", "31", "32", "35", "34", "36", "37"])
        # The external unit's load order, as the first pulses on 27-30 came, all before Start.
        with open(data_path) as f:
            order = json.load(f)["load_order"]
        self.assertEqual(sorted(order), sorted(fig5.LOAD_PINS))
        firsts = [min(t for t, v in traces[p]["changes"] if v == 0) for p in order]
        self.assertEqual(firsts, sorted(firsts))
        start = min(t for t, v in traces["pin_31_start_n"]["changes"] if v == 0)
        self.assertLess(firsts[-1], start)
        # Normals read in fixed point with the digits their width resolves, counts as counts.
        width = int(self.header["width"])
        reg4 = traces["slice_x.register_4.register_49.stored"]
        code = int(self.rows[2]["x_code"])
        self.assertEqual(fig5.label(reg4, code, width), "%.6f" % (code / 2 ** (width - 2)))
        self.assertEqual(fig5.label(reg4, code, 12), "%.3f" % (code / 2 ** 10))
        self.assertEqual(fig5.label(traces["counter_14.count"], 3, 16), "3")
        pulses = [t for t, v in traces["pin_34_valid"]["changes"] if v == 1]
        self.assertEqual(len(pulses), len(self.strobed_rows()))
        # counter 14: loaded with the CSV's counter value, one decrement per rising edge of 36.
        counts = [v for _, v in traces["counter_14.count"]["changes"]]
        loaded = int(self.header["counter"])
        self.assertEqual(counts[: loaded + 1], list(range(loaded, -1, -1)))
        # Registers 4 and 3 are loaded with N(1) and N(0), then take N(t+1) and N(t) at each rising
        # edge of 36 but the last (the edge of open point 10, where the cycle view takes the pins).
        x_codes = [int(r["x_code"]) for r in self.rows]
        reg4 = [v for _, v in traces["slice_x.register_4.register_49.stored"]["changes"]]
        reg3 = [v for _, v in traces["slice_x.register_3.register_46.stored"]["changes"]]
        self.assertEqual(reg4, x_codes[1 : PIXELS - 1] + [x_codes[1]])
        self.assertEqual(reg3, x_codes[: PIXELS - 2] + [x_codes[0]])

    def test_gtkw_session_names_signals_of_the_vcd(self):
        with open(self.gtkw_path) as f:
            text = f.read()
        self.assertIn('[dumpfile] "%s"' % self.vcd_path, text)
        traces = re.findall(r"^\+\{(.+)\} (SystemC\.\S+)$", text, re.M)
        self.assertGreater(len(traces), 40)
        self.assertEqual(sorted({name for _, name in traces} - set(self.vcd.vcd.signals)), [])
        # every trace under an alias that names its patent block, none a bare leaf like "out" or "q",
        # and without dots (GTKWave shows an alias from its last dot on)
        for alias, name in traces:
            self.assertRegex(alias, r"^[^.]*\d[^.]*$", name)
        groups = [l for l in text.splitlines() if l.startswith("-") and len(l) > 1]
        self.assertTrue(any(g.startswith("-Control unit 15") for g in groups))
        for axis in "XYZ":
            self.assertTrue(any(g.startswith("-%s slice" % axis) for g in groups))

    def test_gtkw_session_shows_normals_in_fixed_point_and_analog(self):
        with open(self.gtkw_path) as f:
            text = f.read()
        # right-justified (0x20) decimal copies, GTKWave adds its real flag; the raw codes in signed decimal (0x424)
        self.assertRegex(text, r"@20\n\+\{16 N\(0\) x\} SystemC\.device\.pin_16_x_n0_decimal\n")
        self.assertRegex(text, r"@424\n\+\{16 N\(0\) x code\} SystemC\.device\.pin_16_x_n0\[23:0\]\n")
        for pin, axis in (("24", "x"), ("25", "y"), ("26", "z")):
            # analog step (0x8000) and the blank-stretch rows (0x20000) that give it height
            self.assertRegex(text, r"@8020\n\+\{%s N\(t\+1\) %s analog\} SystemC\.device\.pin_%s_%s_decimal\n@20000\n-\n"
                             % (pin, axis, pin, axis))

    def test_vcd_decimal_copies_follow_the_codes(self):
        # W = 24: 22 fraction bits, 7 decimals (10^-7 < 2^-22 < 10^-6); every change of the code
        # comes with its copy, code / 2^22 rounded to 7 decimals, trailing zeros dropped.
        fraction = int(self.header["width"]) - 2
        self.assertEqual(fraction, 22)
        for bus in ("pin_24_x", "pin_16_x_n0", "slice_z.register_12.register_49.stored", "slice_y.multiplier_6.out"):
            codes = self.vcd.changes(bus, signed=True)
            copies = self.vcd.vcd[self.vcd.full_name(bus + "_decimal")].tv
            self.assertEqual([t for t, _ in codes], [tick * self.vcd.ps_per_tick for tick, _ in copies], bus)
            for (_, code), (_, text) in zip(codes, copies):
                self.assertEqual(text, ("%.7f" % (code / 2**fraction)).rstrip("0").rstrip("."), bus)
                self.assertEqual(round(float(text) * 2**fraction), code, bus)

    def test_gtkw_session_opens_on_the_first_line(self):
        with open(self.gtkw_path) as f:
            text = f.read()
        zoom, marker, marker_a = re.search(r"^\*(-?[\d.]+) (-?\d+) (-?\d+) ", text, re.M).groups()
        begin = int(re.search(r"^\[timestart\] (\d+)$", text, re.M).group(1))
        start = min(e for e in self.vcd.edges("pin_31_start_n", rising=False) if e > 0)
        line = handshake_edges(self.vcd)["lines"][0]
        self.assertEqual((int(marker), int(marker_a)), (start, line["busy_fall_ps"]))
        # GTKWave draws 2^-zoom ps in 200 pixels over a wave pane of about 760: the view from
        # timestart holds the first load, Start and (n = 6) 35's fall.
        end = begin + 2 ** -float(zoom) * 760 / 200
        self.assertTrue(begin <= start and line["busy_fall_ps"] <= end, (begin, end))

    def test_wavedrom_export_follows_the_vcd(self):
        json_path, svg_path = os.path.join(OUT, "vcd_tools_fig5.wavedrom.json"), os.path.join(OUT, "vcd_tools_fig5.svg")
        for path in (json_path, svg_path):
            if os.path.exists(path):
                os.remove(path)
        png_path = svg_path[:-4] + ".png"
        said = subprocess.run([sys.executable, os.path.join(TOOLS, "fig5_wavedrom.py"), self.vcd_path, "--json", json_path,
                               "--svg", svg_path], check=True, capture_output=True, text=True)
        self.assertEqual(said.stdout, "".join(f"fig5_wavedrom: wrote {p}\n" for p in (json_path, svg_path, png_path)))
        self.assertEqual(said.stderr, "")  # the default step fits: nothing to say
        with open(json_path) as f:
            groups = [g for g in json.load(f)["signal"] if g]
        waves = {s["name"]: s for g in groups for s in g[1:]}
        self.assertEqual(len({len(s["wave"]) for s in waves.values()}), 1, "one slot count for every signal")
        # the default step divides every edge: each strobe on 34 is its own rising '1'
        strobe = next(s for n, s in waves.items() if n.startswith("34 "))["wave"]
        self.assertEqual(strobe.count("1"), len(self.strobed_rows()))
        # register 4 (X) shows the normals in fixed point: N(1).x, ..., as the CSV's codes over 2^(W-2)
        scale = 2 ** (int(self.header["width"]) - 2)
        reg4 = next(s for n, s in waves.items() if n.startswith("register 4"))["data"]
        self.assertEqual(reg4[1:PIXELS - 1], ["%.6f" % (int(r["x_code"]) / scale) for r in self.rows[1:PIXELS - 1]])
        self.assertEqual([n for n in waves if n.startswith(("27 ", "28 ", "29 ", "30 "))],
                         ["27  write N(0) (1)", "28  write N(1) (2)", "29  write cos phi (3)", "30  load counter 14 (low) (4)"])
        with open(svg_path) as f:
            self.assertIn("<svg", f.read(200))
        with open(png_path, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")

    def test_wavedrom_export_chooses_a_coarser_slot_for_a_typical_delay_vcd(self):
        vcd, json_path = os.path.join(OUT, "vcd_tools_typical.vcd"), os.path.join(OUT, "vcd_tools_typical.json")
        subprocess.run([os.environ["NORMGEN"], "run", "--pixels", str(PIXELS), "--delays", "typical", "--vcd", vcd,
                        "--rows", "0", "--quiet"], check=True)
        said = subprocess.run([sys.executable, os.path.join(TOOLS, "fig5_wavedrom.py"), vcd, "--json", json_path],
                              capture_output=True, text=True)
        self.assertEqual(said.returncode, 0, said.stderr)
        step = re.search(r"one slot = (\d+) ns \(a pulse shorter", said.stderr)
        self.assertIsNotNone(step, said.stderr)
        with open(json_path) as f:
            diagram = json.load(f)
        slots = {len(s["wave"]) for g in diagram["signal"] if g for s in g[1:]}
        self.assertEqual(len(slots), 1)
        self.assertLessEqual(slots.pop(), 200)
        self.assertIn(f"one slot = {step.group(1)} ns", diagram["foot"]["text"])
        # the 1-2-5 step is the smallest that fits: the one before it in 1, 2, 5, 10, 20, ... does not
        span, chosen = DeviceVcd(vcd).end_ps, int(step.group(1)) * 1000
        steps = [m * 10**k for k in range(12) for m in (1, 2, 5)]
        finer = steps[steps.index(chosen) - 1]
        self.assertLessEqual(-(-span // chosen), 200)
        self.assertGreater(-(-span // finer), 200)

    def test_wavedrom_export_refuses_too_many_slots(self):
        result = subprocess.run([sys.executable, os.path.join(TOOLS, "fig5_wavedrom.py"), self.vcd_path, "--json",
                                 os.path.join(OUT, "vcd_tools_refused.json"), "--step", "0.001"],
                                capture_output=True, text=True)
        self.assertEqual(result.returncode, 2)
        self.assertIn("--step", result.stderr)

if __name__ == "__main__":
    unittest.main()
