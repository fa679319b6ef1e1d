"""nemamorph from Python: readers of every output file and a runner (docs/python.md).

    import nemamorph
    js = nemamorph.run("solve", {"options_file": "options/fig2c.opts", "output": "fig2c.h5"})
    f = nemamorph.read_solve("fig2c.h5")
    print(js["energy"], f.answer.energy, f.answer.zeta[0])

Needs numpy and h5py (the readers) and the nemamorph program (run).
"""
from ._h5 import FormatError
from .io import (Journal, Mode, Record, SolveFile, StabilityFile, State, Surface, SweepFile, fnv1a64, read, read_journal, read_solve,
                 read_stability, read_surface, read_sweep)
from .run import NemamorphError, command_line, find_exe, option_args, run

__all__ = ["FormatError", "NemamorphError", "Journal", "Mode", "Record", "SolveFile", "StabilityFile", "State", "Surface", "SweepFile",
           "command_line", "find_exe", "fnv1a64", "option_args", "read", "read_journal", "read_solve", "read_stability", "read_surface",
           "read_sweep", "run"]
