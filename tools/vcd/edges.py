#!/usr/bin/env python3
"""Edges of a normgen VCD as JSON: count and times of the strobes on 34, rises and falls of 35,
per line. Times in ps."""
import argparse
import json
import sys

from normgen_vcd import DeviceVcd, handshake_edges


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("vcd", help="VCD written by normgen run --vcd")
    parser.add_argument("--out", help="write the JSON here instead of stdout")
    args = parser.parse_args(argv)
    text = json.dumps(handshake_edges(DeviceVcd(args.vcd)), indent=1)
    if args.out:
        with open(args.out, "w") as f:
            f.write(text + "\n")
    else:
        print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
