# Tests of the pictures: scripts/plot_surface.py headless on a small solved state (PNG of
# the requested size, one-line errors), its curvature colours (blue K < 0, red K > 0, in
# the mapping and in the rendered pixels), and `solve -output_xdmf` (every dataset the
# XDMF names exists with the stated shape). The parent defines NM_EXE (the executable,
# possibly a generator expression) and NM_PYTHON (/usr/bin/python3: h5py, numpy,
# matplotlib).

set(_plots ${CMAKE_CURRENT_SOURCE_DIR})

add_test(NAME plots_headless COMMAND ${NM_PYTHON} ${_plots}/plot_headless.py ${NM_EXE})
add_test(NAME plots_colors COMMAND ${NM_PYTHON} ${_plots}/plot_colors.py)
add_test(NAME plots_xdmf COMMAND ${NM_PYTHON} ${_plots}/plot_xdmf.py ${NM_EXE})
add_test(NAME plots_formats COMMAND ${NM_PYTHON} ${_plots}/plot_formats.py ${NM_EXE})

set_tests_properties(plots_headless plots_colors plots_xdmf plots_formats PROPERTIES
  LABELS "plots" TIMEOUT 120 ENVIRONMENT "MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
nm_sanitize_tests()
