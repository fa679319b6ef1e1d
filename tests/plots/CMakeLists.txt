# Tests of the pictures: scripts/plot_surface.py headless on a small solved state (PNG of
# the requested size, one-line errors), its curvature colours (blue K < 0, red K > 0, in
# the mapping and in the rendered pixels), `solve -output_xdmf` (every dataset the
# XDMF names exists with the stated shape), and scripts/plot_phase.py --cells (the cell
# edges between different answers and the point markers on a synthetic sweep). The
# parent defines NM_EXE (the executable, possibly a generator expression) and NM_PYTHON
# (/usr/bin/python3: h5py, numpy, matplotlib).

set(_plots ${CMAKE_CURRENT_SOURCE_DIR})

add_test(NAME plots_headless COMMAND ${NM_PYTHON} ${_plots}/plot_headless.py ${NM_EXE})
add_test(NAME plots_colors COMMAND ${NM_PYTHON} ${_plots}/plot_colors.py)
add_test(NAME plots_xdmf COMMAND ${NM_PYTHON} ${_plots}/plot_xdmf.py ${NM_EXE})
add_test(NAME plots_formats COMMAND ${NM_PYTHON} ${_plots}/plot_formats.py ${NM_EXE})
add_test(NAME plots_phase_cells COMMAND ${NM_PYTHON} ${_plots}/plot_phase_cells.py)

set_tests_properties(plots_headless plots_colors plots_xdmf plots_formats plots_phase_cells PROPERTIES
  LABELS "plots" TIMEOUT 120 ENVIRONMENT "MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
nm_sanitize_tests()
