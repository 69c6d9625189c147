#!/usr/bin/env python3
"""Counts CTest results of every package in a colcon build base and prints 'N passed, N failed'.

colcon test-result prints totals in its own form; CI needs one plain closing line. Reads the
newest Testing/*/Test.xml of each package. --extra NAME=STATUS adds a check run outside CTest
(status 0 = passed). Exits non-zero if anything failed or no test ran at all.
"""
import argparse
import glob
import os
import sys
import xml.etree.ElementTree as ET


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("build_base")
    parser.add_argument("--extra", action="append", default=[], metavar="NAME=STATUS")
    args = parser.parse_args()

    total_passed = total_failed = 0
    failures = []
    for package_dir in sorted(glob.glob(os.path.join(args.build_base, "*"))):
        results = sorted(glob.glob(os.path.join(package_dir, "Testing", "*", "Test.xml")))
        if not results:
            continue
        package = os.path.basename(package_dir)
        passed = failed = 0
        for test in ET.parse(results[-1]).getroot().iter("Test"):
            status = test.get("Status")
            if status is None:
                continue
            if status == "passed":
                passed += 1
            else:
                failed += 1
                failures.append(f"{package}: {test.findtext('Name')} ({status})")
        print(f"{package}: {passed} passed, {failed} failed")
        total_passed += passed
        total_failed += failed
    for extra in args.extra:
        name, _, status = extra.partition("=")
        ok = status == "0"
        print(f"{name}: {int(ok)} passed, {int(not ok)} failed")
        total_passed += ok
        total_failed += not ok
        if not ok:
            failures.append(name)
    for failure in failures:
        print(f"FAILED {failure}")
    print(f"{total_passed} passed, {total_failed} failed")
    return 0 if total_failed == 0 and total_passed > 0 else 1


if __name__ == "__main__":
    sys.exit(main())
