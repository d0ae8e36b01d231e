"""Read a normgen VCD with the vcdvcd package and look signals up by their patent names.

Names are relative to the device scope, as device_trace.cpp writes them: "pin_34_valid",
"net_36", "counter_14.count", "slice_x.register_4.register_49.stored". Times are integer
picoseconds (the VCD's timescale is 1 ps), values integers (buses optionally two's complement).
"""
from __future__ import annotations

import sys

import vcdvcd

DEVICE_SCOPE = "SystemC.device."


class DeviceVcd:
    def __init__(self, path: str):
        self.path = path
        self.vcd = vcdvcd.VCDVCD(path)
        factor_ps = self.vcd.timescale["factor"] * 10**12
        if factor_ps != int(factor_ps):
            raise ValueError(f"{path}: timescale {self.vcd.timescale} is finer than 1 ps")
        self.ps_per_tick = int(factor_ps)
        self.end_ps = self.vcd.endtime * self.ps_per_tick

    def full_name(self, name: str) -> str:
        prefix = DEVICE_SCOPE + name
        matches = [s for s in self.vcd.signals if s == prefix or s.startswith(prefix + "[")]
        if len(matches) != 1:
            raise KeyError(f"{self.path}: no single signal named {name!r} (found {matches})")
        return matches[0]

    def width(self, name: str) -> int:
        return int(self.vcd[self.full_name(name)].size)

    def changes(self, name: str, signed: bool = False) -> list[tuple[int, int | None]]:
        """(time_ps, value) for every recorded change; None for x / z."""
        signal = self.vcd[self.full_name(name)]
        width = int(signal.size)
        out = []
        for tick, text in signal.tv:
            try:
                value = int(text, 2)
            except ValueError:
                value = None
            if value is not None and signed and value >= 1 << (width - 1):
                value -= 1 << width
            t = tick * self.ps_per_tick
            if out and out[-1][0] == t:
                out[-1] = (t, value)  # several changes in one time step: the last one holds
            else:
                out.append((t, value))
        return out

    def value_at(self, name: str, t_ps: int, signed: bool = False) -> int | None:
        """The value at t_ps, after every change at t_ps."""
        value = None
        for t, v in self.changes(name, signed):
            if t > t_ps:
                break
            value = v
        return value

    def edges(self, name: str, rising: bool = True) -> list[int]:
        out, previous = [], None
        for t, v in self.changes(name):
            if previous is not None and v is not None and v != previous and bool(v) == rising:
                out.append(t)
            previous = v
        return out


def handshake_edges(vcd: DeviceVcd) -> dict:
    """The strobes on 34 and the rises and falls of 35, overall and per line (35 high)."""
    strobes = vcd.edges("pin_34_valid", rising=True)
    busy_rise = vcd.edges("pin_35_busy", rising=True)
    busy_fall = vcd.edges("pin_35_busy", rising=False)
    lines = []
    for i, rise in enumerate(busy_rise):
        fall = next((f for f in busy_fall if f > rise), None)
        inside = [s for s in strobes if s > rise and (fall is None or s < fall)]
        lines.append({"busy_rise_ps": rise, "busy_fall_ps": fall, "strobes": len(inside), "strobe_rise_ps": inside})
    return {
        "vcd": vcd.path,
        "time_unit": "ps",
        "strobes": {"count": len(strobes), "rise_ps": strobes},
        "busy": {"rise_ps": busy_rise, "fall_ps": busy_fall},
        "lines": lines,
    }


def fixed_point(code: int | None, fraction: int, width: int) -> str:
    """A code as fixed point (docs/number-formats.md): code / 2^fraction, with as many decimals as the
    width resolves (about 0.3 a bit, 2 to 6), so W = 12 reads 0.396 and W = 24 reads 0.396118."""
    if code is None:
        return "x"
    digits = max(2, min(6, round((width - 2) * 0.30103)))
    return f"{code / 2 ** fraction:.{digits}f}"


def add_window_arguments(parser) -> None:
    """--start/--end of a time window in ns, as fig5.py and fig5_wavedrom.py take them."""
    parser.add_argument("--start", type=float, default=0.0, help="window start, ns (default 0)")
    parser.add_argument("--end", type=float, help="window end, ns (default: end of the VCD)")


def window_ps(parser, args, vcd: DeviceVcd) -> tuple[int, int]:
    """The window of --start/--end in ps; a parser error unless 0 <= start < end."""
    start = round(args.start * 1000)
    end = vcd.end_ps if args.end is None else round(args.end * 1000)
    if not 0 <= start < end:
        parser.error(f"--start/--end: need 0 <= start < end, got {args.start} and {end / 1000}")
    return start, end


if __name__ == "__main__":
    sys.exit("normgen_vcd.py is the VCD reader of fig5.py, fig5_wavedrom.py and edges.py, not a command")
