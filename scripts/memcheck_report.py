#!/usr/bin/python3
"""Summarize valgrind memcheck XML files (scripts/memcheck.sh): every error and every
"definitely lost" block, split into ours and not ours.

Ours: the stack holds a frame of the nemamorph executable (the library is linked in
statically) other than main(). main() only initializes and finalizes SLEPc/PETSc/MPI
and calls run(), so a block whose only nemamorph frame is main() was allocated by
OpenMPI's or PETSc's own initialization (OpenMPI keeps its MCA component strings and
op tables to exit); every allocation made on behalf of nemamorph's code, including
PETSc objects it creates, has a frame of nemamorph's functions.

Usage: memcheck_report.py EXE_PATH FILE.xml...   exit 1 when anything is ours.
"""
import os
import sys
import xml.etree.ElementTree as ET


def frames(err):
    stack = err.find("stack")
    return [] if stack is None else [(f.findtext("fn") or "?", f.findtext("obj") or "?", f.findtext("file"), f.findtext("line")) for f in stack.iter("frame")]


def main():
    exe = os.path.realpath(sys.argv[1])
    ours_total = 0
    for path in sys.argv[2:]:
        root = ET.parse(path).getroot()
        errors = [e for e in root.iter("error")]
        leaks = [e for e in errors if e.findtext("kind") == "Leak_DefinitelyLost"]
        others = [e for e in errors if e.findtext("kind") != "Leak_DefinitelyLost" and not e.findtext("kind").startswith("Leak_")]
        mine = []
        for e in leaks + others:
            fs = frames(e)
            if any(os.path.realpath(obj) == exe and fn != "main" for fn, obj, _, _ in fs):
                mine.append((e, fs))
        lost = sum(int(e.findtext("xwhat/leakedbytes") or 0) for e in leaks)
        print("%s: %d errors, %d definitely lost blocks (%d bytes, direct + indirect); ours: %d" % (os.path.basename(path), len(others), len(leaks), lost, len(mine)))
        for e, fs in mine:
            print("  OURS: %s: %s" % (e.findtext("kind"), e.findtext("xwhat/text") or e.findtext("what")))
            for fn, obj, f, line in fs[:12]:
                print("      %s (%s%s)" % (fn, os.path.basename(obj), ":%s:%s" % (f, line) if f else ""))
        ours_total += len(mine)
    print("memcheck: %s" % ("clean: nothing of ours" if ours_total == 0 else "%d errors or leaks of ours" % ours_total))
    return 1 if ours_total else 0


if __name__ == "__main__":
    sys.exit(main())
