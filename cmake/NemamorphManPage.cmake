# The man page nemamorph(1), generated from `nemamorph -help` after every build of the
# executable (scripts/make_manpage.py) and installed into share/man/man1. Without a
# python3 there is no page and nothing fails; when the program cannot be run the script
# writes a short page instead (it always exits 0).
find_program(NM_MANPAGE_PYTHON NAMES python3)
if(NM_MANPAGE_PYTHON)
  set(NM_MANPAGE ${CMAKE_CURRENT_BINARY_DIR}/nemamorph.1)
  add_custom_command(OUTPUT ${NM_MANPAGE}
    COMMAND ${NM_MANPAGE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/make_manpage.py $<TARGET_FILE:nemamorph_exe> ${PROJECT_VERSION} ${NM_MANPAGE}
    DEPENDS nemamorph_exe ${CMAKE_CURRENT_SOURCE_DIR}/scripts/make_manpage.py
    COMMENT "Generating the man page nemamorph.1 from nemamorph -help"
    VERBATIM)
  add_custom_target(nemamorph_manpage ALL DEPENDS ${NM_MANPAGE})
  install(FILES ${NM_MANPAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 OPTIONAL)
else()
  message(STATUS "nemamorph: no python3, no man page")
endif()
