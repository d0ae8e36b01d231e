"""The .gtkw session of `normgen run --vcd` as GTKWave 3.3 shows it: GTKWave loads the VCD and the
session under Xvfb and reports, through its Tcl interface, the time window on screen, the markers,
every trace and its value at the marker. The first-line view holds the first load pulse, Start and
the first four strobes (on a 64-pixel line, where the whole run would squeeze them into the left
edge), the marker sits at Start and marker A at 35's fall, every group is open with every trace
visible, and register 13 shows the loaded cos phi; every fixed-point value shows the decimals its
width resolves (W = 20: 6, not the 16 digits of GTKWave's own fixed-point display), the code it
came from and the raw codes beside; --gtkw-view whole shows the whole run."""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

TOOLS = os.environ["NORMGEN_TOOLS"]
sys.path.insert(0, TOOLS)

from normgen_vcd import DeviceVcd, handshake_edges  # noqa: E402

TR_CLOSED, TR_GRP_BEGIN = 1 << 22, 1 << 23
PROBE = r"""
gtkwave::nop
puts "window [gtkwave::getWindowStartTime] [gtkwave::getWindowEndTime]"
puts "markers [gtkwave::getMarker] [gtkwave::getNamedMarker A]"
puts "counts [gtkwave::getTotalNumTraces] [gtkwave::getVisibleNumTraces]"
for {set i 0} {$i < [gtkwave::getTotalNumTraces]} {incr i} {
    puts "trace [gtkwave::getTraceFlagsFromIndex $i]|[gtkwave::getTraceNameFromIndex $i]|[gtkwave::getTraceValueAtMarkerFromIndex $i]"
}
gtkwave::/File/Quit
"""


def decimals(fraction):
    """The fewest decimals that tell codes with this many fraction bits apart: 10^-d < 2^-f."""
    d = 0
    while 10**d < 2**fraction:
        d += 1
    return d


def significant_digits(text):
    """1 in "0.5", 7 in "-0.3919079" and in "3.919079e-05"."""
    mantissa = text.lstrip("-").split("e")[0].replace(".", "")
    return len(mantissa.strip("0")) or 1


def session_names(gtkw):
    """alias -> VCD name relative to the device scope, from the session file."""
    with open(gtkw) as f:
        return {alias: name for alias, name in re.findall(r"^\+\{(.+)\} SystemC\.device\.(\S+)$", f.read(), re.M)}


def shown_by_gtkwave(vcd, gtkw, work):
    """What GTKWave reports for the session: window, markers, counts and (flags, name, value) per trace."""
    script = os.path.join(work, "probe.tcl")
    with open(script, "w") as f:
        f.write(PROBE)
    result = subprocess.run(["xvfb-run", "-a", "gtkwave", "-S", script, vcd, gtkw], capture_output=True, text=True,
                            timeout=120, cwd=work)
    shown = {"traces": []}
    for line in result.stdout.splitlines():
        key, _, rest = line.partition(" ")
        if key in ("window", "markers", "counts"):
            shown[key] = [int(v) for v in rest.split()]
        elif key == "trace":
            flags, name, value = rest.split("|", 2)
            shown["traces"].append((int(flags), name, value))
    if "window" not in shown:
        raise AssertionError("GTKWave reported nothing: %s %s" % (result.stdout[-500:], result.stderr[-500:]))
    return shown


class GtkwaveShowsTheSession(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        for tool in ("xvfb-run", "gtkwave"):
            if not shutil.which(tool):
                raise AssertionError(tool + " is not on PATH (tools/setup.sh installs it)")
        cls.work = tempfile.mkdtemp(prefix="normgen_gtkwave_")
        cls.base = os.path.join(cls.work, "line")
        subprocess.run([os.environ["NORMGEN"], "run", "--na", "0,0,1", "--nb", "0.6,0.8,0", "--pixels", "64",
                        "--width", "20", "--cos-width", "24", "--vcd", cls.base, "--csv", cls.base + ".csv",
                        "--rows", "0", "--quiet"], check=True)
        cls.vcd = DeviceVcd(cls.base + ".vcd")
        cls.edges = handshake_edges(cls.vcd)
        cls.shown = shown_by_gtkwave(cls.base + ".vcd", cls.base + ".gtkw", cls.work)

    def fixed_point_values_are_short_and_exact(self, base, shown):
        """Every decimal copy GTKWave shows: code / 2^f rounded to decimals(f), read back to the code
        of the raw bus at the marker; every raw code as the VCD has it. Returns how many copies a
        16-digit display would have shown longer."""
        with open(base + ".csv") as f:
            header = dict(l[2:].strip().split("=", 1) for l in f if l.startswith("# ") and "=" in l)
        width, cos_width = int(header["width"]), int(header["cos_width"])
        names, vcd, marker = session_names(base + ".gtkw"), DeviceVcd(base + ".vcd"), shown["markers"][0]
        copies = longer = codes = 0
        for _, alias, value in shown["traces"]:
            name = names.get(alias)
            if name is None:
                continue
            if name.endswith("_decimal"):
                bus = name[: -len("_decimal")]
                is_cos = bus in ("pin_22_cos", "register_13.out")
                fraction = cos_width - 1 if is_cos else width - 2
                code = vcd.value_at(bus, marker, signed=not is_cos)
                exact = code / 2**fraction
                rounded = "%.*f" % (decimals(fraction), exact)
                self.assertEqual(float(value), float(rounded), alias)
                self.assertLessEqual(significant_digits(value), significant_digits(rounded), alias)
                self.assertEqual(round(float(value) * 2**fraction), code, alias)
                copies += 1
                longer += significant_digits("%.16g" % exact) > significant_digits(value)
            elif "[" in name:
                bus, _, _ = name.partition("[")
                if bus in ("pin_23_count", "counter_14.count"):
                    continue
                self.assertTrue(alias.endswith(" code"), alias)
                self.assertEqual(int(value), vcd.value_at(bus, marker, signed=bus != "pin_22_cos" and
                                                          bus != "register_13.out"), alias)
                codes += 1
        self.assertGreaterEqual(codes, 11)  # pins 16-22, 24-26 and register 13
        self.assertGreaterEqual(copies, 40)
        return longer

    def test_fixed_point_values_show_the_decimals_their_width_resolves(self):
        self.assertEqual(decimals(20 - 2), 6)
        longer = self.fixed_point_values_are_short_and_exact(self.base, self.shown)
        self.assertGreater(longer, 10)  # where GTKWave's own shift showed up to 16 digits
        for _, alias, value in self.shown["traces"]:
            if alias == "24 N(t+1) x":  # 7840 / 2^18 = 0.0299072265625 reads 0.029907
                self.assertEqual(value, "0.029907")

    def test_fixed_point_over_30_fraction_bits_too(self):
        # GTKWave 3.3's own fixed-point shift stops at 30 bits; the decimal copies do not.
        base = os.path.join(self.work, "wide")
        subprocess.run([os.environ["NORMGEN"], "run", "--na", "0,0,1", "--nb", "0.6,0.8,0", "--pixels", "16",
                        "--width", "44", "--cos-width", "46", "--vcd", base, "--csv", base + ".csv", "--rows", "0",
                        "--quiet"], check=True)
        shown = shown_by_gtkwave(base + ".vcd", base + ".gtkw", self.work)
        self.assertGreater(self.fixed_point_values_are_short_and_exact(base, shown), 10)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.work)

    def test_opens_on_the_first_lines_loads_start_and_first_strobes(self):
        begin, end = self.shown["window"]
        loads = min(min(e for e in self.vcd.edges(pin, rising=False) if e > 0)
                    for pin in ("pin_27_write_n0", "pin_28_write_n1", "pin_29_write_cos", "pin_30_load_n"))
        start = min(e for e in self.vcd.edges("pin_31_start_n", rising=False) if e > 0)
        strobes = self.edges["strobes"]["rise_ps"]
        self.assertLessEqual(begin, loads)
        self.assertGreaterEqual(end, strobes[3])
        self.assertTrue(begin < start < end)
        # Not the whole run: the view is a small part of a 64-pixel line.
        self.assertLess(end - begin, self.vcd.end_ps / 4)

    def test_marker_at_start_and_marker_a_at_35s_fall(self):
        start = min(e for e in self.vcd.edges("pin_31_start_n", rising=False) if e > 0)
        self.assertEqual(self.shown["markers"], [start, self.edges["lines"][0]["busy_fall_ps"]])

    def test_every_group_open_and_every_trace_visible(self):
        groups = [(flags, name) for flags, name, _ in self.shown["traces"] if flags & TR_GRP_BEGIN]
        self.assertGreaterEqual(len(groups), 9, groups)
        self.assertEqual([name for flags, name in groups if flags & TR_CLOSED], [])
        total, visible = self.shown["counts"]
        self.assertEqual(visible, total)

    def test_every_group_shows_values_and_register_13_the_loaded_cos_phi(self):
        traces, group, values = self.shown["traces"], None, {}
        for flags, name, value in traces:
            if flags & TR_GRP_BEGIN:
                group = name
                values[group] = []
            elif group is not None and name:
                values[group].append(value)
        empty = [g for g, v in values.items() if not any(v)]
        self.assertEqual(empty, [])
        with open(self.base + ".csv") as f:
            header = dict(l[2:].strip().split("=", 1) for l in f if l.startswith("# ") and "=" in l)
        cos = int(header["cos_code"]) / 2 ** (int(header["cos_width"]) - 1)
        reg13 = [v for flags, name, v in traces if name == "register 13 Q: cos phi"]
        self.assertEqual(len(reg13), 1)
        self.assertAlmostEqual(float(reg13[0]), cos, places=6)

    def test_whole_view_shows_the_whole_run(self):
        base = os.path.join(self.work, "whole")
        subprocess.run([os.environ["NORMGEN"], "run", "--na", "0,0,1", "--nb", "0.6,0.8,0", "--pixels", "64",
                        "--vcd", base, "--gtkw-view", "whole", "--quiet"], check=True)
        begin, end = shown_by_gtkwave(base + ".vcd", base + ".gtkw", self.work)["window"]
        self.assertEqual(begin, 0)
        self.assertGreaterEqual(end, DeviceVcd(base + ".vcd").end_ps)


if __name__ == "__main__":
    unittest.main()
